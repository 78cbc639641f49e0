// The Poisson problem of poisson_domain.cpp and poisson_distributed.cpp: -lap u = f on the unit
// disc minus an elliptic hole, exact solution u = sin(2x) cos(3y); u given on the outer circle
// (Dirichlet), du/dn on the hole (Neumann), each attached by the boundary part's name.
#pragma once

#include <cmath>
#include <meshfree/operators.hpp>

namespace disc_with_hole {

inline double exact(const Eigen::Vector2d& x) { return std::sin(2 * x[0]) * std::cos(3 * x[1]); }
inline Eigen::Vector2d exact_gradient(const Eigen::Vector2d& x) {
  return {2 * std::cos(2 * x[0]) * std::cos(3 * x[1]),
          -3 * std::sin(2 * x[0]) * std::sin(3 * x[1])};
}

// The domain: a disc named "outer" minus an ellipse named "hole".
inline meshfree::Domain make_domain() {
  meshfree::Domain domain(2);
  domain.add(meshfree::make_ellipse({0.0, 0.0}, 1.0, 1.0, "outer"), meshfree::Combine::Union,
             "disc");
  domain.add(meshfree::make_ellipse({0.2, 0.1}, 0.35, 0.2, "hole"), meshfree::Combine::Difference,
             "hole");
  return domain;
}

// Nodes at spacing h (Poisson-disk fill), and the boundary conditions by part name.
inline meshfree::NodeSet make_nodes(const meshfree::Domain& domain, double h) {
  using namespace meshfree;
  FillParams fill;
  fill.max_nodes = 2'000'000;
  NodeSet nodes = fill_domain(
      domain, [h](const Eigen::Vector3d&) { return h; }, fill);
  const int hole = domain.part_index("hole");
  for (Index i = 0; i < nodes.size(); ++i) {
    if (!nodes.is_boundary(i)) continue;
    BoundaryTag tag = nodes.tag(i);
    const Eigen::Vector2d x = nodes.point(i);
    if (tag.part == hole) {
      tag.kind = BoundaryKind::Neumann;
      tag.value = exact_gradient(x).dot(tag.normal.head<2>());
    } else {
      tag.kind = BoundaryKind::Dirichlet;
      tag.value = exact(x);
    }
    nodes.set_tag(i, tag);
  }
  return nodes;
}

}  // namespace disc_with_hole
