#include "core/solvers/linear_solver.hpp"

#include <climits>
#include <string>

#include "core/common/errors.hpp"
#include "core/operators/fields.hpp"
#include "core/operators/sparsified_operator.hpp"
#include "core/parallel/petsc_session.hpp"

namespace meshfree {

namespace {

Index vector_size(const SparseMatrix& a, const LinearSolverParams& p) {
  if (p.components < 1 || p.components > 64)
    throw RunError("LinearSolver: components = " + std::to_string(p.components) +
                   " is outside 1..64");
  if (p.kind == LinearSolverKind::Direct && p.components != 1)
    throw RunError("LinearSolver: the direct solver takes one field a solve (components = 1)");
  return static_cast<Index>(a.rows()) * p.components;
}

}  // namespace

PetscErrorCode LinearSolver::shell_mult(Mat shell, Vec x, Vec y) {
  LinearSolver* self = nullptr;
  PetscCall(MatShellGetContext(shell, &self));
  const PetscScalar* xa = nullptr;
  PetscScalar* ya = nullptr;
  PetscCall(VecGetArrayRead(x, &xa));
  PetscCall(VecGetArrayWrite(y, &ya));
  if (self->ghosted_) {
    self->ghosted_->assign(xa);
    apply_interleaved(self->system_, self->ghosted_->data(), ya, self->params_.components);
  } else {
    apply_interleaved(self->system_, xa, ya, self->params_.components);
  }
  PetscCall(VecRestoreArrayWrite(y, &ya));
  PetscCall(VecRestoreArrayRead(x, &xa));
  return 0;
}

LinearSolver::LinearSolver(MPI_Comm comm, const SparseMatrix& a, const LinearSolverParams& params)
    : comm_(comm),
      params_(params),
      b_(std::make_unique<PetscVector>(comm, vector_size(a, params))),
      x_(std::make_unique<PetscVector>(comm, vector_size(a, params))) {
  if (!a.isCompressed() || a.rows() != a.cols())
    throw RunError("LinearSolver: the matrix must be square and compressed");
  set_up(a);
}

LinearSolver::LinearSolver(const ProcessGroup& group, const DistributedBlock& block,
                           const SparseMatrix& a, const LinearSolverParams& params)
    : comm_(group.comm),
      params_(params),
      block_(&block),
      b_(std::make_unique<PetscVector>(group.comm, vector_size(a, params))),
      x_(std::make_unique<PetscVector>(group.comm, vector_size(a, params))) {
  if (!a.isCompressed() || a.rows() != block.owned_count() || a.cols() != block.column_count())
    throw RunError(
        "LinearSolver: the distributed matrix must be compressed, owned rows x (owned + halo) "
        "columns");
  const std::vector<long> counts = group.gather(block.owned_count());
  for (int p = 0; p < group.rank; ++p) first_row_ += static_cast<PetscInt>(counts[p]);
  for (Index c = 0; c < block.owned_count(); ++c)
    node_column_.push_back(first_row_ + static_cast<PetscInt>(c));
  node_column_.insert(node_column_.end(), block.ghost_global.begin(), block.ghost_global.end());
  if (params.kind == LinearSolverKind::Iterative)
    ghosted_ = std::make_unique<GhostedFields>(group, block, params.components);
  set_up(a);
}

std::unique_ptr<PetscMatrix> LinearSolver::assembled(const SparseMatrix& m) const {
  if (!block_) return std::make_unique<PetscMatrix>(comm_, m);
  // Local column j * c + k (node j, field k) is global column node_column_[j] * c + k.
  const Index c = m.rows() / block_->owned_count();
  std::vector<PetscInt> columns(static_cast<std::size_t>(m.cols()));
  for (Index j = 0; j < block_->column_count(); ++j)
    for (Index k = 0; k < c; ++k)
      columns[j * c + k] = node_column_[j] * static_cast<PetscInt>(c) + static_cast<PetscInt>(k);
  return std::make_unique<PetscMatrix>(comm_, m, first_row_ * static_cast<PetscInt>(c), columns);
}

void LinearSolver::set_up(const SparseMatrix& a) {
  PetscInt keep = params_.preconditioner_keep;
  PetscBool given = PETSC_FALSE;
  petsc_check(PetscOptionsGetInt(nullptr, params_.prefix.empty() ? nullptr : params_.prefix.c_str(),
                                 "-sparsify", &keep, &given),
              "PetscOptionsGetInt");
  if (given && (keep < 0 || keep > 1000))
    throw InputError(
        "invalid PETSc option -" + params_.prefix + "sparsify = " + std::to_string(keep) +
        ": give the off-diagonal entries a preconditioner row keeps, 0 (the whole matrix) to 1000");
  if (given) params_.preconditioner_keep = static_cast<int>(keep);
  if (params_.preconditioner_keep < 0)
    throw RunError("LinearSolver: preconditioner_keep = " +
                   std::to_string(params_.preconditioner_keep) + " is negative");

  petsc_check(KSPCreate(comm_, &ksp_), "KSPCreate");
  if (!params_.prefix.empty())
    petsc_check(KSPSetOptionsPrefix(ksp_, params_.prefix.c_str()), "KSPSetOptionsPrefix");
  PC pc = nullptr;
  petsc_check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  if (params_.kind == LinearSolverKind::Direct) {
    matrix_ = assembled(a);
    operator_ = matrix_->mat();
    petsc_check(PetscObjectReference(reinterpret_cast<PetscObject>(operator_)),
                "PetscObjectReference");
    petsc_check(KSPSetOperators(ksp_, operator_, operator_), "KSPSetOperators");
    petsc_check(KSPSetType(ksp_, KSPPREONLY), "KSPSetType");
    petsc_check(PCSetType(pc, PCLU), "PCSetType");
    petsc_check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
  } else {
    system_ = a;
    const PetscInt n = static_cast<PetscInt>(a.rows()) * params_.components;
    petsc_check(MatCreateShell(comm_, n, n, PETSC_DETERMINE, PETSC_DETERMINE, this, &operator_),
                "MatCreateShell");
    petsc_check(MatShellSetOperation(operator_, MATOP_MULT,
                                     reinterpret_cast<void (*)(void)>(&LinearSolver::shell_mult)),
                "MatShellSetOperation");
    set_preconditioner_matrix();
    petsc_check(KSPSetType(ksp_, KSPGMRES), "KSPSetType");
    petsc_check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE), "KSPSetInitialGuessNonzero");
    petsc_check(KSPSetTolerances(ksp_, params_.rtol, 0.0, PETSC_DEFAULT, params_.max_iterations),
                "KSPSetTolerances");
    petsc_check(PCSetType(pc, block_ ? PCBJACOBI : PCILU), "PCSetType");  // bjacobi: ILU(0) a block
  }
  const PetscErrorCode options = KSPSetFromOptions(ksp_);
  if (options != 0) {
    const char* text = nullptr;
    PetscErrorMessage(options, &text, nullptr);
    KSPDestroy(&ksp_);
    MatDestroy(&operator_);
    throw InputError(
        "the PETSc options given for the " + params_.prefix +
        " solver were rejected (KSPSetFromOptions: " + (text ? text : "unknown error") + ")");
  }
}

LinearSolver::~LinearSolver() {
  if (ksp_) KSPDestroy(&ksp_);
  if (operator_) MatDestroy(&operator_);
}

void LinearSolver::set_preconditioner_matrix() {
  // A new PETSc matrix each time for a sparsified copy: the kept entries follow the values, so
  // new values may keep other entries (a few entries a row: cheap beside the factorisation).
  if (params_.components == 1 && params_.preconditioner_keep == 0) {
    if (matrix_)
      matrix_->set_values(system_);
    else
      matrix_ = assembled(system_);
  } else {
    const int keep = params_.preconditioner_keep > 0 ? params_.preconditioner_keep : INT_MAX;
    matrix_ = assembled(sparsified_operator(system_, keep, params_.components));
  }
  petsc_check(KSPSetOperators(ksp_, operator_, matrix_->mat()), "KSPSetOperators");
}

void LinearSolver::set_values(const SparseMatrix& a) {
  if (params_.kind == LinearSolverKind::Direct) {
    matrix_->set_values(a);
    petsc_check(KSPSetOperators(ksp_, operator_, operator_), "KSPSetOperators");
    return;
  }
  if (a.rows() != system_.rows() || a.nonZeros() != system_.nonZeros() || !a.isCompressed())
    throw RunError(
        "LinearSolver::set_values: the matrix does not have the pattern the solver was made with");
  std::copy(a.valuePtr(), a.valuePtr() + a.nonZeros(), system_.valuePtr());
  set_preconditioner_matrix();
}

void LinearSolver::solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x,
                         const char* stage) {
  PetscInt size = 0;
  petsc_check(VecGetLocalSize(b_->vec(), &size), "VecGetLocalSize");
  if (b.size() != size || x.size() != size)
    throw RunError(std::string(stage) + ": the right-hand side has " + std::to_string(b.size()) +
                   " entries, the system " + std::to_string(size));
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
  const bool sparsified =
      params_.kind == LinearSolverKind::Iterative && params_.preconditioner_keep > 0;
  if (sparsified && (reason < 0 || its > kSparsifiedIterationLimit)) {
    // The sparsified preconditioner does not do (the diffusion number a dt nu rho(lap) is large
    // enough for the dropped entries to matter: heat at 20 times its explicit step took 155
    // iterations a solve with it, 16 with the whole matrix): build it on the whole matrix from
    // now on, and solve again from the same initial guess if this solve failed.
    params_.preconditioner_keep = 0;
    ++fallbacks_;
    matrix_.reset();  // another pattern (the KSP keeps its own reference until replaced)
    set_preconditioner_matrix();
    if (reason < 0) {
      solve(b, x, stage);
      return;
    }
  }
  if (reason < 0)
    throw RunError(std::string(stage) + ": the linear solve (" + description() + ") failed: " +
                   KSPConvergedReasons[reason] + " after " + std::to_string(its) + " iterations");
  x_->copy_to(x);
}

std::string LinearSolver::description() const {
  KSPType kt = nullptr;
  PCType pt = nullptr;
  PC pc = nullptr;
  KSPGetType(ksp_, &kt);
  KSPGetPC(ksp_, &pc);
  PCGetType(pc, &pt);
  std::string d = std::string(kt ? kt : "?") + "+" + (pt ? pt : "?");
  if (params_.kind == LinearSolverKind::Iterative && params_.preconditioner_keep > 0)
    d += " (on the matrix sparsified to " + std::to_string(params_.preconditioner_keep + 1) +
         " entries a row)";
  if (fallbacks_ > 0) d += " (on the whole matrix: the sparsified copy needed too many iterations)";
  return d;
}

}  // namespace meshfree
