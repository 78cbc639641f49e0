#include "problems/cases/cavity_domain.hpp"

#include <cmath>

namespace meshfree {

namespace {

const Eigen::Vector2d kApex[2] = {{0.0, 1.0}, {1.0, 1.0}};

}  // namespace

CavityDomain::CavityDomain(const CavityParams& params, int n, const ProcessGroup& group)
    : SplitDomain(group, graded_grid(params.grading, 2, n)),
      lid_(params.lid_velocity),
      subtract_(params.subtract_corner_singularity),
      corners_{CornerStokesFlow({0.0, 1.0}, {1.0, 0.0}, {0.0, -1.0}, params.lid_velocity),
               CornerStokesFlow({1.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}, -params.lid_velocity)},
      method_(params.method) {
  engine_ = make_engine(method_, 2);
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  split(*engine_, nullptr, wanted,
        [](const BoundaryTag& t) { return t.kind == BoundaryKind::Dirichlet; });
  const NodeSet& rows = row_nodes();
  if (subtract_) {
    background_.velocity.resize(block_.owned_count(), 2);
    background_.gradient.resize(block_.owned_count(), 4);
    for (Index i = 0; i < block_.owned_count(); ++i) {
      const Eigen::Vector2d x(rows.coord(i, 0), rows.coord(i, 1));
      const Eigen::Vector2d u = background_velocity(i);
      background_.velocity(i, 0) = u[0];
      background_.velocity(i, 1) = u[1];
      const Eigen::Matrix2d g = corners_[0].gradient(x) + corners_[1].gradient(x);
      background_.gradient.row(i) << g(0, 0), g(0, 1), g(1, 0), g(1, 1);
    }
    // The gradient is infinite at the apexes (wall nodes, never used there).
    background_.gradient =
        background_.gradient.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
  }
}

Eigen::Vector2d CavityDomain::physical_wall_velocity(Index i) const {
  // The lid: y = 1, corners excluded.
  const BoundaryTag& t = row_nodes().tag(i);
  const bool lid = t.on_side(1, true) && !t.on_side(0, false) && !t.on_side(0, true);
  return Eigen::Vector2d(lid ? lid_ : 0.0, 0.0);
}

Eigen::Vector2d CavityDomain::background_velocity(Index i) const {
  // At an apex node the singular part's value is taken as the physical one, so that w is
  // continuous there.
  const Eigen::Vector2d x(row_nodes().coord(i, 0), row_nodes().coord(i, 1));
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  for (int c = 0; c < 2; ++c)
    v += (x - kApex[c]).norm() < 1e-12 ? physical_wall_velocity(i) : corners_[c].velocity(x);
  return v;
}

Eigen::Vector2d CavityDomain::wall_velocity(Index i) const {
  return subtract_ ? Eigen::Vector2d(physical_wall_velocity(i) - background_velocity(i))
                   : physical_wall_velocity(i);
}

Fields CavityDomain::total_velocity(const Fields& w) const {
  Fields v = w;
  if (!subtract_) return v;
  v += background_.velocity;
  for (Index i : walls_) {
    const Eigen::Vector2d u = physical_wall_velocity(i);
    v(i, 0) = u[0];
    v(i, 1) = u[1];
  }
  return v;
}

Eigen::VectorXd CavityDomain::total_pressure(const Eigen::VectorXd& p, double nu) const {
  Eigen::VectorXd out = p;
  if (!subtract_) return out;
  for (Index i = 0; i < rows(); ++i) {
    const Eigen::Vector2d x(row_nodes().coord(i, 0), row_nodes().coord(i, 1));
    const double ps = corners_[0].pressure(x, nu) + corners_[1].pressure(x, nu);
    if (std::isfinite(ps)) out[i] += ps;
  }
  return out;
}

Eigen::VectorXd CavityDomain::vorticity(const Fields& w) const {
  Eigen::VectorXd vort = apply(Op::Dx, w.col(1)) - apply(Op::Dy, w.col(0));
  if (subtract_) vort += background_.gradient.col(2) - background_.gradient.col(1);
  return vort;
}

}  // namespace meshfree
