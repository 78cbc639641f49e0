// Restart from a checkpoint written when a signal stops an adaptive run on the step that reaches
// an adaptation stop: the stop's adaptation and output were not done yet, so the restart does them
// before stepping on and ends exactly where the uninterrupted run ends (the timing-based kill -9 /
// SIGTERM tests in tests/cli rarely hit this step; here every segment is one step long).
#include <algorithm>
#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>

#include "core/common/interrupt.hpp"
#include "output/checkpoint.hpp"
#include "problems/cases/burgers1d_adaptive.hpp"
#include "problems/cases/burgers2d_adaptive.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

template <class Params, class Run>
void check_pending_stop_restart(Params p, const std::string& name, Run run) {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / ("restart_pending_" + name);
  fs::remove_all(dir);
  p.out = dir / "full";
  const auto full = run(p);

  install_interrupt_handlers();
  // The signal arrives in the first step (the loop's per-step hook raises it): the set-up, which
  // a pending signal stops too, is over by then.
  Params stopped = p;
  stopped.time.agree = [](int status) {
    std::raise(SIGTERM);
    return std::max(status, 2);
  };
  stopped.out = p.out = dir / "stopped";
  REQUIRE_THROWS_AS(run(stopped), Interrupted);
  clear_interrupt();
  const Checkpoint cp = read_checkpoint(p.out, name);
  CHECK(cp.step == 1);
  CHECK(cp.history.at("stop_pending").template get<bool>());

  p.checkpoint.restart = p.out;
  const auto resumed = run(p);
  REQUIRE(!resumed.snapshots.empty());
  CHECK(resumed.snapshots.back().t == full.snapshots.back().t);
  CHECK(resumed.snapshots.back().nodes == full.snapshots.back().nodes);
  CHECK(resumed.snapshots.back().max_error == full.snapshots.back().max_error);  // bit for bit
}

}  // namespace

TEST_CASE("a run stopped on the step that reaches an adaptation stop restarts exactly",
          "[problems][restart]") {
  SECTION("burgers1d-adaptive") {
    Burgers1dParams p;
    p.n0 = 17;
    p.adapt.max_levels = 3;
    p.adapt.threshold = 5.0;  // |u_xx(x, 0)| = pi^2 > 5: the first stop refines
    p.time.dt = 0.002;
    p.adapt_interval = 0.002;  // one step per segment
    p.time.output_times = {0.05, 0.1};
    p.time.progress = false;
    check_pending_stop_restart(p, "burgers1d-adaptive",
                               [](const Burgers1dParams& q) { return run_burgers1d_adaptive(q); });
  }
  SECTION("burgers2d-adaptive") {
    Burgers2dParams p;
    p.n0 = 9;
    p.adapt.max_levels = 2;
    p.time.dt = 0.005;
    p.adapt_interval = 0.005;
    p.time.output_times = {0.05};
    p.time.progress = false;
    check_pending_stop_restart(p, "burgers2d-adaptive",
                               [](const Burgers2dParams& q) { return run_burgers2d_adaptive(q); });
  }
}
