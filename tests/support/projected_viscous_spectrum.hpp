// Test support: the largest real part of the projected viscous operator P L, times dx_min^2,
// that the incompressible march integrates (core/flow/incompressible_flow, SPEC §5): the velocity
// at the non-wall nodes of a 2D node set with no-slip walls (its boundary nodes), L its Laplacian
// and P the pressure projection of core/flow/pressure_projection (D.P.G with n.grad phi = 0 at the
// walls). The DAE u' = nu L u - G p, D.u = 0 is u' = nu P L u, so a positive eigenvalue here
// grows under the march at any dt, while the Laplacian alone may be stable.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/flow/pressure_projection.hpp"
#include "core/operators/operators.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/weights/engine_registry.hpp"
#include "support/laplacian_spectrum.hpp"

namespace meshfree::test {

inline double max_real_projected_viscous_eigenvalue(const NodeSet& nodes, const MethodParams& p) {
  auto engine = make_engine(p, nodes.dim());
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  const Operators ops = build_operators(nodes, *engine, wanted);
  std::vector<Index> walls, inner;
  for (Index i = 0; i < nodes.size(); ++i) (nodes.is_boundary(i) ? walls : inner).push_back(i);
  PressureProjection projection(nodes, ops, walls, pinned_wall(FlowPartition{}, walls),
                                FlowPartition{});
  const Index m = Index(inner.size());
  const SparseMatrix& lap = ops.get(Op::Laplacian);
  Eigen::MatrixXd pl(2 * m, 2 * m);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(nodes.size());
  for (Index c = 0; c < m;
       ++c) {  // column c: the unit velocity at inner[c], in u (k = c) and in v (k = c + m)
    e[inner[c]] = 1.0;
    const Eigen::VectorXd le = lap * e;
    e[inner[c]] = 0.0;
    for (int component = 0; component < 2; ++component) {
      const Index k = c + component * m;
      Fields v = Fields::Zero(nodes.size(), 2);  // zero at the walls
      for (Index r = 0; r < m; ++r) v(inner[r], component) = le[inner[r]];
      projection.project(v, 1.0);  // P does not depend on dt
      for (Index r = 0; r < m; ++r) {
        pl(r, k) = v(inner[r], 0);
        pl(r + m, k) = v(inner[r], 1);
      }
    }
  }
  return max_real_part(pl) * nodes.min_spacing() * nodes.min_spacing();
}

}  // namespace meshfree::test
