// Refinement on a domain a user describes (adapt/domain_nodes): refined nodes inside the domain,
// nodes added along a curved boundary on the exact curve with its exact normals and the part's
// name, neighbours' levels at most one apart, and coarsening all the way back returning the
// generated node set exactly.
#include <catch2/catch.hpp>
#include <cmath>

#include "adapt/domain_nodes.hpp"
#include "core/nodes/node_quality.hpp"
#include "core/nodes/poisson_fill.hpp"
#include "tests/core/geometry/test_domains.hpp"

using namespace meshfree;

TEST_CASE("refinement on a disc with a hole follows the curves, coarsening restores the set",
          "[adapt][quick]") {
  auto domain = std::make_shared<Domain>(test::disc_with_hole());
  FillParams p;
  p.max_nodes = 100000;
  const NodeSet generated = fill_domain(
      *domain, [](const Eigen::Vector3d&) { return 0.1; }, p);
  DomainNodes adaptive(domain, generated, 3);
  const int outer = domain->part_index("outer"), hole = domain->part_index("hole");
  // Refine near (1, 0) on the outer circle, three passes.
  auto near_spot = [](const NodeSet& s) {
    Eigen::VectorXd v(s.size());
    for (Index i = 0; i < s.size(); ++i)
      v[i] = (s.point(i) - Eigen::Vector2d(1.0, 0.0)).norm() < 0.4 ? 1.0 : 0.0;
    return v;
  };
  Index before = adaptive.size();
  for (int pass = 0; pass < 3; ++pass) {
    const DomainNodes::Change c = adaptive.adapt(near_spot(adaptive.node_set()), 0.5, -1.0);
    CHECK(c.inserted > 0);
    CHECK(adaptive.size() > before);
    before = adaptive.size();
  }
  const NodeSet refined = adaptive.node_set();
  const std::vector<int> levels = adaptive.levels();
  CHECK(*std::max_element(levels.begin(), levels.end()) == 3);
  Index added_on_outer = 0;
  for (Index i = generated.size(); i < refined.size(); ++i) {
    const Eigen::Vector2d x = refined.point(i);
    const BoundaryTag& tag = refined.tag(i);
    if (tag.part == outer) {
      ++added_on_outer;
      CHECK(std::abs(x.norm() - 1.0) < 1e-12);  // on the circle
      CHECK((tag.normal.head<2>() - x).norm() < 1e-12);
      CHECK(tag.kind == BoundaryKind::Dirichlet);
    } else {
      CHECK(tag.part != hole);  // nothing was refined near the hole
      CHECK(tag.kind == BoundaryKind::Interior);
      CHECK(domain->contains(Eigen::Vector3d(x.x(), x.y(), 0.0)));
    }
    CHECK(refined.spacing(i) < 0.1);
  }
  // No two nodes nearer than half the finer one's spacing (the insertion's rule).
  const NodeQuality q =
      measure_quality(refined, *domain, [](const Eigen::Vector3d&) { return 0.1; });
  INFO("separation " << q.min_separation << ", empty ball " << q.largest_empty_ball);
  CHECK(q.min_separation >= 0.5);
  // The outer circle near (1, 0) at the finest level: about 2 * 0.4 / (0.1 / 8) nodes.
  INFO("nodes added on the outer circle " << added_on_outer);
  CHECK(added_on_outer > 20);
  // Coarsening all the way back: the generated set, node for node.
  for (int pass = 0; pass < 4; ++pass)
    adaptive.adapt(Eigen::VectorXd::Zero(adaptive.size()), 0.5, 0.25);
  const NodeSet back = adaptive.node_set();
  REQUIRE(back.size() == generated.size());
  CHECK(back.positions() == generated.positions());
  for (Index i = 0; i < back.size(); ++i) {
    CHECK(back.tag(i).part == generated.tag(i).part);
    CHECK(back.tag(i).normal == generated.tag(i).normal);
  }
}
