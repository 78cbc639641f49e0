// The shedding figures (problems/common/shedding) of a synthetic force record whose answers are
// known: a lift A sin(2 pi f t) + m and a drag at twice the frequency, sampled as a march
// records them; the peaks' parabolas, the period from the mean crossings, St = L f / U, and the
// settled test on a growing oscillation.
#include <catch2/catch.hpp>
#include <cmath>

#include "problems/common/shedding.hpp"

using namespace meshfree;

TEST_CASE("shedding figures of a sampled periodic record", "[problems][quick]") {
  const double f = 3.0, a = 1.0, mean = 0.02, dt = 0.005, pi = std::acos(-1.0);
  std::vector<double> t, drag, lift, growing;
  for (int k = 1; k <= 2000; ++k) {
    const double s = k * dt;
    t.push_back(s);
    lift.push_back(mean + a * std::sin(2 * pi * f * s + 0.3));
    drag.push_back(3.2 + 0.05 * std::sin(4 * pi * f * s));
    growing.push_back((1.0 + 0.1 * s) * std::sin(2 * pi * f * s));
  }
  const SheddingFigures s = shedding_figures(t, drag, lift, 5.0, 1.0, 0.1);
  CHECK(s.periods >= 14);
  CHECK(std::abs(s.period - 1.0 / f) < 1e-6);
  CHECK(std::abs(s.strouhal - 0.1 * f) < 1e-6);  // L f / U
  // 66 samples per period: the raw sample maximum is off by up to 1e-3, the parabola by 1e-6.
  CHECK(std::abs(s.lift_max - (mean + a)) < 2e-5);
  CHECK(std::abs(s.lift_min - (mean - a)) < 2e-5);
  CHECK(std::abs(s.drag_max - 3.25) < 2e-5);
  CHECK(std::abs(s.drag_mean - 3.2) < 1e-3);
  CHECK(s.settled);
  const SheddingFigures g = shedding_figures(t, drag, growing, 5.0, 1.0, 0.1);
  CHECK(g.amplitude_drift > 0.05);  // amplitude 1.5 -> 2.0 over the window
  CHECK_FALSE(g.settled);
  const SheddingFigures none = shedding_figures(t, drag, lift, 9.99, 1.0, 0.1);
  CHECK(none.periods == 0);
  CHECK_FALSE(none.settled);
}
