#include "core/time/imex_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/errors.hpp"

namespace meshfree {

ImexTableau imex_tableau(TimeScheme scheme) {
  ImexTableau t;
  if (scheme == TimeScheme::ImexArs232) {
    // ARS(2,3,2): gamma = 1 - 1/sqrt(2), delta = -2 sqrt(2) / 3.
    const double g = 1.0 - 1.0 / std::sqrt(2.0), d = -2.0 * std::sqrt(2.0) / 3.0;
    t.stages = 3;
    t.order = 2;
    t.ae = {{0, 0, 0}, {g, 0, 0}, {d, 1 - d, 0}};
    t.be = {0, 1 - g, g};
    t.ai = {{0, 0, 0}, {0, g, 0}, {0, 1 - g, g}};
    t.bi = {0, 1 - g, g};
    t.c = {0, g, 1};
    return t;
  }
  if (scheme == TimeScheme::ImexArs343) {
    // ARS(3,4,3): gamma the middle root of 6 g^3 - 18 g^2 + 9 g - 1 (L-stability), the
    // explicit coefficients as the paper prints them (10 digits); not stiffly accurate in its
    // explicit part, so the step ends with the b-weighted sum.
    const double g = 0.4358665215;
    const double b1 = -1.5 * g * g + 4.0 * g - 0.25, b2 = 1.5 * g * g - 5.0 * g + 1.25;
    t.stages = 4;
    t.order = 3;
    t.ae = {{0, 0, 0, 0},
            {g, 0, 0, 0},
            {0.3212788860, 0.3966543747, 0, 0},
            {-0.105858296, 0.5529291479, 0.5529291479, 0}};
    t.be = {0, b1, b2, g};
    t.ai = {{0, 0, 0, 0}, {0, g, 0, 0}, {0, (1 - g) / 2, g, 0}, {0, b1, b2, g}};
    t.bi = t.be;
    t.c = {0, g, (1 + g) / 2, 1};
    return t;
  }
  if (scheme == TimeScheme::ImexArs443) {
    // ARS(4,4,3).
    t.stages = 5;
    t.order = 3;
    t.ae = {{0, 0, 0, 0, 0},
            {1.0 / 2, 0, 0, 0, 0},
            {11.0 / 18, 1.0 / 18, 0, 0, 0},
            {5.0 / 6, -5.0 / 6, 1.0 / 2, 0, 0},
            {1.0 / 4, 7.0 / 4, 3.0 / 4, -7.0 / 4, 0}};
    t.be = t.ae[4];
    t.ai = {{0, 0, 0, 0, 0},
            {0, 1.0 / 2, 0, 0, 0},
            {0, 1.0 / 6, 1.0 / 2, 0, 0},
            {0, -1.0 / 2, 1.0 / 2, 1.0 / 2, 0},
            {0, 3.0 / 2, -3.0 / 2, 1.0 / 2, 1.0 / 2}};
    t.bi = t.ai[4];
    t.c = {0, 1.0 / 2, 2.0 / 3, 1.0 / 2, 1};
    return t;
  }
  throw RunError("imex_tableau: " + time_scheme_name(scheme) + " is not an IMEX scheme");
}

SparseMatrix identity_matrix(Index n, Index cols) {
  SparseMatrix m(n, cols < n ? n : cols);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) t.emplace_back(i, i, 1.0);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

LinearSolverParams imex_solver_params() {
  LinearSolverParams p;
  p.kind = LinearSolverKind::Iterative;
  p.rtol = 1e-8;
  p.prefix = "imex_";
  p.preconditioner_keep = 6;
  return p;
}

ImexIntegrator::ImexIntegrator(TimeScheme scheme, Eigen::Index rows, Eigen::Index cols,
                               Rhs explicit_rhs, ImplicitPart implicit, Constrain constrain,
                               const LinearSolverParams& solver)
    : tab_(imex_tableau(scheme)),
      name_(time_scheme_name(scheme)),
      explicit_(std::move(explicit_rhs)),
      implicit_(std::move(implicit)),
      constrain_(std::move(constrain)),
      solver_params_(solver),
      rhs_(rows, cols),
      stage_(rows, cols),
      b_(rows),
      x_(rows) {
  const SparseMatrix& L = implicit_.linear;
  const SparseMatrix& C = implicit_.constraint;
  const bool split = implicit_.block && implicit_.block->split;
  if (split && (!implicit_.group || implicit_.block->owned_count() != rows))
    throw RunError("ImexIntegrator: a split run needs its process group and " +
                   std::to_string(rows) + " owned rows");
  const Index columns = split ? implicit_.block->column_count() : rows;
  if (L.rows() != rows || L.cols() != columns || C.rows() != rows || C.cols() != columns)
    throw RunError("ImexIntegrator: the implicit operator and the boundary rows must be " +
                   std::to_string(rows) + " x " + std::to_string(columns));
  if (split)
    ghosted_ =
        std::make_unique<GhostedFields>(*implicit_.group, *implicit_.block, static_cast<int>(cols));
  // C and L on their union pattern, so that each system C - a dt L is one pass over two arrays.
  constraint_in_pattern_ = C + 0.0 * L;
  linear_in_pattern_ = 0.0 * C + L;
  constraint_in_pattern_.makeCompressed();
  linear_in_pattern_.makeCompressed();
  if (constraint_in_pattern_.nonZeros() != linear_in_pattern_.nonZeros())
    throw RunError("ImexIntegrator: the union pattern of C and L differs between the two sums");
  system_ = constraint_in_pattern_;
  // The free rows (where L acts) must be identity rows of C: step() takes L Y there from the
  // stage equation Y - a dt L Y = R.
  free_row_.assign(rows, 0);
  for (Index i = 0; i < rows; ++i) {
    for (SparseMatrix::InnerIterator it(L, i); it; ++it)
      if (it.value() != 0.0) free_row_[i] = 1;
    if (!free_row_[i]) continue;
    bool identity = C.coeff(i, i) == 1.0;
    for (SparseMatrix::InnerIterator it(C, i); it; ++it)
      identity = identity && (it.col() == i || it.value() == 0.0);
    if (!identity)
      throw RunError("ImexIntegrator: row " + std::to_string(i) +
                     " has both an implicit term and a boundary-condition row; C must be the "
                     "identity where L acts");
  }
  for (int s = 0; s < tab_.stages; ++s) {
    e_.emplace_back(Fields::Zero(rows, cols));
    k_.emplace_back(Fields::Zero(rows, cols));
    history_.emplace_back();
    for (Fields& h : history_.back()) h = Fields::Zero(rows, cols);
  }
  first_stage_implicit_ = tab_.bi[0] != 0.0;
  for (int i = 1; i < tab_.stages; ++i)
    first_stage_implicit_ = first_stage_implicit_ || tab_.ai[i][0] != 0.0;
  stiffly_accurate_ = true;
  for (int j = 0; j < tab_.stages; ++j)
    stiffly_accurate_ = stiffly_accurate_ && tab_.bi[j] == tab_.ai[tab_.stages - 1][j] &&
                        tab_.be[j] == tab_.ae[tab_.stages - 1][j];
}

ImexIntegrator::~ImexIntegrator() = default;

LinearSolver& ImexIntegrator::solver_for(double dt) {
  ++uses_;
  for (CachedSolver& c : cache_)
    if (c.solver && std::abs(c.dt - dt) <= 1e-12 * dt) {  // equal up to rounding
      c.last_use = uses_;
      return *c.solver;
    }
  CachedSolver* slot = &cache_[0];
  for (CachedSolver& c : cache_) {
    if (!c.solver) {
      slot = &c;
      break;
    }
    if (c.last_use < slot->last_use) slot = &c;
  }
  const double scale = tab_.diagonal() * dt;
  const double* cv = constraint_in_pattern_.valuePtr();
  const double* lv = linear_in_pattern_.valuePtr();
  double* sv = system_.valuePtr();
  for (Index k = 0; k < system_.nonZeros(); ++k) sv[k] = cv[k] - scale * lv[k];
  if (slot->solver) {
    slot->solver->set_values(system_);
  } else {
    LinearSolverParams params = solver_params_;
    if (params.kind == LinearSolverKind::Iterative)
      params.components = static_cast<int>(rhs_.cols());
    if (ghosted_)
      slot->solver =
          std::make_unique<LinearSolver>(*implicit_.group, *implicit_.block, system_, params);
    else
      slot->solver = std::make_unique<LinearSolver>(PETSC_COMM_SELF, system_, params);
  }
  slot->dt = dt;
  slot->last_use = uses_;
  ++factorisations_;
  return *slot->solver;
}

void ImexIntegrator::step(double t, double dt, Fields& u) {
  LinearSolver& solver = solver_for(dt);
  // The history extrapolates over equal steps that follow each other.
  if (history_steps_ > 0 && !(std::abs(dt - history_dt_) <= 1e-12 * dt &&
                              std::abs(t - history_t_) <= 1e-12 * std::max(1.0, std::abs(t))))
    history_steps_ = 0;
  history_dt_ = dt;
  history_t_ = t + dt;
  const int s = tab_.stages;
  if (explicit_) {
    explicit_(t, u, e_[0]);
    ++evaluations_;
  }
  // L u enters the stages only through a_i0 and b_0 (zero in the ARS schemes) and the first
  // stage's guess while no history is there: one product with L a step saved.
  if (first_stage_implicit_ || history_steps_ < 2) apply_linear(u, k_[0]);
  for (int i = 1; i < s; ++i) {
    const double ti = t + tab_.c[i] * dt;
    rhs_ = u;
    for (int j = 0; j < i; ++j) {
      if (explicit_ && tab_.ae[i][j] != 0.0) rhs_.noalias() += (dt * tab_.ae[i][j]) * e_[j];
      if (tab_.ai[i][j] != 0.0) rhs_.noalias() += (dt * tab_.ai[i][j]) * k_[j];
    }
    implicit_.boundary_data(ti, rhs_);
    // Initial guess: the stage equation with L Y extrapolated in time, from this stage of the
    // last steps (when they had this step size; quadratic extrapolation once three are known),
    // else from the previous stage of this step. Measured on burgers3d RBF-FD 31^3: 4.5 GMRES
    // iterations a solve from the previous stage, against 8.5 from Y of the previous stage.
    stage_ = rhs_;
    const double scale = tab_.diagonal() * dt;
    if (history_steps_ >= 3) {
      stage_.noalias() += (3.0 * scale) * history_[i][(history_next_ + 2) % 3];
      stage_.noalias() -= (3.0 * scale) * history_[i][(history_next_ + 1) % 3];
      stage_.noalias() += scale * history_[i][history_next_];
    } else if (history_steps_ == 2) {
      stage_.noalias() += (2.0 * scale) * history_[i][(history_next_ + 2) % 3];
      stage_.noalias() -= scale * history_[i][(history_next_ + 1) % 3];
    } else {
      stage_.noalias() += scale * k_[i - 1];
    }
    try {
      // Every field at once (interleaved, as Fields stores them).
      if (solver.components() == u.cols()) {
        solver.solve(Eigen::Map<const Eigen::VectorXd>(rhs_.data(), rhs_.size()),
                     Eigen::Map<Eigen::VectorXd>(stage_.data(), stage_.size()), "IMEX stage solve");
      } else {  // a direct solver: one field a solve
        for (Eigen::Index c = 0; c < u.cols(); ++c) {
          b_ = rhs_.col(c);
          x_ = stage_.col(c);
          solver.solve(b_, x_, "IMEX stage solve");
          stage_.col(c) = x_;
        }
      }
    } catch (const RunError& e) {
      throw RunError("stage " + std::to_string(i) + " of the " + name_ + " step from t = " +
                     std::to_string(t) + " with dt = " + std::to_string(dt) + ": " + e.what());
    }
    // L Y from the stage equation Y - a dt L Y = R at the free rows (L's rows are zero at the
    // constrained ones): no product with L. Its error is the solve's residual over a dt, which
    // the later stages weigh with dt a_ij: the residual again, so the tolerance still holds.
    implicit_from_stage(1.0 / (tab_.diagonal() * dt), k_[i]);
    constrain_(ti, stage_);
    const bool explicit_needed = i + 1 < s || tab_.be[i] != 0.0;  // by a later stage or the result
    if (explicit_ && explicit_needed) {
      explicit_(ti, stage_, e_[i]);
      ++evaluations_;
    }
  }
  for (int i = 1; i < s; ++i) history_[i][history_next_] = k_[i];
  history_next_ = (history_next_ + 1) % 3;
  history_steps_ = std::min(history_steps_ + 1, 3);
  if (stiffly_accurate_) {
    u = stage_;
    return;
  }
  for (int j = 0; j < s; ++j) {
    if (explicit_ && tab_.be[j] != 0.0) u.noalias() += (dt * tab_.be[j]) * e_[j];
    if (tab_.bi[j] != 0.0) u.noalias() += (dt * tab_.bi[j]) * k_[j];
  }
  constrain_(t + dt, u);
}

void ImexIntegrator::apply_linear(const Fields& u, Fields& out) {
  if (!ghosted_) {
    apply(implicit_.linear, u, out);
    return;
  }
  ghosted_->assign(u);
  apply_interleaved(implicit_.linear, ghosted_->data(), out.data(), static_cast<int>(u.cols()));
}

void ImexIntegrator::implicit_from_stage(double inverse_scale, Fields& k) const {
  const Eigen::Index cols = k.cols();
  const Index n = static_cast<Index>(k.rows());
  const double* y = stage_.data();
  const double* r = rhs_.data();
  double* out = k.data();
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
  for (Index i = 0; i < n; ++i) {
    const std::size_t base = static_cast<std::size_t>(i) * cols;
    for (Eigen::Index c = 0; c < cols; ++c)
      out[base + c] = free_row_[i] ? (y[base + c] - r[base + c]) * inverse_scale : 0.0;
  }
}

long ImexIntegrator::linear_solves() const {
  long n = 0;
  for (const CachedSolver& c : cache_)
    if (c.solver) n += c.solver->solves();
  return n;
}

long ImexIntegrator::linear_iterations() const {
  long n = 0;
  for (const CachedSolver& c : cache_)
    if (c.solver) n += c.solver->iterations();
  return n;
}

std::string ImexIntegrator::solver_description() const {
  for (const CachedSolver& c : cache_)
    if (c.solver) return c.solver->description();
  return "none";
}

}  // namespace meshfree
