#include "core/solvers/newton_solver.hpp"

#include <cmath>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/parallel/petsc_session.hpp"

namespace meshfree {

void NewtonParams::validate() const {
  require_param(tol > 0.0 && std::isfinite(tol), "--newton-tol", tol, "> 0");
  require_param(max_iterations >= 1 && max_iterations <= 1000, "--newton-max-iterations",
                max_iterations, "in [1, 1000]");
  require_param(refactor_after >= 1 && refactor_after <= 10000, "--refactor-after", refactor_after,
                "in [1, 10000]");
  require_param(linear_rtol > 0.0 && linear_rtol < 1.0, "linear_rtol", linear_rtol, "in (0, 1)");
  require_param(max_linear_iterations >= 1 && max_linear_iterations <= 100000,
                "max_linear_iterations", max_linear_iterations, "in [1, 100000]");
  require_param(max_solves >= 1 && max_solves <= 1000, "--max-solves", max_solves, "in [1, 1000]");
}

NewtonSolver::NewtonSolver(MPI_Comm comm, NonlinearSystem& system, const NewtonParams& params)
    : comm_(comm), system_(system), params_(params) {
  params_.validate();
  MPI_Comm_rank(comm, &rank_);
  const Index n = system.size();
  xe_ = Eigen::VectorXd::Zero(n);
  fe_.resize(n);
  system_.jacobian(xe_, j_);  // the pattern
  j_.makeCompressed();
  const std::vector<PetscInt>& columns = system_.global_columns();
  if (columns.empty()) {
    if (j_.rows() != n || j_.cols() != n)
      throw RunError("NewtonSolver: the Jacobian is not square of the system's size");
    a_ = std::make_unique<PetscMatrix>(comm, j_);
    p_ = std::make_unique<PetscMatrix>(comm, j_);
  } else {
    if (j_.rows() != n)
      throw RunError("NewtonSolver: the Jacobian does not have the system's rows");
    a_ = std::make_unique<PetscMatrix>(comm, j_, system_.first_row(), columns);
    p_ = std::make_unique<PetscMatrix>(comm, j_, system_.first_row(), columns);
  }
  x_ = std::make_unique<PetscVector>(comm, n);
  f_ = std::make_unique<PetscVector>(comm, n);
  petsc_check(SNESCreate(comm, &snes_), "SNESCreate");
  petsc_check(SNESSetType(snes_, SNESNEWTONLS), "SNESSetType");
  if (params.full_steps) {  // before the options, which may still choose another
    SNESLineSearch search = nullptr;
    petsc_check(SNESGetLineSearch(snes_, &search), "SNESGetLineSearch");
    petsc_check(SNESLineSearchSetType(search, SNESLINESEARCHBASIC), "SNESLineSearchSetType");
  }
  petsc_check(SNESSetFunction(snes_, f_->vec(), &NewtonSolver::form_function, this),
              "SNESSetFunction");
  petsc_check(SNESSetJacobian(snes_, a_->mat(), p_->mat(), &NewtonSolver::form_jacobian, this),
              "SNESSetJacobian");
  petsc_check(SNESSetConvergenceTest(snes_, &NewtonSolver::converged_test, this, nullptr),
              "SNESSetConvergenceTest");
  petsc_check(
      SNESSetTolerances(snes_, 0.0, 0.0, 0.0, params_.max_iterations, 100 * params_.max_iterations),
      "SNESSetTolerances");
  petsc_check(SNESSetDivergenceTolerance(snes_, -1.0), "SNESSetDivergenceTolerance");
  // A stale factorisation may leave GMRES short of its tolerance: the step is still a descent
  // direction for the line search, and the next Jacobian rebuilds the factors.
  petsc_check(SNESSetMaxLinearSolveFailures(snes_, params_.max_iterations),
              "SNESSetMaxLinearSolveFailures");
  KSP ksp = nullptr;
  PC pc = nullptr;
  petsc_check(SNESGetKSP(snes_, &ksp), "SNESGetKSP");
  petsc_check(KSPSetType(ksp, KSPGMRES), "KSPSetType");
  petsc_check(KSPSetPCSide(ksp, PC_RIGHT), "KSPSetPCSide");
  petsc_check(KSPGMRESSetRestart(ksp, 100), "KSPGMRESSetRestart");
  petsc_check(
      KSPSetTolerances(ksp, params_.linear_rtol, 0.0, PETSC_DEFAULT, params_.max_linear_iterations),
      "KSPSetTolerances");
  petsc_check(KSPGetPC(ksp, &pc), "KSPGetPC");
  petsc_check(PCSetType(pc, PCLU), "PCSetType");
  petsc_check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
  // MUMPS's ordering: Debian's MUMPS has AMD, AMF, QAMD and PORD (no METIS or serial SCOTCH).
  // Measured on the cavity's (u, v, p) Jacobian, GSPH-W3, 97^2: PORD 1.1 s a factorisation,
  // AMD 4.3 s, QAMD 5.2 s, AMF 30 s. The PETSc option -mat_mumps_icntl_7 overrides it.
  PetscBool ordering_set = PETSC_FALSE;
  petsc_check(PetscOptionsHasName(nullptr, nullptr, "-mat_mumps_icntl_7", &ordering_set),
              "PetscOptionsHasName");
  if (!ordering_set)
    petsc_check(PetscOptionsSetValue(nullptr, "-mat_mumps_icntl_7", "4"), "PetscOptionsSetValue");
  // Eisenstat-Walker: loose linear solves while Newton is far from the root, tight near it.
  // Their choice 2 with exponent 2 (eta_k = 0.9 (|F_k| / |F_k-1|)^2) keeps the convergence
  // quadratic at the end; choice 1 (the default) limits it to order 1.6.
  if (params_.eisenstat_walker) {
    petsc_check(SNESKSPSetUseEW(snes_, PETSC_TRUE), "SNESKSPSetUseEW");
    petsc_check(SNESKSPSetParametersEW(snes_, 2, PETSC_DEFAULT, PETSC_DEFAULT, 0.9, 2.0,
                                       PETSC_DEFAULT, PETSC_DEFAULT),
                "SNESKSPSetParametersEW");
  }
  // The user's PETSc options (-snes_..., -ksp_..., -pc_...) apply here: one PETSc rejects is bad
  // input.
  const PetscErrorCode options = SNESSetFromOptions(snes_);
  if (options != 0) {
    const char* text = nullptr;
    PetscErrorMessage(options, &text, nullptr);
    throw InputError(
        std::string(
            "the PETSc options given on the command line were rejected (SNESSetFromOptions: ") +
        (text ? text : "unknown error") + ")");
  }
}

NewtonSolver::~NewtonSolver() {
  if (snes_) SNESDestroy(&snes_);
}

PetscErrorCode NewtonSolver::form_function(SNES, Vec x, Vec f, void* ctx) {
  auto* self = static_cast<NewtonSolver*>(ctx);
  try {
    throw_if_interrupted("a Newton solve", -1, 0.0);
    const PetscScalar* xa = nullptr;
    PetscScalar* fa = nullptr;
    const Index n = self->system_.size();
    PetscCall(VecGetArrayRead(x, &xa));
    PetscCall(VecGetArray(f, &fa));
    self->system_.residual(Eigen::Map<const Eigen::VectorXd>(xa, n),
                           Eigen::Map<Eigen::VectorXd>(fa, n));
    PetscCall(VecRestoreArray(f, &fa));
    PetscCall(VecRestoreArrayRead(x, &xa));
  } catch (const std::exception& e) {
    self->callback_error_ = e.what();
    return PETSC_ERR_USER;
  }
  return 0;
}

PetscErrorCode NewtonSolver::form_jacobian(SNES snes, Vec x, Mat, Mat, void* ctx) {
  auto* self = static_cast<NewtonSolver*>(ctx);
  try {
    const PetscScalar* xa = nullptr;
    const Index n = self->system_.size();
    PetscCall(VecGetArrayRead(x, &xa));
    self->system_.jacobian(Eigen::Map<const Eigen::VectorXd>(xa, n), self->j_);
    PetscCall(VecRestoreArrayRead(x, &xa));
    self->a_->set_values(self->j_);
    // The factorised matrix changes only when the last linear solve was slow or failed: an
    // unchanged matrix leaves PETSc's preconditioner (the LU factors) as it is.
    KSP ksp = nullptr;
    PetscInt its = 0;
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    PetscCall(SNESGetKSP(snes, &ksp));
    PetscCall(KSPGetIterationNumber(ksp, &its));
    PetscCall(KSPGetConvergedReason(ksp, &reason));
    if (self->refresh_ || its > self->params_.refactor_after || reason < 0) {
      self->p_->set_values(self->j_);
      self->refresh_ = false;
      ++self->factorizations_;
    }
  } catch (const std::exception& e) {
    self->callback_error_ = e.what();
    return PETSC_ERR_USER;
  }
  return 0;
}

PetscErrorCode NewtonSolver::converged_test(SNES snes, PetscInt it, PetscReal, PetscReal,
                                            PetscReal fnorm, SNESConvergedReason* reason,
                                            void* ctx) {
  auto* self = static_cast<NewtonSolver*>(ctx);
  *reason = SNES_CONVERGED_ITERATING;
  if (!std::isfinite(fnorm)) {
    *reason = SNES_DIVERGED_FNORM_NAN;
    return 0;
  }
  Vec f = nullptr;
  PetscCall(SNESGetFunction(snes, &f, nullptr, nullptr));
  const PetscScalar* fa = nullptr;
  PetscCall(VecGetArrayRead(f, &fa));
  double measure =
      self->system_.residual_measure(Eigen::Map<const Eigen::VectorXd>(fa, self->system_.size()));
  PetscCall(VecRestoreArrayRead(f, &fa));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &measure, 1, MPI_DOUBLE, MPI_MAX, self->comm_));
  if (self->history_) self->history_->push_back(measure);
  if (measure < self->params_.tol)
    *reason = SNES_CONVERGED_FNORM_ABS;
  else if (it >= self->params_.max_iterations)
    *reason = SNES_DIVERGED_MAX_IT;
  return 0;
}

NewtonReport NewtonSolver::solve(Eigen::VectorXd& x) {
  if (x.size() != system_.size())
    throw RunError("NewtonSolver::solve: the initial guess has the wrong size");
  NewtonReport report;
  const int factorizations_before = factorizations_;
  history_ = &report.residuals;
  callback_error_.clear();
  x_->copy_from(x);
  const PetscErrorCode code = SNESSolve(snes_, nullptr, x_->vec());
  history_ = nullptr;
  throw_if_interrupted("a Newton solve", -1, 0.0);  // the callbacks stopped SNES for it
  if (!callback_error_.empty()) throw RunError(callback_error_);
  petsc_check(code, "SNESSolve");
  x_->copy_to(x);
  SNESConvergedReason reason = SNES_CONVERGED_ITERATING;
  PetscInt its = 0, lits = 0;
  petsc_check(SNESGetConvergedReason(snes_, &reason), "SNESGetConvergedReason");
  petsc_check(SNESGetIterationNumber(snes_, &its), "SNESGetIterationNumber");
  petsc_check(SNESGetLinearSolveIterations(snes_, &lits), "SNESGetLinearSolveIterations");
  report.converged = reason > 0;
  report.reason = SNESConvergedReasons[reason];
  report.iterations = int(its);
  report.linear_iterations = int(lits);
  report.factorizations = factorizations_ - factorizations_before;
  return report;
}

}  // namespace meshfree
