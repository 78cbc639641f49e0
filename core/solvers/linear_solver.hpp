// A sparse linear solver on PETSc KSP for the implicit stages of the time integrators: the
// matrix comes from our Eigen operator store (core/solvers/petsc_matrix), the method is a default
// the caller picks (direct LU with MUMPS, or preconditioned GMRES) that PETSc options under the
// caller's prefix override, e.g. -imex_ksp_type bcgs -imex_pc_type hypre.
// The iterative solver applies the matrix through a PETSc shell operator that runs our OpenMP
// product (core/operators/fields) on all the fields of a stage at once (u, v, w interleaved, as
// Fields stores them: one pass over the matrix serves every field), and builds its preconditioner
// on an assembled copy: the matrix itself, or a sparsified one
// (core/operators/sparsified_operator), which costs a few entries a row to apply instead of the
// stencil's 30-110 (if a solve fails with it or needs more than kSparsifiedIterationLimit
// iterations, the preconditioner is rebuilt on the whole matrix for good, and a failed solve
// repeated). Invariant: a solve that does not converge throws RunError naming the stage and PETSc's
// reason; nothing is returned as a solution. Distributed (core/parallel/distributed_block): the
// matrix is a process's owned rows with the halo's columns after them; the shell's product fetches
// the halo (core/parallel/ghosted_fields), the assembled copy is an MPIAIJ matrix, and the default
// preconditioner is block Jacobi with ILU(0) in each process's block (PETSc's ILU is serial), e.g.
// -imex_pc_type hypre for AMG.
#pragma once

#include <petscksp.h>

#include <memory>
#include <string>

#include "core/parallel/distributed_block.hpp"
#include "core/parallel/ghosted_fields.hpp"
#include "core/solvers/petsc_matrix.hpp"

namespace meshfree {

enum class LinearSolverKind {
  Direct,     // preonly + LU (MUMPS), one field a solve
  Iterative,  // GMRES + ILU(0) (see imex_solver_params for why not AMG)
};

constexpr int kSparsifiedIterationLimit = 30;

struct LinearSolverParams {
  LinearSolverKind kind = LinearSolverKind::Direct;
  double rtol = 1e-10;       // iterative: relative residual
  int max_iterations = 500;  // iterative
  std::string prefix;        // PETSc options prefix, e.g. "imex_"
  int components = 1;        // iterative: fields solved together, interleaved (1..64)
  // Iterative: 0 preconditions the matrix itself; k > 0 a copy with the diagonal and the k
  // largest off-diagonal entries of each row. -<prefix>sparsify k overrides it.
  int preconditioner_keep = 0;
};

class LinearSolver {
 public:
  LinearSolver(MPI_Comm comm, const SparseMatrix& a, const LinearSolverParams& params);
  // Distributed: a is this process's rows, block.owned_count() x block.column_count(); b and x
  // of solve() hold the owned rows' entries. Collective: every process builds and solves at once.
  LinearSolver(const ProcessGroup& group, const DistributedBlock& block, const SparseMatrix& a,
               const LinearSolverParams& params);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  // New values of the same pattern; the preconditioner (or factorisation) is rebuilt at the
  // next solve.
  void set_values(const SparseMatrix& a);
  // Solves A x = b; x holds the initial guess on entry (iterative). With c components, b and x
  // hold c interleaved fields (n c entries) and each field is solved with A. stage names the
  // caller's step in errors (a literal: the solve allocates nothing unless it fails).
  void solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x,
             const char* stage);
  long iterations() const { return iterations_; }  // summed over all solves
  long solves() const { return solves_; }
  std::string description() const;  // KSP and PC type, e.g. "gmres+ilu"
  int components() const { return params_.components; }

 private:
  static PetscErrorCode shell_mult(Mat shell, Vec x, Vec y);
  void set_up(const SparseMatrix& a);
  void set_preconditioner_matrix();
  // An assembled PETSc matrix of m (one field, or `components` interleaved), distributed when
  // the solver is.
  std::unique_ptr<PetscMatrix> assembled(const SparseMatrix& m) const;
  MPI_Comm comm_;
  LinearSolverParams params_;
  const DistributedBlock* block_ = nullptr;  // distributed: this process's rows
  std::unique_ptr<GhostedFields> ghosted_;   // distributed: the shell's halo
  PetscInt first_row_ = 0;                   // distributed: global index of owned row 0
  std::vector<PetscInt> node_column_;        // distributed: global node of each local column
  SparseMatrix system_;                      // iterative: the matrix the shell applies
  std::unique_ptr<PetscMatrix> matrix_;      // the assembled matrix the PC is built on
  Mat operator_ = nullptr;                   // iterative: the shell; direct: matrix_'s
  std::unique_ptr<PetscVector> b_, x_;
  KSP ksp_ = nullptr;
  long iterations_ = 0, solves_ = 0, fallbacks_ = 0;
};

}  // namespace meshfree
