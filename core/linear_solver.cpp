#include "core/linear_solver.hpp"

#include "core/errors.hpp"
#include "core/petsc_session.hpp"

namespace meshfree {

LinearSolver::LinearSolver(MPI_Comm comm, const SparseMatrix& a, const LinearSolverParams& params)
    : params_(params),
      matrix_(std::make_unique<PetscMatrix>(comm, a)),
      b_(std::make_unique<PetscVector>(comm, a.rows())),
      x_(std::make_unique<PetscVector>(comm, a.rows())) {
  petsc_check(KSPCreate(comm, &ksp_), "KSPCreate");
  if (!params_.prefix.empty()) petsc_check(KSPSetOptionsPrefix(ksp_, params_.prefix.c_str()), "KSPSetOptionsPrefix");
  petsc_check(KSPSetOperators(ksp_, matrix_->mat(), matrix_->mat()), "KSPSetOperators");
  PC pc = nullptr;
  petsc_check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  if (params_.kind == LinearSolverKind::Direct) {
    petsc_check(KSPSetType(ksp_, KSPPREONLY), "KSPSetType");
    petsc_check(PCSetType(pc, PCLU), "PCSetType");
    petsc_check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
  } else {
    petsc_check(KSPSetType(ksp_, KSPGMRES), "KSPSetType");
    petsc_check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE), "KSPSetInitialGuessNonzero");
    petsc_check(KSPSetTolerances(ksp_, params_.rtol, 0.0, PETSC_DEFAULT, params_.max_iterations),
                "KSPSetTolerances");
    petsc_check(PCSetType(pc, PCILU), "PCSetType");
  }
  const PetscErrorCode options = KSPSetFromOptions(ksp_);
  if (options != 0) {
    const char* text = nullptr;
    PetscErrorMessage(options, &text, nullptr);
    KSPDestroy(&ksp_);
    throw InputError("the PETSc options given for the " + params_.prefix + " solver were rejected (KSPSetFromOptions: " +
                     (text ? text : "unknown error") + ")");
  }
}

LinearSolver::~LinearSolver() {
  if (ksp_) KSPDestroy(&ksp_);
}

void LinearSolver::set_values(const SparseMatrix& a) {
  matrix_->set_values(a);
  petsc_check(KSPSetOperators(ksp_, matrix_->mat(), matrix_->mat()), "KSPSetOperators");
}

void LinearSolver::solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x,
                         const char* stage) {
  b_->copy_from(b);
  x_->copy_from(x);
  const PetscErrorCode code = KSPSolve(ksp_, b_->vec(), x_->vec());
  if (code != 0) petsc_check(code, std::string(stage) + " (KSPSolve)");
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  PetscInt its = 0;
  petsc_check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
  petsc_check(KSPGetIterationNumber(ksp_, &its), "KSPGetIterationNumber");
  iterations_ += its;
  ++solves_;
  if (reason < 0)
    throw RunError(std::string(stage) + ": the linear solve (" + description() + ") failed: " + KSPConvergedReasons[reason] +
                   " after " + std::to_string(its) + " iterations");
  x_->copy_to(x);
}

std::string LinearSolver::description() const {
  KSPType kt = nullptr;
  PCType pt = nullptr;
  PC pc = nullptr;
  KSPGetType(ksp_, &kt);
  KSPGetPC(ksp_, &pc);
  PCGetType(pc, &pt);
  return std::string(kt ? kt : "?") + "+" + (pt ? pt : "?");
}

}  // namespace meshfree
