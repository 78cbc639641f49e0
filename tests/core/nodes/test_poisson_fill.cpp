// The advancing-front Poisson-disk fill of a domain a user describes (core/nodes/poisson_fill,
// Slak & Kosec 2019): every node inside, the separation it promises, no hole larger than the
// spacing, deterministic for a seed, and an RBF-FD Poisson problem on the nodes converging at
// the method's order.
#include <Eigen/SparseLU>
#include <catch2/catch.hpp>

#include "core/common/errors.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/nodes/poisson_fill.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "tests/core/geometry/test_domains.hpp"
#include "tests/core/nodes/poisson_solve.hpp"

using namespace meshfree;
using meshfree::test::disc_with_hole;

namespace {

NodeSet fill(const Domain& d, double h, std::uint64_t seed = 1) {
  FillParams p;
  p.seed = seed;
  p.max_nodes = 1000000;
  return fill_domain(
      d, [h](const Eigen::Vector3d&) { return h; }, p);
}

}  // namespace

TEST_CASE("the fill of a disc with a hole: inside, separated, no empty disc beyond h",
          "[core][nodes][quick]") {
  const Domain d = disc_with_hole();
  const double h = 0.03;
  const NodeSet nodes = fill(d, h);
  const NeighbourSearch search(nodes);
  double min_interior = INFINITY, min_all = INFINITY;
  Index boundary = 0;
  for (Index i = 0; i < nodes.size(); ++i) {
    const Eigen::Vector3d x(nodes.coord(i, 0), nodes.coord(i, 1), 0.0);
    if (nodes.is_boundary(i)) {
      ++boundary;
      CHECK(nodes.tag(i).part >= 0);
    } else {
      CHECK(d.contains(x));
    }
    const std::vector<Index> nn = search.nearest(nodes.point_data(i), 2);
    const double sep = (nodes.point(nn[1]) - nodes.point(i)).norm() / h;
    min_all = std::min(min_all, sep);
    if (!nodes.is_boundary(i) && !nodes.is_boundary(nn[1]))
      min_interior = std::min(min_interior, sep);
  }
  CHECK(min_interior >= 1.0 - 1e-9);  // the fill's promise
  CHECK(min_all >= 0.85);             // boundary spacing is h rounded to close each circle
  // The largest empty disc centred in the domain, sampled on a fine grid.
  double empty = 0.0;
  for (double x = -1.0; x <= 1.0; x += h / 8)
    for (double y = -1.0; y <= 1.0; y += h / 8) {
      const Eigen::Vector3d p(x, y, 0.0);
      if (!d.contains(p)) continue;
      const double q[2] = {x, y};
      const Index j = search.nearest(q, 1)[0];
      empty = std::max(empty, (nodes.point(j) - Eigen::Vector2d(x, y)).norm() / h);
    }
  CHECK(empty < 1.0);
  // The node count against the area: a Poisson-disk set of radius h holds between the densest
  // packing's 2 / (sqrt(3) h^2) and half of it.
  const double area = M_PI * (1.0 - 0.16);
  const double density = double(nodes.size() - boundary) / area * h * h;
  CHECK(density > 0.6);
  CHECK(density < 2.0 / std::sqrt(3.0));
}

TEST_CASE("the fill is deterministic for a seed, another seed gives other nodes",
          "[core][nodes][quick]") {
  const Domain d = disc_with_hole();
  const NodeSet a = fill(d, 0.05, 7), b = fill(d, 0.05, 7), c = fill(d, 0.05, 8);
  REQUIRE(a.size() == b.size());
  CHECK(a.positions() == b.positions());
  CHECK((c.size() != a.size() || c.positions() != a.positions()));
  FillParams tight;
  tight.max_nodes = 100;
  CHECK_THROWS_WITH(fill_domain(
                        d, [](const Eigen::Vector3d&) { return 0.05; }, tight),
                    Catch::Contains("more than 100 nodes"));
}

TEST_CASE("RBF-FD Poisson on the filled disc with a hole converges at second order",
          "[core][nodes]") {
  const Domain d = disc_with_hole();
  auto exact = [](const Eigen::VectorXd& x) {
    return std::sin(2.0 * x[0]) * std::cos(x[1]) + x[0] * x[1];
  };
  auto laplacian = [](const Eigen::VectorXd& x) {
    return -5.0 * std::sin(2.0 * x[0]) * std::cos(x[1]);
  };
  std::vector<double> hs, errors;
  for (double h : {0.08, 0.04, 0.02}) {
    hs.push_back(h);
    errors.push_back(test::poisson_max_error(fill(d, h), exact, laplacian));
  }
  const double order = std::log(errors[0] / errors[2]) / std::log(hs[0] / hs[2]);
  INFO("max errors " << errors[0] << ", " << errors[1] << ", " << errors[2] << ", order " << order);
  CHECK(errors[2] < 1e-3);
  CHECK(order > 1.8);
}

TEST_CASE("the fill's bound is --max-nodes or what the machine's memory holds, whichever is less",
          "[core][nodes][quick]") {
  FillParams p;
  bound_fill(p, 100, 1500.0);
  CHECK(p.max_nodes == 100);
  CHECK(p.bound == "--max-nodes");
  bound_fill(p, 1000000000000L, 1500.0);
  CHECK(double(p.max_nodes) == Approx(memory_share * machine_memory_bytes() / 1500.0));
  CHECK_THAT(p.bound, Catch::Contains("% of the ") && Catch::Contains(" GB this run may use"));
  p.max_nodes = 50;
  CHECK_THROWS_WITH(fill_domain(
                        disc_with_hole(), [](const Eigen::Vector3d&) { return 0.05; }, p),
                    Catch::Contains("more than 50 nodes (the most whose memory fits in 90% of"));
}
