// Steady-state extrapolation (core/time/steady_state_extrapolation.hpp): on a linear fixed-point
// iteration with as many slow modes as the window, one RRE jump lands on the fixed point to
// rounding; a sequence that is not a linear decay (noise) is never extrapolated.
#include <catch2/catch.hpp>
#include <random>

#include "core/time/steady_state_extrapolation.hpp"

using namespace meshfree;

namespace {

// x_(k+1) = x* + A (x_k - x*) in a rotated basis: decay ratios 0.85, 0.6, 0.3 on three
// directions, the rest of the space already converged.
struct LinearMarch {
  Eigen::MatrixXd a;
  Eigen::VectorXd fixed;
  explicit LinearMarch(int n) {
    std::mt19937 rng(7);
    std::normal_distribution<double> g;
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = g(rng);
    const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(m).householderQ();
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(n);
    lambda.head(3) << 0.85, 0.6, 0.3;
    a = q * lambda.asDiagonal() * q.transpose();
    fixed = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  }
  void advance(Eigen::VectorXd& x) const { x = fixed + a * (x - fixed); }
};

// Extrapolation offered at every unit of time over the given window.
ExtrapolationParams every_unit_time(int window) {
  ExtrapolationParams p;
  p.interval = 1.0;
  p.window = window;
  return p;
}

}  // namespace

TEST_CASE("RRE extrapolation with the window matching the slow modes lands on the fixed point",
          "[core][extrapolation][quick]") {
  const int n = 40;
  const LinearMarch march(n);
  SteadyStateExtrapolation ex(every_unit_time(4));  // three modes need four differences
  Eigen::VectorXd x = Eigen::VectorXd::Ones(n);
  double t = 0.0;
  int offered = 0;
  bool jumped = false;
  while (!jumped && offered < 20) {
    march.advance(x);
    t += 1.0;
    REQUIRE(ex.due(t));
    jumped = ex.offer(t, x, (x - march.fixed).norm()) == SteadyStateExtrapolation::Action::Jumped;
    ++offered;
  }
  REQUIRE(jumped);
  CHECK(offered == 5);  // window + 1 snapshots
  CHECK((x - march.fixed).norm() < 1e-9 * march.fixed.norm());
  CHECK(ex.jumps() == 1);
}

TEST_CASE("RRE extrapolation with too small a window waits for the slowest mode to dominate",
          "[core][extrapolation][quick]") {
  const int n = 40;
  const LinearMarch march(n);
  SteadyStateExtrapolation ex(every_unit_time(
      2));  // two differences cancel one mode: held back until the slowest dominates
  Eigen::VectorXd x = Eigen::VectorXd::Ones(n);
  int k = 0;
  bool jumped = false;
  double error_before = 0.0;
  while (!jumped && k < 400) {
    march.advance(x);
    ++k;
    error_before = (x - march.fixed).norm();
    jumped = ex.offer(double(k), x, error_before) == SteadyStateExtrapolation::Action::Jumped;
  }
  REQUIRE(jumped);
  // Accepted only once the 0.85 mode dominates; the jump then cuts the error at least 10-fold.
  CHECK(k > 10);
  CHECK((x - march.fixed).norm() < 0.1 * error_before);
}

TEST_CASE("RRE extrapolation never jumps on a sequence that is not a linear decay",
          "[core][extrapolation][quick]") {
  const int n = 200;
  ExtrapolationParams p;
  p.interval = 0.5;
  p.window = 4;
  SteadyStateExtrapolation ex(p);
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int k = 1; k <= 50; ++k) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x[i] = g(rng);
    const Eigen::VectorXd before = x;
    CHECK(ex.offer(0.5 * k, x, 1.0) == SteadyStateExtrapolation::Action::None);
    CHECK(x == before);
  }
  CHECK(ex.jumps() == 0);
  CHECK(ex.last_residual() > 0.1);  // equal weights telescope to 1 / window = 0.25
}

TEST_CASE("A jump after which the rate of change grows is undone and extrapolation switched off",
          "[core][extrapolation][quick]") {
  const int n = 40;
  const LinearMarch march(n);
  SteadyStateExtrapolation ex(every_unit_time(4));
  Eigen::VectorXd x = Eigen::VectorXd::Ones(n);
  int k = 0;
  for (; k < 20; ++k) {
    march.advance(x);
    if (ex.offer(k + 1.0, x, 1e-3) == SteadyStateExtrapolation::Action::Jumped) break;
  }
  REQUIRE(ex.jumps() == 1);
  Eigen::VectorXd before = Eigen::VectorXd::Ones(n);
  for (int j = 0; j <= k; ++j) march.advance(before);  // the state the jump replaced
  Eigen::VectorXd y = Eigen::VectorXd::Constant(n, 5.0);
  CHECK(ex.offer(k + 2.0, y, 2e-3) == SteadyStateExtrapolation::Action::Undone);  // the rate rose
  CHECK((y - before).norm() < 1e-12);
  CHECK_FALSE(ex.enabled());
  CHECK_FALSE(ex.due(1e9));
}

TEST_CASE("Extrapolation parameters out of range are rejected by name",
          "[core][extrapolation][quick]") {
  ExtrapolationParams p;
  p.interval = -1.0;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("--extrapolation-interval"));
  p.interval = 2.0;
  p.window = 1;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("--extrapolation-window"));
}
