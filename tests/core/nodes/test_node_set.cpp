// Node sets and generators (SPEC §1): spacing, volumes, boundary tags and normals, and the
// version counter that makes stale operators refuse to be used.
#include <catch2/catch.hpp>

#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

TEST_CASE("uniform grids carry spacing and volume and boundary tags", "[core][nodes][quick]") {
  for (int dim = 1; dim <= 3; ++dim) {
    const int n = 5;
    const NodeSet nodes = uniform_grid(dim, n);
    REQUIRE(nodes.size() == static_cast<Index>(std::pow(n, dim)));
    double total = 0.0;
    Index boundary = 0;
    for (Index i = 0; i < nodes.size(); ++i) {
      CHECK(nodes.spacing(i) == Approx(0.25));
      CHECK(nodes.volume(i) == Approx(std::pow(0.25, dim)));
      total += nodes.volume(i);
      if (!nodes.is_boundary(i)) continue;
      ++boundary;
      const BoundaryTag& t = nodes.tag(i);
      CHECK(t.normal.norm() == Approx(1.0));
      for (int a = 0; a < dim; ++a) {
        const double x = nodes.coord(i, a);
        CHECK(t.on_side(a, false) == (x == 0.0));
        CHECK(t.on_side(a, true) == (x == 1.0));
        if (x == 0.0) CHECK(t.normal[a] < 0.0);
        if (x == 1.0) CHECK(t.normal[a] > 0.0);
      }
    }
    CHECK(boundary == nodes.size() - static_cast<Index>(std::pow(n - 2, dim)));
    CHECK(total == Approx(std::pow(1.25, dim)));  // full cells at the ends: (n * dx)^d
  }
}

TEST_CASE("graded tensor grid: local spacing and cell widths", "[core][nodes][quick]") {
  const NodeSet nodes = tensor_grid({{0.0, 0.1, 0.3, 0.6, 1.0}});
  CHECK(nodes.spacing(0) == Approx(0.1));
  CHECK(nodes.spacing(2) == Approx(0.3));  // larger of the two gaps
  CHECK(nodes.volume(2) == Approx(0.25));  // (0.2 + 0.3) / 2
  CHECK(nodes.volume(4) == Approx(0.4));
}

TEST_CASE("operators refuse to be used after the node set changes", "[core][nodes][quick]") {
  NodeSet nodes = uniform_grid(2, 7);
  MethodParams p;
  auto engine = make_engine(p, 2);
  const Operators ops = build_operators(nodes, *engine);
  CHECK_NOTHROW(ops.get(Op::Dx));
  const auto v = nodes.version();
  nodes.set_point(24, nodes.point(24) + Eigen::Vector2d(0.01, 0.0));
  CHECK(nodes.version() != v);
  CHECK_THROWS_WITH(ops.get(Op::Dx), Catch::Contains("node set changed"));
}

TEST_CASE("a neighbour index refuses queries after its node set changes", "[core][nodes][quick]") {
  NodeSet nodes = uniform_grid(2, 5);
  const NeighbourSearch search(nodes);
  CHECK(search.within(nodes.point_data(0), 0.3).size() == 3);  // the corner and two neighbours
  nodes.set_spacing(0, 0.3);
  CHECK_THROWS_WITH(search.within(nodes.point_data(0), 0.3), Catch::Contains("changed"));
}

TEST_CASE("bad generator input names the parameter", "[core][nodes][quick]") {
  CHECK_THROWS_WITH(uniform_grid(2, 1), Catch::Contains("n = 1"));
  CHECK_THROWS_WITH(uniform_grid(4, 5), Catch::Contains("dim = 4"));
  CHECK_THROWS_WITH(tensor_grid({{0.0, 0.5, 0.4}}), Catch::Contains("increase"));
}
