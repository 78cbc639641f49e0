// Newton's method for F(x) = 0 on PETSc SNES (line-search Newton) with the system's exact
// sparse Jacobian. Linear solves are GMRES (right-preconditioned, so it tests the true
// residual) preconditioned by a sparse direct LU (MUMPS) of a lagged Jacobian: the factors are
// kept across Newton steps and across solves (continuation), and rebuilt only when a linear
// solve needed more than refactor_after iterations or failed. Every choice is a PETSc option
// too (-ksp_type preonly -pc_type lu refactorises every step; -pc_factor_mat_solver_type
// superlu_dist, -snes_monitor, ...). Convergence is the system's own dimensionless residual
// measure below tol (its maximum over the processes in a distributed run, whose Jacobian is an
// MPIAIJ matrix and whose LU is MUMPS's parallel one). Invariant: solve() returns a report,
// throwing only for PETSc failures.
#pragma once

#include <petscsnes.h>

#include <memory>
#include <string>
#include <vector>

#include "core/operators/operators.hpp"
#include "core/solvers/petsc_matrix.hpp"

namespace meshfree {

// A nonlinear system with a sparse Jacobian whose pattern does not depend on x.
class NonlinearSystem {
 public:
  virtual ~NonlinearSystem() = default;
  virtual Index size() const = 0;
  virtual void residual(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> f) = 0;
  // j: compressed row-major, the same pattern at every call.
  virtual void jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, SparseMatrix& j) = 0;
  // A dimensionless size of the residual (e.g. max |F_i| / scale_i); converged below tol.
  virtual double residual_measure(const Eigen::Ref<const Eigen::VectorXd>& f) const {
    return f.cwiseAbs().maxCoeff();
  }
  // Distributed (the solver's comm has more than one process): size() is this process's rows,
  // the global rows first_row().. of the system, and the Jacobian's column c is global column
  // global_columns()[c] (the owned unknowns are this process's rows). Empty: serial, square.
  virtual PetscInt first_row() const { return 0; }
  virtual const std::vector<PetscInt>& global_columns() const {
    static const std::vector<PetscInt> none;
    return none;
  }
};

struct NewtonParams {
  double tol = 1e-9;           // on the system's residual measure
  int max_iterations = 30;     // Newton steps per solve
  int refactor_after = 10;     // GMRES iterations beyond which the LU is rebuilt
  double linear_rtol = 1e-10;  // GMRES relative tolerance on the Newton system
  // A solve stopped here leaves an inexact Newton step (still a descent direction for the
  // line search) and the next Jacobian refactorises.
  int max_linear_iterations = 30;
  bool eisenstat_walker = true;  // adaptive linear tolerances (SNESKSPSetUseEW)
  // Full Newton steps (PETSc's basic line search) instead of backtracking on the 2-norm of F,
  // for systems whose rows differ in scale so much that the 2-norm's first full step rises
  // although Newton converges (the flow on a body's walls).
  bool full_steps = false;
  int max_solves = 40;  // continuation (core/solvers/newton_continuation): solves allowed
  void validate() const;
};

struct NewtonReport {
  bool converged = false;
  std::string reason;         // PETSc's SNESConvergedReason
  int iterations = 0;         // Newton steps
  int linear_iterations = 0;  // GMRES iterations over all steps
  int factorizations = 0;     // LU factorisations in this solve
  std::vector<double>
      residuals;  // the residual measure at each Newton step (the initial one first)
};

class NewtonSolver {
 public:
  NewtonSolver(MPI_Comm comm, NonlinearSystem& system, const NewtonParams& params);
  ~NewtonSolver();
  NewtonSolver(const NewtonSolver&) = delete;
  NewtonSolver& operator=(const NewtonSolver&) = delete;

  // Solves from x (the initial guess) in place; x holds the last iterate on failure.
  NewtonReport solve(Eigen::VectorXd& x);
  // Rebuild the factorisation at the next Jacobian (e.g. after a large parameter change).
  void refresh_preconditioner() { refresh_ = true; }
  int total_factorizations() const { return factorizations_; }
  // The first process of the solver's comm (the one that prints the solves' progress).
  bool is_root() const { return rank_ == 0; }

 private:
  static PetscErrorCode form_function(SNES, Vec x, Vec f, void* ctx);
  static PetscErrorCode form_jacobian(SNES, Vec x, Mat a, Mat p, void* ctx);
  static PetscErrorCode converged_test(SNES, PetscInt it, PetscReal xnorm, PetscReal snorm,
                                       PetscReal fnorm, SNESConvergedReason* reason, void* ctx);
  MPI_Comm comm_;
  int rank_ = 0;
  NonlinearSystem& system_;
  NewtonParams params_;
  SNES snes_ = nullptr;
  SparseMatrix j_;
  std::unique_ptr<PetscMatrix> a_, p_;  // the exact Jacobian and the one factorised
  std::unique_ptr<PetscVector> x_, f_;
  Eigen::VectorXd xe_, fe_;
  bool refresh_ = true;
  int factorizations_ = 0;
  std::vector<double>* history_ = nullptr;
  std::string callback_error_;
};

}  // namespace meshfree
