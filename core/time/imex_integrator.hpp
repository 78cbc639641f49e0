// IMEX Runge-Kutta time integration of du/dt = E(t, u) + L u (SPEC §5): the stiff linear part L
// (diffusion, nu lap) implicit, the rest E (advection, forcing) explicit, so that the step is
// set by accuracy and advection instead of by the spectral radius of nu lap. Schemes: Ascher,
// Ruuth & Spiteri (1997) ARS(2,3,2), order 2, ARS(3,4,3) and ARS(4,4,3), order 3; all have an
// explicit first stage and one diagonal coefficient a for every implicit stage, so each stage
// solves
//   (C - a dt L) Y = R,
// one matrix per step size. C is the identity at free nodes and the boundary condition's row
// at constrained ones (identity for Dirichlet, n.grad for Neumann), whose right-hand side is
// the boundary data at the stage time: the boundary rows are part of the implicit system, not
// imposed afterwards. The matrices and their solvers (core/solvers/linear_solver) are cached for
// the last few step sizes (the loop shortens steps to land on output times). L Y of a stage is
// taken from its equation, (Y - R) / (a dt), so C must be the identity wherever L acts (the
// constructor checks it). Each stage's GMRES starts from R + a dt K, K its L Y extrapolated
// from the same stage of the last three equal steps. Invariant: step()
// allocates nothing once the step sizes in use are cached.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/parallel/ghosted_fields.hpp"
#include "core/solvers/linear_solver.hpp"
#include "core/time/time_integrator.hpp"

namespace meshfree {

// Butcher tableaux of an IMEX pair: explicit (ae, be) strictly lower triangular, implicit
// (ai, bi) with ai[0][0] = 0 and one diagonal value for the other stages; shared abscissae c.
struct ImexTableau {
  int stages = 0;
  int order = 0;
  std::vector<std::vector<double>> ae, ai;
  std::vector<double> be, bi, c;
  double diagonal() const { return ai[1][1]; }
};
ImexTableau imex_tableau(TimeScheme scheme);  // RunError for an explicit scheme

// The implicit part and the boundary rows of the system.
struct ImplicitPart {
  SparseMatrix linear;      // L: N x N, zero rows at the constrained nodes
  SparseMatrix constraint;  // C: N x N (see above)
  // Writes the boundary data at time t into the constrained rows of rhs (every column).
  std::function<void(double t, Fields& rhs)> boundary_data;
  // A distributed run's split (core/parallel/distributed_block), or none: then L and C are a
  // process's owned rows x (owned + halo) columns, the fields its owned rows, and the stage systems
  // are solved on all processes at once (core/solvers/linear_solver).
  const ProcessGroup* group = nullptr;
  const DistributedBlock* block = nullptr;
};

// The n x n identity (the boundary rows of an all-Dirichlet system, the free rows of any);
// with cols > n, n x cols (a process's rows, the halo's columns after them).
SparseMatrix identity_matrix(Index n, Index cols = -1);
// The stage solver the cases use: GMRES (rtol 1e-8) on all fields of a stage at once, with
// ILU(0) of the matrix sparsified to its diagonal and 6 largest entries a row (the whole
// matrix if that needs more than 30 iterations). The stage matrices C - a dt nu lap are
// dominated by their identity at the advective step, so neither AMG's hierarchy nor a sparse
// LU pays (docs/imex.md has the measurements: burgers3d RBF-FD 41^3 at nu 0.25 in 40-44 s,
// 2.15 iterations a solve from the extrapolated guesses). PETSc options with the prefix imex_
// override any of it
// (-imex_pc_type hypre, -imex_sparsify 0).
LinearSolverParams imex_solver_params();

class ImexIntegrator : public TimeStepper {
 public:
  using Rhs = std::function<void(double t, const Fields& u, Fields& dudt)>;
  using Constrain = std::function<void(double t, Fields& u)>;

  // explicit_rhs may be empty (no explicit term). constrain re-imposes the boundary values
  // exactly after each solve (the solve meets them to its tolerance).
  ImexIntegrator(TimeScheme scheme, Eigen::Index rows, Eigen::Index cols, Rhs explicit_rhs,
                 ImplicitPart implicit, Constrain constrain, const LinearSolverParams& solver);
  ~ImexIntegrator() override;

  void step(double t, double dt, Fields& u) override;
  long evaluations() const override { return evaluations_; }
  long linear_solves() const;
  long linear_iterations() const;
  long factorisations() const { return factorisations_; }  // matrices built (one per new step size)
  std::string solver_description() const;

 private:
  struct CachedSolver {
    double dt = 0.0;
    long last_use = 0;
    std::unique_ptr<LinearSolver> solver;
  };
  LinearSolver& solver_for(double dt);
  void apply_linear(const Fields& u, Fields& out);  // L u (with the halo exchange when split)
  void implicit_from_stage(double inverse_scale, Fields& k) const;
  ImexTableau tab_;
  std::string name_;
  Rhs explicit_;
  ImplicitPart implicit_;
  Constrain constrain_;
  LinearSolverParams solver_params_;
  SparseMatrix constraint_in_pattern_, linear_in_pattern_, system_;  // C and L on the union pattern
  std::array<CachedSolver, 3> cache_;
  std::vector<Fields> e_, k_;  // explicit and implicit stage derivatives
  // L Y of each stage in the last three steps (a ring, oldest at history_next_), for the
  // initial guesses; history_steps_ of them are valid (steps of history_dt_ ending at history_t_).
  std::vector<std::array<Fields, 3>> history_;
  int history_next_ = 0, history_steps_ = 0;
  double history_dt_ = 0.0, history_t_ = 0.0;
  Fields rhs_, stage_;
  std::unique_ptr<GhostedFields> ghosted_;  // split runs: u with its halo for L u
  Eigen::VectorXd b_, x_;                   // one field, for a direct solver
  std::vector<char> free_row_;              // rows where L acts (C is the identity there)
  bool stiffly_accurate_ = false;           // the step's result is its last stage
  bool first_stage_implicit_ = false;       // some a_i0 or b_0 is nonzero (L u enters the step)
  long evaluations_ = 0, uses_ = 0, factorisations_ = 0;
};

}  // namespace meshfree
