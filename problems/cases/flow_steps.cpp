#include "problems/cases/flow_steps.hpp"

#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/errors.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/flow/steady_flow_system.hpp"
#include "core/operators/rbf_interpolation.hpp"
#include "core/parallel/node_values.hpp"

namespace meshfree {

FlowDomain generated_flow_domain(const GeometryFlowParams& params, FillParams& fill) {
  FlowDomain d;
  d.geometry = params.read();
  fill.seed = params.seed;
  const double fitting = max_nodes_fitting(2, MemoryModel::SteadyNewton, true);
  bound_fill(fill, params.max_nodes,
             memory_share * machine_memory_bytes() / std::max(fitting, 1.0));
  d.nodes = fill_domain(*d.geometry.domain, d.geometry.spacing(), fill);
  apply_flow_conditions(d);
  return d;
}

FlowRows flow_rows(const ProcessGroup& group, const FlowDomain& d, WeightEngine& engine,
                   const Operators& whole) {
  FlowRows r;
  r.block = make_distributed_block(group, d.nodes, engine);
  if (!r.block.split) {
    r.ops = whole;
    r.walls = d.walls;
    r.outflow = d.outflow;
    r.wall_velocity = d.wall_velocity;
    return r;
  }
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  const std::vector<SparseMatrix> m = owned_row_operators(r.block, d.nodes, engine, wanted);
  Operators::Matrices mats;
  for (std::size_t k = 0; k < m.size(); ++k)
    mats[op_index(wanted[k])] = std::make_shared<const SparseMatrix>(m[k]);
  r.ops = Operators(r.block.local, mats);
  std::vector<Index> row(static_cast<std::size_t>(d.nodes.size()), -1);
  for (Index i = 0; i < r.block.owned_count(); ++i) row[std::size_t(r.block.owned[i])] = i;
  r.wall_velocity.assign(std::size_t(r.block.owned_count()), Eigen::Vector2d::Zero());
  for (Index g : d.walls)
    if (const Index i = row[std::size_t(g)]; i >= 0) {
      r.walls.push_back(i);
      r.wall_velocity[std::size_t(i)] = d.wall_velocity[std::size_t(g)];
    }
  for (Index g : d.outflow)
    if (const Index i = row[std::size_t(g)]; i >= 0) r.outflow.push_back(i);
  std::sort(r.walls.begin(), r.walls.end());
  std::sort(r.outflow.begin(), r.outflow.end());
  return r;
}

namespace {

// The flow's speed and length scales: the largest prescribed speed (1 without one) and the
// domain's smaller side.
double flow_speed(const FlowDomain& d) { return d.speed > 0.0 ? d.speed : 1.0; }
double flow_length(const FlowDomain& d) {
  const Eigen::Vector3d extent = d.geometry.domain->hi() - d.geometry.domain->lo();
  return extent.head(2).minCoeff();
}

// The rows' unknowns [u; v; p] of the whole state x, and the whole state from every process's.
Eigen::VectorXd owned_state(const DistributedBlock& b, const Eigen::VectorXd& x) {
  const Index n = b.owned_count(), total = x.size() / 3;
  Eigen::VectorXd out(3 * n);
  for (int f = 0; f < 3; ++f)
    for (Index i = 0; i < n; ++i) out[f * n + i] = x[f * total + b.owned[std::size_t(i)]];
  return out;
}

void gather_state(const ProcessGroup& group, const DistributedBlock& b,
                  const Eigen::VectorXd& owned, Eigen::VectorXd& x) {
  const Index n = b.owned_count(), total = x.size() / 3;
  Fields mine(n, 3);
  for (int f = 0; f < 3; ++f) mine.col(f) = owned.segment(f * n, n);
  std::vector<Index> all(static_cast<std::size_t>(total));
  for (Index i = 0; i < total; ++i) all[std::size_t(i)] = i;
  const Fields whole = values_at_nodes(group, b, mine, all);
  for (int f = 0; f < 3; ++f) x.segment(f * total, total) = whole.col(f);
}

}  // namespace

std::unique_ptr<SteadyFlowSystem> flow_system(const GeometryFlowParams& params, const FlowDomain& d,
                                              const FlowRows& rows, const ProcessGroup& group) {
  FlowParams fp;
  fp.nu = params.nu;
  const FlowPartition partition =
      rows.block.split ? FlowPartition{&group, &rows.block} : FlowPartition{};
  auto system = std::make_unique<SteadyFlowSystem>(
      rows.block.split ? rows.block.local : d.nodes, rows.ops, rows.walls,
      [&rows](Index i) { return rows.wall_velocity[static_cast<std::size_t>(i)]; }, fp, nullptr,
      nullptr, partition, rows.outflow);
  const double speed = flow_speed(d), length = flow_length(d);
  system->set_residual_scales(speed, speed * speed / length, 1.0);
  if (params.pressure_stabilisation > 0.0)
    system->set_pressure_stabilisation(params.pressure_stabilisation, speed,
                                       params.wall_pressure_smoothing);
  return system;
}

FlowSolve solve_flow(RunRecord& record, const ProcessGroup& group, const GeometryFlowParams& params,
                     const FlowDomain& d, const FlowRows& rows, Eigen::VectorXd& x, bool first) {
  const std::unique_ptr<SteadyFlowSystem> owned = flow_system(params, d, rows, group);
  SteadyFlowSystem& system = *owned;
  const double speed = flow_speed(d), length = flow_length(d);
  NewtonSolver newton(group.comm, system, params.newton);
  FlowSolve s;
  s.nu0 = std::max(params.nu, speed * length);
  const double target = s.nu0 / params.nu, start = first ? 1.0 : target;
  Eigen::VectorXd mine = owned_state(rows.block, x);
  s.steps = record.run([&] {
    return solve_with_continuation(
        newton, mine, [&](double q) { system.set_viscosity(s.nu0 / q); }, start, target, 4.0,
        params.newton.max_solves, "flow");
  });
  gather_state(group, rows.block, mine, x);
  if (!first && !s.steps.at_target()) {
    std::printf("flow: Newton from the transferred state did not converge (%s); again from rest\n",
                s.steps.steps.empty() ? "no solve" : s.steps.steps.back().report.reason.c_str());
    x.setZero();
    return solve_flow(record, group, params, d, rows, x, true);
  }
  if (!s.steps.at_target()) throw RunError(continuation_failure("flow", target, s.steps));
  return s;
}

FlowFields flow_fields(const FlowDomain& d, const Operators& ops, const Eigen::VectorXd& x) {
  const Index n = d.nodes.size();
  FlowFields f;
  f.u = x.segment(0, n);
  f.v = x.segment(n, n);
  f.p = x.segment(2 * n, n);
  const SparseMatrix &dx = ops.get(Op::Dx), &dy = ops.get(Op::Dy);
  f.ux = dx * f.u;
  f.uy = dy * f.u;
  f.vx = dx * f.v;
  f.vy = dy * f.v;
  return f;
}

FlowMeasures measure_flow(const GeometryFlowParams& params, const FlowDomain& d,
                          const Operators& ops, const FlowFields& f) {
  FlowMeasures m;
  if (!params.force_part.empty()) {
    const int part = d.geometry.domain->part_index(params.force_part);
    const Eigen::Vector2d force = PartTraction(d, part, ops).force(f.u, f.v, f.p, params.nu);
    m.drag = force.x();
    m.lift = force.y();
    m.drag_coefficient = coefficient_scale(params) * m.drag;  // NaN without a reference
    m.lift_coefficient = coefficient_scale(params) * m.lift;
  }
  if (!params.probes.empty()) {
    const Eigen::Map<const Eigen::MatrixXd> points(params.probes.data(), 2,
                                                   Index(params.probes.size() / 2));
    const Eigen::VectorXd at = rbf_interpolation_matrix(d.nodes, points, 3) * f.p;
    m.probe_pressure.assign(at.data(), at.data() + at.size());
    if (m.probe_pressure.size() >= 2)
      m.pressure_difference = m.probe_pressure[0] - m.probe_pressure[1];
  }
  if (!params.wake_axis.empty())
    m.recirculation_length = recirculation_length(d.nodes, f.u, f.v, params.wake_axis);
  return m;
}

void write_flow_frame(VtkSeriesWriter& vtk, double time, const FlowDomain& d, const FlowFields& f) {
  PointFields fields;
  Eigen::MatrixXd velocity(2, d.nodes.size());
  velocity.row(0) = f.u.transpose();
  velocity.row(1) = f.v.transpose();
  Eigen::VectorXi part(d.nodes.size());
  for (Index i = 0; i < d.nodes.size(); ++i) part[i] = d.nodes.tag(i).part;
  fields.vectors.emplace_back("velocity", velocity);
  fields.scalars.emplace_back("p", f.p);
  fields.scalars.emplace_back("vorticity", f.vorticity());
  fields.integers.emplace_back("part", part);
  vtk.write(time, d.nodes, fields);
}

Json cycle_json(int cycle, Index nodes, const NewtonReport& report, const FlowMeasures& m) {
  auto number = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  return {{"cycle", cycle},
          {"nodes", nodes},
          {"newton_iterations", report.iterations},
          {"drag", number(m.drag)},
          {"lift", number(m.lift)},
          {"c_d", number(m.drag_coefficient)},
          {"c_l", number(m.lift_coefficient)},
          {"delta_p", number(m.pressure_difference)},
          {"l_a", number(m.recirculation_length)}};
}

double coefficient_scale(const GeometryFlowParams& params) {
  return params.reference_speed > 0.0
             ? 2.0 / (params.reference_speed * params.reference_speed * params.reference_length)
             : NAN;
}

Json flow_parameters(const GeometryFlowParams& params) {
  return {{"geometry", params.geometry.string()},
          {"nu", params.nu},
          {"method", params.method.method},
          {"force_part", params.force_part},
          {"reference_speed", params.reference_speed},
          {"reference_length", params.reference_length},
          {"seed", params.seed},
          {"out", params.out.string()}};
}

GeometryFlowResult flow_result(const FlowDomain& d, const FlowMeasures& m) {
  GeometryFlowResult r;
  r.nodes = d.nodes.size();
  r.drag = m.drag;
  r.lift = m.lift;
  r.drag_coefficient = m.drag_coefficient;
  r.lift_coefficient = m.lift_coefficient;
  r.probe_pressure = m.probe_pressure;
  if (std::isfinite(m.recirculation_length)) r.recirculation_length = m.recirculation_length;
  return r;
}

}  // namespace meshfree
