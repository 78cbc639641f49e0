// The steady cases' choice of solver (cavity, natconv): Newton on the steady equations
// (core/steady_flow_system, PETSc SNES) or the explicit march to steady state, and the
// summary.json record of a Newton run: per grid level, each continuation solve's parameter,
// Newton and linear iterations, factorisations, time and residual history.
#pragma once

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

// One level's record {n, nodes, solves: [...]}; adds its counts to totals.
Json newton_level_json(int n, Index nodes, const std::vector<ContinuationStep>& steps, SteadyNewtonTotals& totals);

}  // namespace meshfree
