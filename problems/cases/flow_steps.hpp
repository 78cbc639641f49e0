// The flow case's steps that its steady cycles (problems/cases/geometry_flow) and its unsteady
// march (geometry_flow_unsteady) share: the generated nodes with their conditions, Newton from
// rest or from a transferred state, the fields of a state and what the case measures on them
// (the force on a part from the traction, the probes' pressure, the recirculation length), a
// frame of flow.pvd, and summary.json's common parameters and result.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/flow/steady_flow_system.hpp"
#include "core/nodes/poisson_fill.hpp"
#include "core/solvers/newton_continuation.hpp"
#include "output/json_summary.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/cases/geometry_flow.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/flow_domain.hpp"

namespace meshfree {

// The velocity (u, v) and pressure of a solve, with the velocity's first derivatives.
struct FlowFields {
  Eigen::VectorXd u, v, p, ux, uy, vx, vy;
  Eigen::VectorXd vorticity() const { return vx - uy; }
};

// What one solve measured (NaN where not asked for).
struct FlowMeasures {
  double drag = NAN, lift = NAN, drag_coefficient = NAN, lift_coefficient = NAN;
  std::vector<double> probe_pressure;
  double pressure_difference = NAN, recirculation_length = NAN;
};

struct FlowSolve {
  ContinuationResult steps;
  double nu0 = 0.0;  // the continuation's first viscosity
};

// The generated nodes with their conditions; their count bounded by --max-nodes and by the
// nodes whose Newton solve (the sparse LU of the coupled Jacobian) fits in memory (`bound`).
FlowDomain generated_flow_domain(const GeometryFlowParams& params, FillParams& fill);

// This process's rows of the Newton solve: its block of the node set's split over the processes
// (core/parallel/distributed_block: PT-Scotch on the stencil graph), the operators' owned rows,
// the owned walls and outflow nodes (row indices) and the walls' velocities (per row). On one
// process every node, the whole set's operators and d's lists themselves.
struct FlowRows {
  DistributedBlock block;
  Operators ops;
  std::vector<Index> walls, outflow;
  std::vector<Eigen::Vector2d> wall_velocity;
};
// `whole`: the operators (Dx, Dy, Laplacian) of d's whole node set. Collective.
FlowRows flow_rows(const ProcessGroup& group, const FlowDomain& d, WeightEngine& engine,
                   const Operators& whole);

// The steady flow's system on the rows: the scales and the pressure smoothing of params.
// Collective.
std::unique_ptr<SteadyFlowSystem> flow_system(const GeometryFlowParams& params, const FlowDomain& d,
                                              const FlowRows& rows, const ProcessGroup& group);

// Newton on the rows from x (the unknowns u, v, p of every node, node-major per field, the same
// on every process; each process solves for its rows, one distributed system, and x is
// gathered back onto every process). From rest (first) a continuation in the viscosity from
// nu0 = U L (a Reynolds number of one) down to nu, each solve from the last: the parameter is
// nu0 / nu_current, from 1 to nu0 / nu; from a state transferred onto refined nodes one solve at
// nu, and from rest again if that one fails. Collective.
FlowSolve solve_flow(RunRecord& record, const ProcessGroup& group, const GeometryFlowParams& params,
                     const FlowDomain& d, const FlowRows& rows, Eigen::VectorXd& x, bool first);

FlowFields flow_fields(const FlowDomain& d, const Operators& ops, const Eigen::VectorXd& x);
FlowMeasures measure_flow(const GeometryFlowParams& params, const FlowDomain& d,
                          const Operators& ops, const FlowFields& f);
// A frame of flow.pvd at `time` (the cycle of a steady run, t of an unsteady one).
void write_flow_frame(VtkSeriesWriter& vtk, double time, const FlowDomain& d, const FlowFields& f);
// A solve's record in summary.json (null where not measured).
Json cycle_json(int cycle, Index nodes, const NewtonReport& report, const FlowMeasures& m);

// 2 / (U^2 L) of the coefficients, NaN without a reference speed and length.
double coefficient_scale(const GeometryFlowParams& params);
// summary.json's parameters that every flow run has.
Json flow_parameters(const GeometryFlowParams& params);
// The run's result from its last measures on d.
GeometryFlowResult flow_result(const FlowDomain& d, const FlowMeasures& m);

}  // namespace meshfree
