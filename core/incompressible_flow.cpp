#include "core/incompressible_flow.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "core/time_loop.hpp"

namespace meshfree {

void FlowParams::validate() const {
  require_param(nu > 0.0 && std::isfinite(nu), "nu", nu, "> 0");
  require_param(gamma >= 0.0, "--gamma", gamma, ">= 0 (0: dx^2/(4 dt))");
  require_param(div_tol > 0.0, "--div-tol", div_tol, "> 0");
}

IncompressibleFlow::IncompressibleFlow(const NodeSet& nodes, const Operators& ops,
                                       const std::vector<Index>& walls,
                                       std::function<Eigen::Vector2d(Index)> wall_velocity,
                                       const FlowParams& params, const ActiveScalar* scalar)
    : nodes_(nodes),
      ops_(ops),
      walls_(walls),
      wall_velocity_(std::move(wall_velocity)),
      params_(params),
      has_scalar_(scalar != nullptr),
      scalar_(scalar ? *scalar : ActiveScalar{}),
      projection_(nodes, ops, walls, walls.empty() ? 0 : walls.front()),
      v_(Fields::Zero(nodes.size(), scalar ? 3 : 2)),
      gx_(nodes.size(), scalar ? 3 : 2),
      gy_(nodes.size(), scalar ? 3 : 2),
      lap_(nodes.size(), scalar ? 3 : 2),
      p_(Eigen::VectorXd::Zero(nodes.size())),
      px_(nodes.size()),
      py_(nodes.size()) {
  params_.validate();
  if (has_scalar_) {
    if (scalar_.bc == nullptr) throw InputError("IncompressibleFlow: the active scalar needs its boundary insertion");
    require_param(scalar_.diffusivity > 0.0 && std::isfinite(scalar_.diffusivity), "scalar diffusivity",
                  scalar_.diffusivity, "> 0");
  }
  const SparseMatrix lap = without_rows(ops.get(Op::Laplacian), walls);
  rho_lap_ = spectral_radius_estimate(lap);
  rho_grad_ = spectral_radius_estimate(without_rows(ops.get(Op::Dx), walls)) +
              spectral_radius_estimate(without_rows(ops.get(Op::Dy), walls));
  min_dx_ = nodes.min_spacing();
  if (has_scalar_) {
    // The scalar's diffusion limit from the Laplacian it really sees: boundary values
    // eliminated (homogeneous data), which the Neumann rows change.
    std::vector<Index> fixed = scalar_.bc->dirichlet();
    fixed.insert(fixed.end(), scalar_.bc->neumann().begin(), scalar_.bc->neumann().end());
    const SparseMatrix lap_t = without_rows(ops.get(Op::Laplacian), fixed);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nodes.size());
    Fields work(nodes.size(), 1);
    rho_scalar_ = spectral_radius_estimate(
        [&](const Fields& x, Fields& y) {
          work = x;
          scalar_.bc->apply(work.col(0), zero);
          apply(lap_t, work, y);
        },
        nodes.size());
  }
  if (params_.pressure == PressureMode::Iterate) {
    // The iteration multiplies the divergence by (1 + dt gamma D.G): it converges only for
    // gamma < 2 / (dt rho(D.G)), which for the meshfree operators is below the paper's
    // dx^2 / (4 dt) (rho(D.G) is about 20/dx^2 for the local RBF, not 8/dx^2).
    Fields tx(nodes.size(), 1), ty(nodes.size(), 1), sx(nodes.size(), 1);
    rho_div_grad_ = spectral_radius_estimate(
        [&](const Fields& x, Fields& y) {
          apply(ops.get(Op::Dx), x, tx);
          apply(ops.get(Op::Dy), x, ty);
          apply(ops.get(Op::Dx), tx, y);
          apply(ops.get(Op::Dy), ty, sx);
          y += sx;
        },
        nodes.size());
  }
  impose_walls(v_);
  const Index n = nodes.size();
  integrator_ = std::make_unique<ExplicitIntegrator>(
      params_.scheme, n, v_.cols(),
      [this](double, const Fields& v, Fields& dvdt) {
        apply(ops_.get(Op::Dx), v, gx_);
        apply(ops_.get(Op::Dy), v, gy_);
        apply(ops_.get(Op::Laplacian), v, lap_);
        const Index m = v.rows();
#pragma omp parallel for schedule(static) if (m >= kParallelRows)
        for (Index i = 0; i < m; ++i) {
          const double u0 = v(i, 0), u1 = v(i, 1);
          dvdt(i, 0) = params_.nu * lap_(i, 0) - (u0 * gx_(i, 0) + u1 * gy_(i, 0)) + params_.body_force[0] - px_[i];
          dvdt(i, 1) = params_.nu * lap_(i, 1) - (u0 * gx_(i, 1) + u1 * gy_(i, 1)) + params_.body_force[1] - py_[i];
        }
        if (!has_scalar_) return;
        const double kappa = scalar_.diffusivity, bx = scalar_.buoyancy[0], by = scalar_.buoyancy[1];
        const double tref = scalar_.reference;
#pragma omp parallel for schedule(static) if (m >= kParallelRows)
        for (Index i = 0; i < m; ++i) {
          const double u0 = v(i, 0), u1 = v(i, 1), dT = v(i, 2) - tref;
          dvdt(i, 0) += bx * dT;
          dvdt(i, 1) += by * dT;
          dvdt(i, 2) = kappa * lap_(i, 2) - (u0 * gx_(i, 2) + u1 * gy_(i, 2));
        }
      },
      [this](double, Fields& v) { impose_walls(v); });
}

void IncompressibleFlow::impose_walls(Fields& v) const {
  for (Index i : walls_) {
    const Eigen::Vector2d w = wall_velocity_(i);
    v(i, 0) = w[0];
    v(i, 1) = w[1];
  }
  if (has_scalar_) scalar_.bc->apply(v.col(2));
}

double IncompressibleFlow::stable_dt(double safety, double vmax) const {
  const double diffusion = std::max(params_.nu * rho_lap_, has_scalar_ ? scalar_.diffusivity * rho_scalar_ : 0.0);
  return stable_time_step(params_.scheme, {diffusion, vmax * rho_grad_}, safety);
}

int IncompressibleFlow::step(double t, double dt) {
  // Predictor with the old pressure gradient (incremental pressure correction, SPEC §5).
  px_.noalias() = ops_.get(Op::Dx) * p_;
  py_.noalias() = ops_.get(Op::Dy) * p_;
  integrator_->step(t, dt, v_);
  if (params_.pressure == PressureMode::Direct) {
    p_ += projection_.project(v_, dt);
    return 0;
  }
  const double gamma = params_.gamma > 0.0 ? params_.gamma
                                           : std::min(min_dx_ * min_dx_ / (4.0 * dt), 1.0 / (dt * rho_div_grad_));
  return projection_.iterate(v_, p_, dt, gamma, params_.div_tol, params_.max_iterations);
}

}  // namespace meshfree
