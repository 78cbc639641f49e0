// A sparse linear solver on PETSc KSP for the implicit stages of the time integrators: the
// matrix comes from our Eigen operator store (core/petsc_matrix), the method is a default the
// caller picks (direct LU with MUMPS, or preconditioned GMRES) that PETSc options under the
// caller's prefix override, e.g. -imex_ksp_type bcgs -imex_pc_type hypre. Invariant: a solve that does not converge throws
// RunError naming the stage and PETSc's reason; nothing is returned as a solution.
#pragma once

#include <petscksp.h>

#include <memory>
#include <string>

#include "core/petsc_matrix.hpp"

namespace meshfree {

enum class LinearSolverKind {
  Direct,     // preonly + LU (MUMPS)
  Iterative,  // GMRES + ILU(0) (see imex_solver_params for why not AMG)
};

struct LinearSolverParams {
  LinearSolverKind kind = LinearSolverKind::Direct;
  double rtol = 1e-10;       // iterative: relative residual
  int max_iterations = 500;  // iterative
  std::string prefix;        // PETSc options prefix, e.g. "imex_"
};

class LinearSolver {
 public:
  LinearSolver(MPI_Comm comm, const SparseMatrix& a, const LinearSolverParams& params);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  // New values of the same pattern; the preconditioner (or factorisation) is rebuilt at the
  // next solve.
  void set_values(const SparseMatrix& a);
  // Solves A x = b; x holds the initial guess on entry (iterative). stage names the caller's
  // step in errors (a literal: the solve allocates nothing unless it fails).
  void solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x, const char* stage);
  long iterations() const { return iterations_; }  // summed over all solves
  long solves() const { return solves_; }
  std::string description() const;  // KSP and PC type, e.g. "gmres+hypre"

 private:
  LinearSolverParams params_;
  std::unique_ptr<PetscMatrix> matrix_;
  std::unique_ptr<PetscVector> b_, x_;
  KSP ksp_ = nullptr;
  long iterations_ = 0, solves_ = 0;
};

}  // namespace meshfree
