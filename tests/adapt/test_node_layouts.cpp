// The layouts a 2D case runs on (adapt/node_layouts): the axis step is the eq-12 grid's (its
// reciprocal integrates to n - 1 intervals), and the scattered layout is as dense as the grid.
#include <catch2/catch.hpp>
#include <cmath>

#include "adapt/node_layouts.hpp"
#include "core/common/errors.hpp"

using namespace meshfree;

TEST_CASE("node layouts: the axis step matches the eq-12 grid", "[adapt][layout][quick]") {
  for (Grading g : {Grading::Uniform, Grading::Chebyshev}) {
    const int n = 33;
    // Midpoint rule for the integral of 1 / step over [0, 1]: the number of intervals.
    double intervals = 0.0;
    const int m = 20000;
    for (int k = 0; k < m; ++k) intervals += 1.0 / axis_step(g, n, (k + 0.5) / m) / m;
    INFO(grading_name(g));
    CHECK(intervals == Approx(n - 1).epsilon(1e-4));
    // The step at the centre of the grid against the grid's own centre spacing.
    const std::vector<double> x = graded_axis(g, n);
    CHECK(axis_step(g, n, 0.5) == Approx(x[n / 2 + 1] - x[n / 2]).epsilon(1e-2));
  }
  CHECK(axis_step(Grading::Chebyshev, 33, 0.0) / axis_step(Grading::Chebyshev, 33, 0.5) ==
        Approx(std::sqrt(0.5)));
}

TEST_CASE("node layouts: scattered nodes are about as many as the grid's",
          "[adapt][layout][quick]") {
  for (Grading g : {Grading::Uniform, Grading::Chebyshev}) {
    const NodeSet grid = layout_nodes(NodeLayout::Grid, g, 21);
    const NodeSet scattered = layout_nodes(NodeLayout::Scattered, g, 21);
    INFO(grading_name(g) << ": " << scattered.size() << " scattered nodes, " << grid.size()
                         << " grid nodes");
    CHECK(grid.size() == 441);
    CHECK(std::abs(scattered.size() - grid.size()) < 0.15 * grid.size());
  }
  CHECK(node_layout_from_name("scattered") == NodeLayout::Scattered);
  CHECK_THROWS_AS(node_layout_from_name("random"), InputError);
}
