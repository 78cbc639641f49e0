#include "core/flow/incompressible_flow.hpp"

#include <bit>
#include <chrono>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/time/imex_integrator.hpp"
#include "core/time/time_loop.hpp"

namespace meshfree {

StepLimit step_limit_from_name(const std::string& name, const std::string& bound_name) {
  if (name == "auto") return StepLimit::Auto;
  if (name == "local") return StepLimit::Local;
  if (name == bound_name) return StepLimit::Bound;
  throw InputError("invalid parameter --step-limit = " + name + ": must be auto, local or " +
                   bound_name);
}

std::string step_limit_name(StepLimit s, const std::string& bound_name) {
  return s == StepLimit::Auto ? "auto" : s == StepLimit::Local ? "local" : bound_name;
}

void FlowParams::validate() const {
  require_param(nu > 0.0 && std::isfinite(nu), "nu", nu, "> 0");
  require_param(gamma >= 0.0, "--gamma", gamma, ">= 0 (0: dx^2/(4 dt))");
  require_param(div_tol > 0.0, "--div-tol", div_tol, "> 0");
  require_param(max_iterations >= 1, "--max-iterations", max_iterations, ">= 1");
  require_param(hyperviscosity >= 0.0 && std::isfinite(hyperviscosity), "--hyperviscosity",
                hyperviscosity, ">= 0");
  require_param(projection_wall_smoothing >= 0.0 && std::isfinite(projection_wall_smoothing),
                "--wall-pressure-smoothing", projection_wall_smoothing, ">= 0");
  if (projection_wall_smoothing > 0.0 && pressure == PressureMode::Iterate)
    throw InputError("--wall-pressure-smoothing = " + std::to_string(projection_wall_smoothing) +
                     ": the projection's smoothed wall rows take --pressure direct");
  if (pressure == PressureMode::Iterate) return;
  const FlowParams d;
  const std::string applies = "applies only with --pressure iterate (this run: --pressure direct)";
  refuse_unused(gamma != d.gamma, "--gamma", gamma, applies);
  refuse_unused(div_tol != d.div_tol, "--div-tol", div_tol, applies);
  refuse_unused(max_iterations != d.max_iterations, "--max-iterations", max_iterations, applies);
}

IncompressibleFlow::IncompressibleFlow(const NodeSet& nodes, const Operators& ops,
                                       const std::vector<Index>& walls,
                                       std::function<Eigen::Vector2d(Index)> wall_velocity,
                                       const FlowParams& params, const ActiveScalar* scalar,
                                       const BackgroundFlow* background,
                                       const FlowPartition& partition,
                                       const std::vector<Index>& outflow)
    : nodes_(nodes),
      ops_(ops),
      own_group_(MPI_COMM_SELF),
      own_block_(one_process_block(ops.get(Op::Dx).rows())),
      partition_(partition.block ? partition : FlowPartition{&own_group_, &own_block_}),
      walls_(walls),
      wall_velocity_(std::move(wall_velocity)),
      params_(params),
      has_scalar_(scalar != nullptr),
      scalar_(scalar ? *scalar : ActiveScalar{}),
      has_background_(background != nullptr),
      background_(background ? *background : BackgroundFlow{}),
      projection_(nodes, ops, walls,
                  partition_.split() || !walls.empty() ? pinned_wall(partition_, walls) : 0,
                  partition_, outflow, params.projection_wall_smoothing),
      v_(Fields::Zero(ops.get(Op::Dx).rows(), scalar ? 3 : 2)),
      gx_(v_.rows(), v_.cols()),
      gy_(v_.rows(), v_.cols()),
      lap_(v_.rows(), v_.cols()),
      p_(Eigen::VectorXd::Zero(v_.rows())),
      px_(v_.rows()),
      py_(v_.rows()) {
  params_.validate();
  if (!outflow.empty() && partition_.split())
    throw InputError("IncompressibleFlow: an outflow on one process only (yet)");
  if (!outflow.empty() && params_.pressure == PressureMode::Iterate)
    throw InputError(
        "invalid parameter --pressure = iterate: the iteration has no outflow rows; use direct");
  const ProcessGroup& group = *partition_.group;
  const DistributedBlock& block = *partition_.block;
  const Index n = v_.rows();  // the rows: every node, or the owned ones
  if (has_scalar_) {
    if (scalar_.bc == nullptr)
      throw InputError("IncompressibleFlow: the active scalar needs its boundary insertion");
    require_param(scalar_.diffusivity > 0.0 && std::isfinite(scalar_.diffusivity),
                  "scalar diffusivity", scalar_.diffusivity, "> 0");
  }
  if (has_background_) {
    if (background_.velocity.rows() != n || background_.velocity.cols() != 2 ||
        background_.gradient.rows() != n || background_.gradient.cols() != 4)
      throw InputError(
          "IncompressibleFlow: the background flow must be N x 2 (velocity) and N x 4 (gradient)");
    // Values may be infinite at a singular corner (a wall node, whose rows are imposed).
    background_.velocity =
        background_.velocity.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
    background_.gradient =
        background_.gradient.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
  }
  const SparseMatrix lap = without_rows(ops.get(Op::Laplacian), walls);
  auto radius = [&](const SparseMatrix& a) { return distributed_spectral_radius(group, block, a); };
  rho_lap_ = radius(lap);
  rho_dx_ = radius(without_rows(ops.get(Op::Dx), walls));
  rho_dy_ = radius(without_rows(ops.get(Op::Dy), walls));
  {
    std::vector<char> wall(n, 0);
    for (Index i : walls_) wall[i] = 1;
    for (Index i = 0; i < n; ++i)
      if (!wall[i]) interior_.push_back(i);
  }
  min_dx_ = -partition_.max(-nodes.min_spacing());  // the whole set's
  if (has_background_) {
    // The convection w.grad V acts on w like a local rate |grad V| (large near a singular
    // corner, above all on graded nodes): it joins the advection radius of the step limit.
    for (Index i : interior_) {
      const Eigen::Matrix2d g = Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(
          &background_.gradient(i, 0));
      background_rate_ = std::max(background_rate_, g.norm());
    }
    background_rate_ = partition_.max(background_rate_);
  }
  if (partition_.has_halo()) {  // products read it
    ghosted_v_ = std::make_unique<GhostedFields>(group, block, int(v_.cols()));
    ghosted_f_ = std::make_unique<GhostedFields>(group, block, 1);
  }
  if (has_scalar_) {
    // The scalar's diffusion limit from the Laplacian it really sees: boundary values
    // eliminated (homogeneous data), which the Neumann rows change.
    std::vector<Index> fixed = scalar_.bc->dirichlet();
    const std::vector<Index>& neumann = scalar_.bc->neumann();
    fixed.insert(fixed.end(), neumann.begin(), neumann.end());
    const SparseMatrix lap_t = without_rows(ops.get(Op::Laplacian), fixed);
    Fields work(n, 1);
    rho_scalar_ = distributed_spectral_radius(group, block, [&](const Fields& x, Fields& y) {
      work = x;
      scalar_.bc->apply_homogeneous(work.col(0));
      apply_interleaved(lap_t, with_halo(work.data()), y.data(), 1);
    });
  }
  if (params_.pressure == PressureMode::Iterate) {
    // The iteration multiplies the divergence by (1 + dt gamma D.G): it converges only for
    // gamma < 2 / (dt rho(D.G)), which for the meshfree operators is below the paper's
    // dx^2 / (4 dt) (rho(D.G) is about 20/dx^2 for the local RBF, not 8/dx^2).
    Fields tx(n, 1), ty(n, 1), sx(n, 1);
    auto div_grad = [&](const Fields& x, Fields& y) {
      // (D.G) x; split, each product reads the halo of its input.
      apply_interleaved(ops.get(Op::Dx), with_halo(x.data()), tx.data(), 1);
      apply_interleaved(ops.get(Op::Dy), with_halo(x.data()), ty.data(), 1);
      apply_interleaved(ops.get(Op::Dx), with_halo(tx.data()), y.data(), 1);
      apply_interleaved(ops.get(Op::Dy), with_halo(ty.data()), sx.data(), 1);
      y += sx;
    };
    rho_div_grad_ = distributed_spectral_radius(group, block, div_grad);
  }
  if (params_.wall_pressure == WallPressure::Momentum) {
    wall_dx_ = select_rows(ops.get(Op::Dx), walls_);
    wall_dy_ = select_rows(ops.get(Op::Dy), walls_);
    const Index w = Index(walls_.size());
    wall_gx_.resize(w, v_.cols());
    wall_gy_.resize(w, v_.cols());
    wall_vx_.resize(w);
    wall_vy_.resize(w);
    vort_.resize(n);
  }
  wall_gn_ = Eigen::VectorXd::Zero(n);
  if (projection_.wall_smoothing().rows() > 0) wall_sp_.resize(Index(walls_.size()));
  if (params_.hyperviscosity > 0.0) {
    if (partition_.has_halo())
      throw InputError("--hyperviscosity: on one process only (L L reaches beyond the halo)");
    Eigen::VectorXd scale(n);
    for (Index i = 0; i < n; ++i) {
      const double h = nodes.spacing(i);
      scale[i] = params_.hyperviscosity * params_.hyperviscosity_speed * h * h * h;
    }
    for (Index i : walls_) scale[i] = 0.0;
    // H as a matrix for an IMEX scheme's implicit part; an explicit step applies it as two
    // products with L (fewer entries than L L's).
    if (is_imex(params_.scheme))
      hyper_ = without_rows(
          SparseMatrix(scale.asDiagonal() * SparseMatrix(lap * ops.get(Op::Laplacian))), walls_);
    hyper_scale_ = scale;
    hyper_work_.resize(n, v_.cols());
    hyper_lap_.resize(n, v_.cols());
    projected_radii(lap);
  }
  impose_walls(v_);
  try {
    // Operators built from one set of stencils share a pattern: one pass over it then gives
    // the gradient and Laplacian of every component (the loop is memory-bound).
    bundle_ = std::make_unique<OperatorBundle>(std::vector<const SparseMatrix*>{
        &ops.get(Op::Dx), &ops.get(Op::Dy), &ops.get(Op::Laplacian)});
  } catch (const RunError&) {
    bundle_.reset();  // patterns differ: three separate products
  }
  if (!is_imex(params_.scheme)) {
    integrator_ = std::make_unique<ExplicitIntegrator>(
        params_.scheme, n, v_.cols(),
        [this](double, const Fields& v, Fields& dvdt) { rhs(v, dvdt); },
        [this](double, Fields& v) { impose_walls(v); });
    return;
  }
  // IMEX predictor: nu lap v implicit with the walls' Dirichlet rows in its system; convection,
  // body force and the old pressure gradient explicit. The rhs then leaves out the viscous term.
  if (has_scalar_)
    throw InputError(
        "invalid parameter --scheme = " + time_scheme_name(params_.scheme) +
        ": the IMEX predictor does not carry the active scalar (temperature) yet; use rk3 or rk4");
  ImplicitPart part;
  part.linear = params_.nu * lap;
  if (hyper_.size() > 0) part.linear -= hyper_;  // implicit with the viscous term
  part.constraint = identity_matrix(n, lap.cols());
  part.group = partition_.group;
  part.block = partition_.block;
  part.boundary_data = [this](double, Fields& b) {
    for (Index i : walls_) {
      const Eigen::Vector2d w = wall_velocity_(i);
      b(i, 0) = w[0];
      b(i, 1) = w[1];
    }
  };
  integrator_ = std::make_unique<ImexIntegrator>(
      params_.scheme, n, v_.cols(), [this](double, const Fields& v, Fields& dvdt) { rhs(v, dvdt); },
      std::move(part), [this](double, Fields& v) { impose_walls(v); }, imex_solver_params());
}

namespace {

// The momentum (and scalar) right-hand side at node i from its gradient and Laplacian sums:
// nu lap v - (v + V).(grad v + grad V) + f - grad p_old (+ buoyancy; the scalar's advection
// and diffusion in column 2).
struct RhsTerms {
  double nu, fx, fy;
  const double *px, *py;
  const double *bv, *bg;  // background velocity (N x 2) and gradient (N x 4), or null
  double kappa, bx, by, tref;
};

template <int M, bool Background>
inline void node_rhs(const RhsTerms& c, Index i, const double* vi, const double* gx,
                     const double* gy, const double* lap, double* out) {
  double u0 = vi[0], u1 = vi[1];
  double g00 = gx[0], g01 = gy[0], g10 = gx[1], g11 = gy[1];
  if constexpr (Background) {
    const double* b = c.bv + 2 * static_cast<std::size_t>(i);
    const double* g = c.bg + 4 * static_cast<std::size_t>(i);
    u0 += b[0];
    u1 += b[1];
    g00 += g[0];
    g01 += g[1];
    g10 += g[2];
    g11 += g[3];
  }
  out[0] += c.nu * lap[0] - (u0 * g00 + u1 * g01) + c.fx - c.px[i];
  out[1] += c.nu * lap[1] - (u0 * g10 + u1 * g11) + c.fy - c.py[i];
  if constexpr (M == 3) {
    const double dT = vi[2] - c.tref;
    out[0] += c.bx * dT;
    out[1] += c.by * dT;
    out[2] = c.kappa * lap[2] - (u0 * gx[2] + u1 * gy[2]);
  }
}

// vd: the values the rows read, M a node (the owned rows first, then the halo's when split).
template <int M, bool Background>
void fused_rhs(const OperatorBundle& b, const RhsTerms& c, const double* vd, Fields& dvdt) {
  const Index n = b.rows();
  const int* outer = b.outer();
  const int* inner = b.inner();
  const double *wx = b.values(0), *wy = b.values(1), *wl = b.values(2);
  double* out = dvdt.data();
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
  for (Index i = 0; i < n; ++i) {
    double gx[M] = {}, gy[M] = {}, lap[M] = {};
    for (int k = outer[i]; k < outer[i + 1]; ++k) {
      const double* vj = vd + M * static_cast<std::size_t>(inner[k]);
      for (int m = 0; m < M; ++m) {
        gx[m] += wx[k] * vj[m];
        gy[m] += wy[k] * vj[m];
        lap[m] += wl[k] * vj[m];
      }
    }
    node_rhs<M, Background>(c, i, vd + M * static_cast<std::size_t>(i), gx, gy, lap,
                            out + M * static_cast<std::size_t>(i));
  }
}

template <int M, bool Background>
void separate_rhs(const RhsTerms& c, const Fields& v, const Fields& gx, const Fields& gy,
                  const Fields& lap, Fields& dvdt) {
  const Index n = static_cast<Index>(v.rows());
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
  for (Index i = 0; i < n; ++i)
    node_rhs<M, Background>(c, i, &v(i, 0), &gx(i, 0), &gy(i, 0), &lap(i, 0), &dvdt(i, 0));
}

}  // namespace

void IncompressibleFlow::rhs(const Fields& v, Fields& dvdt) {
  const RhsTerms c{
      is_imex(params_.scheme) ? 0.0 : params_.nu,  // IMEX: the viscous term is implicit
      params_.body_force[0],
      params_.body_force[1],
      px_.data(),
      py_.data(),
      has_background_ ? background_.velocity.data() : nullptr,
      has_background_ ? background_.gradient.data() : nullptr,
      scalar_.diffusivity,
      scalar_.buoyancy[0],
      scalar_.buoyancy[1],
      scalar_.reference};
  const double* vd = with_halo(v);
  add_hyperviscosity(vd, dvdt);
  if (bundle_) {
    if (has_scalar_)
      has_background_ ? fused_rhs<3, true>(*bundle_, c, vd, dvdt)
                      : fused_rhs<3, false>(*bundle_, c, vd, dvdt);
    else
      has_background_ ? fused_rhs<2, true>(*bundle_, c, vd, dvdt)
                      : fused_rhs<2, false>(*bundle_, c, vd, dvdt);
    return;
  }
  const int m = int(v.cols());
  apply_interleaved(ops_.get(Op::Dx), vd, gx_.data(), m);
  apply_interleaved(ops_.get(Op::Dy), vd, gy_.data(), m);
  apply_interleaved(ops_.get(Op::Laplacian), vd, lap_.data(), m);
  if (has_scalar_)
    has_background_ ? separate_rhs<3, true>(c, v, gx_, gy_, lap_, dvdt)
                    : separate_rhs<3, false>(c, v, gx_, gy_, lap_, dvdt);
  else
    has_background_ ? separate_rhs<2, true>(c, v, gx_, gy_, lap_, dvdt)
                    : separate_rhs<2, false>(c, v, gx_, gy_, lap_, dvdt);
}

void IncompressibleFlow::add_hyperviscosity(const double* vd, Fields& dvdt) {
  // The momentum rows add to dvdt: it starts as - c U h^3 L L v (two products with L, fewer
  // entries than L L's), or zero.
  if (hyper_scale_.size() == 0 || is_imex(params_.scheme)) {
    dvdt.leftCols(2).setZero();
    return;
  }
  const SparseMatrix& l = ops_.get(Op::Laplacian);
  const int m = int(dvdt.cols());
  apply_interleaved(l, vd, hyper_lap_.data(), m);
  apply_interleaved(l, hyper_lap_.data(), hyper_work_.data(), m);
  dvdt.leftCols(2) = -(hyper_scale_.asDiagonal() * hyper_work_.leftCols(2));
}

const double* IncompressibleFlow::with_halo(const Fields& v) const {
  if (!ghosted_v_) return v.data();  // no halo: the rows read their own values only
  ghosted_v_->assign(v);
  return ghosted_v_->data();
}

const double* IncompressibleFlow::with_halo(const double* owned) const {
  if (!ghosted_f_) return owned;
  ghosted_f_->assign(owned);
  return ghosted_f_->data();
}

void IncompressibleFlow::impose_walls(Fields& v) const {
  for (Index i : walls_) {
    const Eigen::Vector2d w = wall_velocity_(i);
    v(i, 0) = w[0];
    v(i, 1) = w[1];
  }
  if (has_scalar_) scalar_.bc->apply(v.col(2));
}

void IncompressibleFlow::wall_normal_gradient() {
  // n.grad(phi) = n.(nu lap v - v.grad v + f - grad p_old) at each wall node, so that the new
  // p = p_old + phi meets the normal momentum equation there. The viscous term is taken in its
  // rotational form lap v = -curl curl v = (-d(omega)/dy, d(omega)/dx), which drops the
  // divergence part grad(div v) that the wall rows do not control (with it the coupling is
  // unstable).
  const int m = int(v_.cols());
  const double* vd = with_halo(v_);
  apply_interleaved(ops_.get(Op::Dx), vd, gx_.data(), m);
  apply_interleaved(ops_.get(Op::Dy), vd, gy_.data(), m);
  vort_ = gx_.col(1) - gy_.col(0);
  apply_interleaved(wall_dx_, vd, wall_gx_.data(), m);
  apply_interleaved(wall_dy_, vd, wall_gy_.data(), m);
  const double* wd = with_halo(vort_.data());
  apply_interleaved(wall_dx_, wd, wall_vx_.data(), 1);
  apply_interleaved(wall_dy_, wd, wall_vy_.data(), 1);
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    const Index i = walls_[k];
    const BoundaryTag& tag = nodes_.tag(i);
    if (std::popcount(unsigned(tag.sides)) > 1) {  // a corner: no normal, zero by convention
      wall_gn_[i] = wall_sp_.size() > 0 ? -wall_sp_[Index(k)] : 0.0;
      continue;
    }
    double u0 = v_(i, 0), u1 = v_(i, 1);
    Eigen::Vector4d g(wall_gx_(k, 0), wall_gy_(k, 0), wall_gx_(k, 1), wall_gy_(k, 1));
    if (has_background_) {
      u0 += background_.velocity(i, 0);
      u1 += background_.velocity(i, 1);
      g += background_.gradient.row(i).transpose();
    }
    Eigen::Vector2d a(-params_.nu * wall_vy_[k] - (u0 * g[0] + u1 * g[1]) - px_[i],
                      params_.nu * wall_vx_[k] - (u0 * g[2] + u1 * g[3]) - py_[i]);
    a += params_.body_force;
    if (has_scalar_) a += scalar_.buoyancy * (v_(i, 2) - scalar_.reference);
    wall_gn_[i] = tag.normal[0] * a[0] + tag.normal[1] * a[1];
    if (wall_sp_.size() > 0) wall_gn_[i] -= wall_sp_[Index(k)];
  }
}

void IncompressibleFlow::smoothed_wall_target() {
  // The smoothed wall rows' target from p_old: -beta h S p_old, the momentum's part added by
  // wall_normal_gradient.
  wall_sp_.noalias() = projection_.wall_smoothing() * p_;
  if (params_.wall_pressure == WallPressure::Momentum) return;
  for (std::size_t k = 0; k < walls_.size(); ++k) wall_gn_[walls_[k]] = -wall_sp_[Index(k)];
}

void IncompressibleFlow::projected_radii(const SparseMatrix& lap) {
  // The projected operators' radii, y = P (A x) (P: the projection, x a velocity field with zero
  // wall rows): on scattered nodes P amplifies near walls, and P (nu L - H) reached 2.2 times
  // nu L - H's radius on the DFG channel (docs/geometry.md, "The unsteady flow").
  const ProcessGroup& group = *partition_.group;
  const DistributedBlock& block = *partition_.block;
  const SparseMatrix dx = without_rows(ops_.get(Op::Dx), walls_),
                     dy = without_rows(ops_.get(Op::Dy), walls_);
  auto projected = [&](const SparseMatrix& a) {
    return distributed_spectral_radius(
        group, block,
        [&](const Fields& x, Fields& y) {
          y.noalias() = a * x;
          projection_.project(y, 1.0);
        },
        80, 2);
  };
  if (!is_imex(params_.scheme)) {  // an IMEX scheme's viscous and hyperviscous terms are implicit
    const SparseMatrix hyper = without_rows(
        SparseMatrix(hyper_scale_.asDiagonal() * SparseMatrix(lap * ops_.get(Op::Laplacian))),
        walls_);
    rho_projected_diffusion_ = projected(SparseMatrix(params_.nu * lap - hyper));
  }
  rho_dx_ = projected(dx);
  rho_dy_ = projected(dy);
}

StabilityRadii IncompressibleFlow::step_radii(double vmax) const {
  // With hyperviscosity, the projected viscous and hyperviscous operator's radius.
  const double diffusion =
      std::max(params_.hyperviscosity > 0.0 ? rho_projected_diffusion_ : params_.nu * rho_lap_,
               has_scalar_ ? scalar_.diffusivity * rho_scalar_ : 0.0);
  return {diffusion, vmax * (rho_dx_ + rho_dy_) + background_rate_};
}

StabilityRadii IncompressibleFlow::local_radii() const {
  double advection = 0.0;
  for (Index i : interior_) {
    double u0 = v_(i, 0), u1 = v_(i, 1);
    if (has_background_) {
      u0 += background_.velocity(i, 0);
      u1 += background_.velocity(i, 1);
    }
    advection = std::max(advection, std::abs(u0) * rho_dx_ + std::abs(u1) * rho_dy_);
  }
  advection = partition_.max(advection);
  return {step_radii(0.0).diffusion, advection + background_rate_};
}

double IncompressibleFlow::local_stable_dt(double safety) const {
  return stable_time_step(params_.scheme, local_radii(), safety);
}

double IncompressibleFlow::stable_dt(double safety, double vmax) const {
  return stable_time_step(params_.scheme, step_radii(vmax), safety);
}

int IncompressibleFlow::step(double t, double dt) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  // Predictor with the old pressure gradient (incremental pressure correction, SPEC §5).
  const double* pd = with_halo(p_.data());
  apply_interleaved(ops_.get(Op::Dx), pd, px_.data(), 1);
  apply_interleaved(ops_.get(Op::Dy), pd, py_.data(), 1);
  const bool smoothed = wall_sp_.size() > 0;
  if (smoothed) smoothed_wall_target();
  if (params_.wall_pressure == WallPressure::Momentum) wall_normal_gradient();
  integrator_->step(t, dt, v_);
  const Clock::time_point predicted = Clock::now();
  int iterations = 0;
  if (params_.pressure == PressureMode::Direct) {
    p_ += projection_.project(
        v_, dt, params_.wall_pressure == WallPressure::Momentum || smoothed ? &wall_gn_ : nullptr);
  } else {
    const double gamma = params_.gamma > 0.0
                             ? params_.gamma
                             : std::min(min_dx_ * min_dx_ / (4.0 * dt), 1.0 / (dt * rho_div_grad_));
    iterations =
        projection_.iterate(v_, p_, dt, gamma, params_.div_tol, params_.max_iterations,
                            params_.wall_pressure == WallPressure::Momentum ? &wall_gn_ : nullptr);
  }
  timings_.predictor += std::chrono::duration<double>(predicted - start).count();
  timings_.projection += std::chrono::duration<double>(Clock::now() - predicted).count();
  return iterations;
}

}  // namespace meshfree
