// The steady cases' choice of solver (cavity, natconv): Newton on the steady equations
// (core/steady_flow_system, PETSc SNES) or the explicit march to steady state, and the
// summary.json record of a Newton run: per grid level, each continuation solve's parameter,
// Newton and linear iterations, factorisations, time and residual history.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/newton_continuation.hpp"
#include "output/json_summary.hpp"

namespace meshfree {

enum class SteadySolver { Newton, March };
SteadySolver steady_solver_from_name(const std::string& name);  // newton | march
std::string steady_solver_name(SteadySolver s);

struct SteadyNewtonTotals {
  long newton_iterations = 0, linear_iterations = 0, factorizations = 0, solves = 0;
};

// The node counts of the grid-sequencing levels, coarsest first: n, then (n + 1) / 2 made odd
// (so that x = 0.5 stays a node line) while at least coarsest (0: n alone).
std::vector<int> sequencing_levels(int n, int coarsest);

// Runs the continuation of one grid level from start to target and checks its outcome: the
// finest level must reach the target; a coarser one may stop short (a fold of the coarse
// discrete branch), the next level continuing from the parameter it reached. Throws RunError
// (stage and last parameter) when a level converges nowhere or the finest misses the target.
ContinuationResult solve_grid_level(NewtonSolver& newton, Eigen::VectorXd& x,
                                    const std::function<void(double)>& set_parameter, double start, double target,
                                    double growth, int max_solves, const std::string& stage, bool finest);

// One level's record {n, nodes, solves: [...]}; adds its counts to totals.
Json newton_level_json(int n, Index nodes, const ContinuationResult& result, SteadyNewtonTotals& totals);

}  // namespace meshfree
