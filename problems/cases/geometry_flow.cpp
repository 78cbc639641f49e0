#include "problems/cases/geometry_flow.hpp"

#include <petscsys.h>

#include <cmath>
#include <cstdio>

#include "core/common/errors.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/flow/steady_flow_system.hpp"
#include "core/geometry/geometry_file.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/nodes/part_conditions.hpp"
#include "core/nodes/poisson_fill.hpp"
#include "core/operators/rbf_interpolation.hpp"
#include "core/solvers/newton_continuation.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/case_run.hpp"

namespace meshfree {

namespace {

// InputError unless the geometry is one the flow takes: 2D, a flow condition on every part, the
// force part one of its parts.
void check_flow_geometry(const Geometry& g, const GeometryFlowParams& params) {
  const std::string where = "geometry " + params.geometry.string();
  if (g.domain->dim() != 2) throw InputError(where + ": the flow case takes 2D domains (yet)");
  if (g.conditions.empty())
    throw InputError(where +
                     ": the flow needs a [boundary] table (wall, inflow, outflow per part)");
  for (std::size_t k = 0; k < g.conditions.size(); ++k)
    if (!g.conditions[k].is_flow())
      throw InputError(where + ", [boundary], " + g.domain->part_names()[k] +
                       ": type = " + condition_type_name(g.conditions[k].type) +
                       ": the flow takes wall, inflow or outflow");
  if (!params.force_part.empty() && g.domain->part_index(params.force_part) < 0)
    throw InputError("--force-part = " + params.force_part +
                     ": no part of the domain has that name");
}

// The nodes, their conditions and the rows the flow gives them.
struct FlowDomain {
  Geometry geometry;
  NodeSet nodes{2};
  std::vector<Index> walls, outflow;
  std::vector<Eigen::Vector2d> wall_velocity;  // per node (zero off the walls)
  double speed = 0.0;                          // the largest prescribed speed
};

// An outflow node on a wall or inflow (a corner) is a wall.
FlowDomain flow_domain(const GeometryFlowParams& params) {
  FlowDomain d;
  d.geometry = params.read();
  const Geometry& g = d.geometry;
  FillParams fill;
  fill.seed = params.seed;
  // The node count whose Newton solve (the sparse LU of the coupled Jacobian) fits in memory.
  const double fitting = max_nodes_fitting(2, MemoryModel::SteadyNewton, true);
  bound_fill(fill, params.max_nodes,
             memory_share * machine_memory_bytes() / std::max(fitting, 1.0));
  d.nodes = fill_domain(*g.domain, g.spacing(), fill);
  apply_part_conditions(d.nodes, g.conditions);
  const double eps = 1e-9 * (g.domain->hi() - g.domain->lo()).norm();
  d.wall_velocity.assign(static_cast<std::size_t>(d.nodes.size()), Eigen::Vector2d::Zero());
  for (Index i = 0; i < d.nodes.size(); ++i) {
    const BoundaryTag& tag = d.nodes.tag(i);
    if (tag.part < 0) continue;
    const PartCondition& c = g.conditions[static_cast<std::size_t>(tag.part)];
    const Eigen::Vector3d x(d.nodes.coord(i, 0), d.nodes.coord(i, 1), 0.0);
    int fixed_by = tag.part;  // the condition that fixes the velocity here
    if (c.type == PartCondition::Type::Outflow) {
      fixed_by = -1;
      for (std::size_t k = 0; k < g.conditions.size() && fixed_by < 0; ++k)
        if (g.conditions[k].type != PartCondition::Type::Outflow &&
            g.domain->distance_to_part(static_cast<int>(k), x) < eps)
          fixed_by = static_cast<int>(k);
    }
    if (fixed_by < 0) {
      d.outflow.push_back(i);
      continue;
    }
    d.walls.push_back(i);
    const Eigen::Vector3d w =
        g.conditions[static_cast<std::size_t>(fixed_by)].velocity_at(x, tag.normal);
    d.wall_velocity[static_cast<std::size_t>(i)] = w.head<2>();
    d.speed = std::max(d.speed, w.norm());
  }
  return d;
}

// The force on a part: F = sum over the boundary's half-segments on the part of
// |segment| sigma_i . n, sigma_i the stress at the segment's node, n the part's exact normal at
// the segment's midpoint turned out of the body. The half-segments run from each boundary node
// half way to its two neighbours along the boundary (the nearest, and the nearest at more than
// 60 degrees from it); one belongs to the part nearest its midpoint. Corners are thus split
// between their sides, and each side integrates with its own normal.
Eigen::Vector2d part_force(const FlowDomain& d, int part, const Eigen::VectorXd& ux,
                           const Eigen::VectorXd& uy, const Eigen::VectorXd& vx,
                           const Eigen::VectorXd& vy, const Eigen::VectorXd& p, double nu) {
  const Domain& domain = *d.geometry.domain;
  NodeSet boundary(2);
  std::vector<Index> index;
  for (Index i = 0; i < d.nodes.size(); ++i)
    if (d.nodes.tag(i).part >= 0) {
      boundary.add(d.nodes.point(i), d.nodes.spacing(i), d.nodes.volume(i));
      index.push_back(i);
    }
  const NeighbourSearch search(boundary);
  const int parts = static_cast<int>(domain.part_names().size());
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (Index k = 0; k < boundary.size(); ++k) {
    const Eigen::Vector2d x = boundary.point(k);
    const std::vector<Index> near = search.nearest(boundary.point_data(k), 8);
    std::vector<Eigen::Vector2d> halves;
    for (std::size_t c = 1; c < near.size() && halves.size() < 2; ++c) {
      const Eigen::Vector2d s = 0.5 * (boundary.point(near[c]) - x);
      if (halves.empty() || s.normalized().dot(halves[0].normalized()) < 0.5) halves.push_back(s);
    }
    const Index i = index[static_cast<std::size_t>(k)];
    const double sxx = -p[i] + 2.0 * nu * ux[i], syy = -p[i] + 2.0 * nu * vy[i],
                 sxy = nu * (uy[i] + vx[i]);
    for (const Eigen::Vector2d& s : halves) {
      const Eigen::Vector3d mid(x.x() + 0.5 * s.x(), x.y() + 0.5 * s.y(), 0.0);
      int nearest = -1;
      double best = INFINITY;
      for (int q = 0; q < parts; ++q)
        if (const double dist = domain.distance_to_part(q, mid); dist < best) {
          best = dist;
          nearest = q;
        }
      if (nearest != part) continue;
      const Eigen::Vector2d n = -domain.nearest_on_part(part, mid).normal.head<2>();
      f += s.norm() * Eigen::Vector2d(sxx * n.x() + sxy * n.y(), sxy * n.x() + syy * n.y());
    }
  }
  return f;
}

void write_flow_vtk(const GeometryFlowParams& params, const FlowDomain& d, const Eigen::VectorXd& u,
                    const Eigen::VectorXd& v, const Eigen::VectorXd& p,
                    const Eigen::VectorXd& vorticity) {
  PointFields fields;
  Eigen::MatrixXd velocity(2, d.nodes.size());
  velocity.row(0) = u.transpose();
  velocity.row(1) = v.transpose();
  Eigen::VectorXi part(d.nodes.size());
  for (Index i = 0; i < d.nodes.size(); ++i) part[i] = d.nodes.tag(i).part;
  fields.vectors.emplace_back("velocity", velocity);
  fields.scalars.emplace_back("p", p);
  fields.scalars.emplace_back("vorticity", vorticity);
  fields.integers.emplace_back("part", part);
  VtkSeriesWriter vtk(params.out, "flow", params.vtk_cells);
  const std::shared_ptr<const Domain> domain = d.geometry.domain;
  vtk.set_domain([domain](const Eigen::Vector3d& x) { return domain->contains(x); });
  vtk.write(0.0, d.nodes, fields);
}

// The recirculation length along the segment a -> b: the distance from a to the first point
// where the velocity along the segment turns from backward (< 0) to forward, linearly
// interpolated between the samples; 0 when it is never backward. Throws when the backward flow
// reaches b (the segment is too short).
double recirculation_length(const NodeSet& nodes, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& v, const std::vector<double>& axis) {
  constexpr Index samples = 1000;
  const Eigen::Vector2d a(axis[0], axis[1]), b(axis[2], axis[3]);
  const Eigen::Vector2d along = (b - a).normalized();
  Eigen::MatrixXd points(2, samples);
  for (Index k = 0; k < samples; ++k)
    points.col(k) = a + (b - a) * (double(k) / double(samples - 1));
  const SparseMatrix at = rbf_interpolation_matrix(nodes, points, 3);
  const Eigen::VectorXd w = along.x() * (at * u) + along.y() * (at * v);
  bool backward = false;
  for (Index k = 1; k < samples; ++k) {
    if (w[k] < 0.0) backward = true;
    if (backward && w[k] >= 0.0) {
      const double s = w[k - 1] / (w[k - 1] - w[k]);  // the zero between samples k - 1 and k
      return (double(k - 1) + s) / double(samples - 1) * (b - a).norm();
    }
  }
  if (backward)
    throw RunError("--wake-axis: the flow is still backward at its end; give a longer axis");
  return 0.0;
}

std::vector<double> viscosities(const ContinuationResult& steps, double nu0) {
  std::vector<double> out;
  for (const ContinuationStep& s : steps.steps) out.push_back(nu0 / s.parameter);
  return out;
}

GeometryFlowResult geometry_flow_steps(CaseRun& run, const GeometryFlowParams& params) {
  RunRecord& record = run.record();
  const FlowDomain d = flow_domain(params);
  const int force_part =
      params.force_part.empty() ? -1 : d.geometry.domain->part_index(params.force_part);
  record.lap("setup");
  auto engine = make_engine(params.method, 2);
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  const Operators ops = build_operators(d.nodes, *engine, wanted);
  record.lap("operator_build");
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
  Eigen::VectorXd x = Eigen::VectorXd::Zero(system.size());
  // Continuation in the viscosity from nu0 = U L (a Reynolds number of one) down to nu, each
  // solve from the last: the parameter is nu0 / nu_current, from 1 to nu0 / nu.
  const double nu0 = std::max(params.nu, speed * length);
  const ContinuationResult steps = record.run([&] {
    return solve_with_continuation(
        newton, x, [&](double q) { system.set_viscosity(nu0 / q); }, 1.0, nu0 / params.nu, 4.0,
        params.newton.max_solves, "flow");
  });
  if (!steps.at_target()) throw RunError(continuation_failure("flow", nu0 / params.nu, steps));
  const NewtonReport& report = steps.steps.back().report;
  GeometryFlowResult r;
  r.nodes = d.nodes.size();
  r.converged = report.converged;
  r.newton_iterations = report.iterations;
  const Index n = d.nodes.size();
  const Eigen::VectorXd u = x.segment(0, n), v = x.segment(n, n), p = x.segment(2 * n, n);
  const SparseMatrix &dx = ops.get(Op::Dx), &dy = ops.get(Op::Dy);
  const Eigen::VectorXd ux = dx * u, uy = dy * u, vx = dx * v, vy = dy * v;
  if (force_part >= 0) {
    const Eigen::Vector2d f = part_force(d, force_part, ux, uy, vx, vy, p, params.nu);
    r.drag = f.x();
    r.lift = f.y();
    if (params.reference_speed > 0.0) {
      const double scale =
          2.0 / (params.reference_speed * params.reference_speed * params.reference_length);
      r.drag_coefficient = scale * r.drag;
      r.lift_coefficient = scale * r.lift;
    }
  }
  if (!params.probes.empty()) {
    const Eigen::Map<const Eigen::MatrixXd> points(params.probes.data(), 2,
                                                   Index(params.probes.size() / 2));
    const Eigen::VectorXd at = rbf_interpolation_matrix(d.nodes, points, 3) * p;
    r.probe_pressure.assign(at.data(), at.data() + at.size());
  }
  if (!params.wake_axis.empty())
    r.recirculation_length = recirculation_length(d.nodes, u, v, params.wake_axis);
  if (params.write_vtk) write_flow_vtk(params, d, u, v, p, vx - uy);
  record.lap("output");
  Json& s = record.summary();
  s["parameters"] = {{"geometry", params.geometry.string()},
                     {"nu", params.nu},
                     {"method", params.method.method},
                     {"force_part", params.force_part},
                     {"reference_speed", params.reference_speed},
                     {"reference_length", params.reference_length},
                     {"seed", params.seed},
                     {"out", params.out.string()}};
  s["metrics"] = {{"nodes", r.nodes},
                  {"walls", d.walls.size()},
                  {"outflow", d.outflow.size()},
                  {"newton",
                   {{"converged", report.converged},
                    {"reason", report.reason},
                    {"iterations", report.iterations},
                    {"residuals", report.residuals},
                    {"continuation_viscosities", viscosities(steps, nu0)}}},
                  {"drag", r.drag},
                  {"lift", r.lift},
                  {"drag_coefficient", r.drag_coefficient},
                  {"lift_coefficient", r.lift_coefficient},
                  {"probe_pressure", r.probe_pressure}};
  if (r.probe_pressure.size() >= 2)
    s["metrics"]["pressure_difference"] = r.probe_pressure[0] - r.probe_pressure[1];
  if (r.recirculation_length >= 0.0) s["metrics"]["recirculation_length"] = r.recirculation_length;
  std::printf("flow: %ld nodes, Newton %s in %d steps\n", static_cast<long>(r.nodes),
              report.converged ? "converged" : "did not converge", report.iterations);
  if (force_part >= 0)
    std::printf("force on %s: drag %.8g lift %.8g; c_D %.6f c_L %.6f\n", params.force_part.c_str(),
                r.drag, r.lift, r.drag_coefficient, r.lift_coefficient);
  if (r.probe_pressure.size() >= 2)
    std::printf("pressure difference between the first two probes %.6f\n",
                r.probe_pressure[0] - r.probe_pressure[1]);
  if (r.recirculation_length >= 0.0)
    std::printf("recirculation length %.6f\n", r.recirculation_length);
  std::fflush(stdout);
  if (!report.converged)
    throw RunError("Newton did not converge (" + report.reason + ", " +
                   std::to_string(report.iterations) + " steps)");
  return r;
}

}  // namespace

void GeometryFlowParams::validate() const {
  if (geometry.empty())
    throw InputError("--geometry is required: the geometry file (TOML) with a [boundary] table");
  require_param(nu > 0.0 && std::isfinite(nu), "--nu", nu, "> 0");
  require_param(reference_speed >= 0.0, "--reference-speed", reference_speed, ">= 0");
  require_param(reference_length >= 0.0, "--reference-length", reference_length, ">= 0");
  require_param(pressure_stabilisation >= 0.0 && std::isfinite(pressure_stabilisation),
                "--pressure-stabilisation", pressure_stabilisation, ">= 0");
  require_param(wall_pressure_smoothing >= 0.0 && std::isfinite(wall_pressure_smoothing),
                "--wall-pressure-smoothing", wall_pressure_smoothing, ">= 0");
  refuse_unused(pressure_stabilisation == 0.0 &&
                    wall_pressure_smoothing != GeometryFlowParams{}.wall_pressure_smoothing,
                "--wall-pressure-smoothing", wall_pressure_smoothing,
                "applies only with --pressure-stabilisation > 0");
  if ((reference_speed > 0.0) != (reference_length > 0.0))
    throw InputError(
        "--reference-speed and --reference-length go together (the coefficients "
        "2 F / (U^2 L) need both)");
  if (!wake_axis.empty()) {
    if (wake_axis.size() != 4)
      throw InputError("--wake-axis takes x0,y0,x1,y1 (4 numbers), not " +
                       std::to_string(wake_axis.size()));
    for (double c : wake_axis) require_param(std::isfinite(c), "--wake-axis", c, "finite");
    if (wake_axis[0] == wake_axis[2] && wake_axis[1] == wake_axis[3])
      throw InputError("--wake-axis: its two ends are the same point");
  }
  if (probes.size() % 2 != 0)
    throw InputError("--probes takes x, y pairs, not " + std::to_string(probes.size()) +
                     " numbers");
  require_param(max_nodes >= 1 && max_nodes <= 20000000, "--max-nodes", double(max_nodes),
                "in [1, 2e7]");
  method.validate();
  newton.validate();
  check_flow_geometry(read(), *this);  // before MPI starts: bad input costs none
}

GeometryFlowResult run_geometry_flow(const GeometryFlowParams& params) {
  return run_case("flow", params, [&](CaseRun& run) { return geometry_flow_steps(run, params); });
}

}  // namespace meshfree
