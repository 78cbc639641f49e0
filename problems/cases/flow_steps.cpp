#include "problems/cases/flow_steps.hpp"

#include <petscsys.h>

#include <cmath>
#include <cstdio>

#include "core/common/errors.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/flow/steady_flow_system.hpp"
#include "core/operators/rbf_interpolation.hpp"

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

FlowSolve solve_flow(RunRecord& record, const GeometryFlowParams& params, const FlowDomain& d,
                     const Operators& ops, Eigen::VectorXd& x, bool first) {
  FlowParams fp;
  fp.nu = params.nu;
  SteadyFlowSystem system(
      d.nodes, ops, d.walls, [&d](Index i) { return d.wall_velocity[static_cast<std::size_t>(i)]; },
      fp, nullptr, nullptr, {}, d.outflow);
  const Eigen::Vector3d extent = d.geometry.domain->hi() - d.geometry.domain->lo();
  const double speed = d.speed > 0.0 ? d.speed : 1.0, length = extent.head(2).minCoeff();
  system.set_residual_scales(speed, speed * speed / length, 1.0);
  if (params.pressure_stabilisation > 0.0)
    system.set_pressure_stabilisation(params.pressure_stabilisation, speed,
                                      params.wall_pressure_smoothing);
  NewtonSolver newton(PETSC_COMM_SELF, system, params.newton);
  FlowSolve s;
  s.nu0 = std::max(params.nu, speed * length);
  const double target = s.nu0 / params.nu, start = first ? 1.0 : target;
  s.steps = record.run([&] {
    return solve_with_continuation(
        newton, x, [&](double q) { system.set_viscosity(s.nu0 / q); }, start, target, 4.0,
        params.newton.max_solves, "flow");
  });
  if (!first && !s.steps.at_target()) {
    std::printf("flow: Newton from the transferred state did not converge (%s); again from rest\n",
                s.steps.steps.empty() ? "no solve" : s.steps.steps.back().report.reason.c_str());
    x.setZero();
    return solve_flow(record, params, d, ops, x, true);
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
