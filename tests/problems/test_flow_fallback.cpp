// The flow case's Newton solve from a transferred state (problems/cases/flow_steps' solve_flow
// with first = false) when that state is far from the flow: the solve at the target viscosity
// fails and the case falls back to the continuation from rest, reaching the same steady DFG 2D-1
// flow as a run from rest (to the solver's tolerance).
#include <catch2/catch.hpp>
#include <filesystem>

#include "core/weights/engine_registry.hpp"
#include "problems/cases/flow_steps.hpp"
#include "support/dfg_geometry.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

TEST_CASE("flow: Newton from a bad transferred state falls back to the continuation from rest",
          "[problems][newton]") {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / "flow_fallback";
  fs::create_directories(dir);
  // DFG 2D-1 (Re 20) on coarse nodes.
  write_dfg_geometry(dir / "dfg.toml", 0.03, 0.006, 0.2, 0.3);
  GeometryFlowParams params;
  params.geometry = dir / "dfg.toml";
  params.out = dir / "run";
  FillParams fill;
  const FlowDomain d = generated_flow_domain(params, fill);
  auto engine = make_engine(params.method, 2);
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  const Operators ops = build_operators(d.nodes, *engine, wanted);
  const ProcessGroup self(PETSC_COMM_SELF);
  const FlowRows rows = flow_rows(self, d, *engine, ops);
  RunRecord record("flow", params.out);
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(3 * d.nodes.size());
  const FlowSolve from_rest = solve_flow(record, self, params, d, rows, rest, true);
  REQUIRE(from_rest.steps.at_target());
  // A state far off: the flow plus a node-to-node swing of up to 18 (60 times the inflow's peak).
  Eigen::VectorXd x = rest;
  for (Index i = 0; i < x.size(); ++i) x[i] += 3.0 * ((i * 7919) % 13 - 6);
  const FlowSolve s = solve_flow(record, self, params, d, rows, x, false);
  REQUIRE(s.steps.at_target());
  // The fallback's continuation starts at a Reynolds number of one (the parameter 1).
  REQUIRE(s.steps.steps.size() > 1);
  CHECK(s.steps.steps.front().parameter == 1.0);
  const double speed = 0.3;
  const Index n = d.nodes.size();
  const double du = (x - rest).head(2 * n).cwiseAbs().maxCoeff();
  INFO(n << " nodes; max |u - u_rest| " << du);
  CHECK(du < 1e-6 * speed);
}
