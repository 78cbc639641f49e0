// The ETA of the terminal progress line (core/common/progress_display.hpp): from the simulated-time
// pace, and for runs to steady state from the residual's decay rate when that is sooner.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/common/progress_display.hpp"

using namespace meshfree;

TEST_CASE("progress ETA from the pace and from the residual decay", "[core][progress][quick]") {
  // A quarter of [0, 2] done in 10 s: 30 s left.
  CHECK(progress_eta(10.0, 0.0, 0.5, 2.0) == Approx(30.0));
  // Nothing done yet: unknown.
  CHECK(progress_eta(1.0, 0.0, 0.0, 2.0) < 0.0);
  // Residual falls by e every 2 s, from 1e-2 to a tolerance 1e-5: 2 ln(1e3) s, sooner than the
  // pace.
  CHECK(progress_eta(10.0, 0.0, 0.5, 100.0, 1e-2, 1e-2 * std::exp(1.0), 2.0, 1e-5) ==
        Approx(2.0 * std::log(1e3)));
  // A growing residual says nothing: the pace stands.
  CHECK(progress_eta(10.0, 0.0, 0.5, 2.0, 1e-2, 1e-3, 2.0, 1e-5) == Approx(30.0));
  // Already below the tolerance: done.
  CHECK(progress_eta(10.0, 0.0, 0.5, 2.0, 1e-6, 1e-5, 1.0, 1e-5) == Approx(0.0));
}
