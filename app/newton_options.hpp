// Command-line options of the steady cases' solver (cavity, natconv): --solver newton|march,
// Newton's tolerance and bounds, grid sequencing and continuation. PETSc's own options
// (-snes_monitor, -ksp_type, -pc_factor_mat_solver_type, ...) pass through to PETSc.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "core/solvers/newton_solver.hpp"
#include "problems/common/steady_solver.hpp"

namespace meshfree::cli {

inline void add_newton_options(CLI::App& sub, SteadySolver& solver, NewtonParams& newton,
                               int& coarsest, double& continuation_start,
                               const std::string& parameter) {
  auto name = std::make_shared<std::string>(steady_solver_name(solver));
  sub.add_option(
         "--solver", *name,
         "newton (the steady equations solved as one system, PETSc SNES) | march (explicit time "
         "stepping to steady state)")
      ->capture_default_str()
      ->each([&solver, name](const std::string& v) { solver = steady_solver_from_name(v); });
  sub.add_option("--newton-tol", newton.tol,
                 "newton: converged when max |residual| / scale is below this")
      ->capture_default_str();
  sub.add_option("--newton-max-iterations", newton.max_iterations,
                 "newton: Newton steps allowed per solve")
      ->capture_default_str();
  sub.add_option(
         "--refactor-after", newton.refactor_after,
         "newton: rebuild the LU preconditioner after a linear solve needing more GMRES iterations")
      ->capture_default_str();
  sub.add_option("--max-solves", newton.max_solves,
                 "newton: continuation solves allowed on the coarsest level")
      ->capture_default_str();
  sub.add_option(
         "--newton-coarsest", coarsest,
         "newton: grid sequencing from this many nodes per side (halving n); 0 = solve on --n only")
      ->capture_default_str();
  sub.add_option(
         "--continuation-start", continuation_start,
         "newton: " + parameter + " continuation starts here on the coarsest level (from rest)")
      ->capture_default_str();
}

}  // namespace meshfree::cli
