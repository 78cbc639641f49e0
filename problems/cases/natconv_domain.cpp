#include "problems/cases/natconv_domain.hpp"

namespace meshfree {

// SPEC §6.6 temperature conditions: Dirichlet 1 on x = 0 and 0 on x = 1 (corners included),
// adiabatic (Neumann 0, normal -y / +y) on the rest of y = 0 and y = 1. Every boundary node is
// a no-slip wall; its tag's normal (used by the pressure rows) is kept.
std::vector<Index> tag_natconv_boundaries(NodeSet& nodes) {
  std::vector<Index> walls;
  for (Index i = 0; i < nodes.size(); ++i) {
    if (!nodes.is_boundary(i)) continue;
    walls.push_back(i);
    BoundaryTag t = nodes.tag(i);
    if (t.on_side(0, false) || t.on_side(0, true)) {
      t.kind = BoundaryKind::Dirichlet;
      t.value = t.on_side(0, false) ? 1.0 : 0.0;
    } else {
      t.kind = BoundaryKind::Neumann;
      t.value = 0.0;
      t.normal = Eigen::Vector3d(0.0, t.on_side(1, true) ? 1.0 : -1.0, 0.0);
    }
    nodes.set_tag(i, t);
  }
  return walls;
}

NatconvDomain::NatconvDomain(const NatconvParams& params, int n, const ProcessGroup& group)
    : SplitDomain(group, graded_grid(params.grading, 2, n)) {
  tag_natconv_boundaries(nodes_);  // every boundary node is a wall
  engine_ = make_engine(params.method, 2);
  // The temperature's Neumann rows use neumann_row_method's gradient (engine_registry.hpp).
  neumann_engine_ = make_engine(neumann_row_method(params.method), 2);
  const Op ops_wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  split(*engine_, neumann_engine_.get(), ops_wanted,
        [](const BoundaryTag& t) { return t.kind != BoundaryKind::Interior; });
  const Op grad_ops[] = {Op::Dx, Op::Dy};
  neumann_gradient_ = owned_row_operators(block_, nodes_, *neumann_engine_, grad_ops, 1);
  t_bc_ = std::make_unique<BoundaryInsertion>(row_nodes(), neumann_gradient_,
                                              block_exchange(group, block_));
}

void NatconvDomain::insert_temperature(Fields& t) { t_bc_->apply(t.col(0)); }

ActiveScalar NatconvDomain::temperature(double ra, double pr) {
  ActiveScalar t;
  t.diffusivity = 1.0;
  t.buoyancy = Eigen::Vector2d(0.0, ra * pr);
  t.reference = 0.5;
  t.bc = t_bc_.get();
  return t;
}

}  // namespace meshfree
