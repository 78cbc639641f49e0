// The Chebyshev-like axis of paper eq 12: exact end points, symmetric, increasing, the spacing
// finest at the ends with a centre-to-end ratio tending to sqrt(2); values against the formula.
#include <catch2/catch.hpp>
#include <cmath>

#include "adapt/graded_layouts.hpp"
#include "core/common/errors.hpp"

using namespace meshfree;

TEST_CASE("eq-12 graded axis", "[adapt][graded][quick]") {
  const int n = 41;
  const std::vector<double> x = graded_axis(Grading::Chebyshev, n);
  REQUIRE(x.size() == static_cast<std::size_t>(n));
  CHECK(x.front() == 0.0);
  CHECK(x.back() == 1.0);
  CHECK(x[n / 2] == 0.5);
  for (int k = 0; k < n; ++k) {
    const double formula =
        0.5 * (1.0 - std::sqrt(2.0) * std::cos(M_PI / 4 + k * M_PI / (2.0 * (n - 1))));
    CHECK(x[k] == Approx(formula).margin(1e-14));
    CHECK(x[k] + x[n - 1 - k] == Approx(1.0).margin(1e-15));
    if (k > 0) CHECK(x[k] > x[k - 1]);
  }
  const double end = x[1] - x[0], centre = x[n / 2 + 1] - x[n / 2];
  CHECK(centre / end == Approx(std::sqrt(2.0)).epsilon(0.03));  // chord ratio 1.387 at n = 41
  const NodeSet g = graded_grid(Grading::Chebyshev, 2, n);
  CHECK(g.size() == n * n);
  CHECK(g.min_spacing() == Approx(end).epsilon(1e-12));
  CHECK_THROWS_AS(grading_from_name("tanh"), InputError);
  CHECK(graded_axis(Grading::Uniform, 5)[1] == 0.25);
}
