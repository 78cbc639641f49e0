#include "problems/cases/node_generation.hpp"

#include <cstdio>

#include "core/common/errors.hpp"
#include "core/geometry/geometry_file.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/nodes/part_conditions.hpp"
#include "core/nodes/poisson_fill.hpp"
#include "core/weights/engine_registry.hpp"
#include "core/weights/stencils.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/case_run.hpp"

namespace meshfree {

void NodesParams::validate() const {
  if (geometry.empty())
    throw InputError("--geometry is required: the geometry file (TOML) of the domain to fill");
  if (candidates < 0 || candidates > 1000)
    throw InputError("--candidates = " + std::to_string(candidates) +
                     ": must be 0 (the fill's default) or a count in [1, 1000]");
  if (max_nodes < 1 || max_nodes > 200000000)
    throw InputError("--max-nodes = " + std::to_string(max_nodes) + ": must be in [1, 2e8]");
  read();  // before MPI starts: a bad file costs no start-up and no output
}

namespace {

// The share of nodes whose stencil `method` (its default parameters) takes at its own radius.
StencilAcceptance stencil_acceptance(const NodeSet& nodes, const NeighbourSearch& search,
                                     const std::string& method) {
  MethodParams mp;
  mp.method = method;
  const std::unique_ptr<WeightEngine> engine = make_engine(mp, nodes.dim());
  const Stencils stencils = build_stencils(nodes, search, *engine);
  Index accepted = 0, interior = 0, interior_accepted = 0;
  for (Index i = 0; i < nodes.size(); ++i) {
    const bool ok = !stencils.searched[static_cast<std::size_t>(i)].widened;
    accepted += ok;
    if (!nodes.is_boundary(i)) {
      ++interior;
      interior_accepted += ok;
    }
  }
  return {method,
          static_cast<double>(accepted) / static_cast<double>(nodes.size()),
          interior ? static_cast<double>(interior_accepted) / static_cast<double>(interior) : 1.0,
          stencils.mean_size(),
          stencils.min_size(),
          stencils.max_size()};
}

// The boundary nodes of each part.
std::vector<Index> nodes_per_part(const NodeSet& nodes, std::size_t parts) {
  std::vector<Index> count(parts, 0);
  for (Index i = 0; i < nodes.size(); ++i)
    if (nodes.tag(i).part >= 0) ++count[static_cast<std::size_t>(nodes.tag(i).part)];
  return count;
}

void write_nodes_vtk(const NodesParams& params, const NodeSet& nodes, const Domain& domain) {
  PointFields fields;
  Eigen::VectorXi part(nodes.size());
  Eigen::MatrixXd normal(nodes.dim(), nodes.size());
  for (Index i = 0; i < nodes.size(); ++i) {
    part[i] = nodes.tag(i).part;
    normal.col(i) = nodes.tag(i).normal.head(nodes.dim());
  }
  fields.integers.emplace_back("part", part);
  fields.vectors.emplace_back("normal", normal);
  VtkSeriesWriter vtk(params.out, "nodes", params.vtk_cells);
  vtk.set_domain([&domain](const Eigen::Vector3d& x) { return domain.contains(x); });
  vtk.write(0.0, nodes, fields);
}

Json quality_json(const NodeQuality& q) {
  return {{"nodes", q.nodes},
          {"boundary_nodes", q.boundary_nodes},
          {"min_separation_over_h", q.min_separation},
          {"min_interior_separation_over_h", q.min_interior_separation},
          {"mean_separation_over_h", q.mean_separation},
          {"largest_empty_ball_over_h", q.largest_empty_ball},
          {"largest_empty_ball_centre",
           {q.empty_ball_centre[0], q.empty_ball_centre[1], q.empty_ball_centre[2]}}};
}

void record_nodes(RunRecord& record, const NodesParams& params, const Geometry& geometry,
                  const FillParams& fill, const NodesResult& r) {
  Json parts = Json::object();
  for (std::size_t k = 0; k < r.parts.size(); ++k) parts[r.parts[k]] = r.part_nodes[k];
  Json conditions = Json::object();
  for (std::size_t k = 0; k < geometry.conditions.size(); ++k) {
    const PartCondition& c = geometry.conditions[k];
    conditions[r.parts[k]] = {{"type", condition_type_name(c.type)}, {"value", c.value}};
  }
  Json stencils = Json::object();
  for (const StencilAcceptance& s : r.stencils)
    stencils[s.method] = {{"accepted_without_widening", s.accepted_share},
                          {"interior_accepted_without_widening", s.interior_accepted_share},
                          {"mean_size", s.mean_size},
                          {"min_size", s.min_size},
                          {"max_size", s.max_size}};
  Json& s = record.summary();
  s["parameters"] = {{"geometry", params.geometry.string()},
                     {"dimension", geometry.domain->dim()},
                     {"h", geometry.h},
                     {"smallest_h", geometry.smallest_spacing()},
                     {"seed", fill.seed},
                     {"candidates", fill.candidates},
                     {"zeta", fill.zeta},
                     {"max_nodes", fill.max_nodes},
                     {"out", params.out.string()},
                     {"vtk", params.write_vtk},
                     {"stencils", params.stencils},
                     {"conditions", conditions}};
  s["metrics"] = quality_json(r.quality);
  s["metrics"]["boundary_parts"] = parts;
  if (params.stencils) s["metrics"]["stencils"] = stencils;
  s["metrics"]["fill_nodes_per_second"] = static_cast<double>(r.quality.nodes) / r.fill_seconds;
  s["files"] = {"summary.json"};
  if (params.write_vtk) s["files"].push_back("nodes.pvd");
}

void print_nodes(const NodesResult& r) {
  const NodeQuality& q = r.quality;
  std::printf("nodes %ld (boundary %ld) in %.3f s\n", static_cast<long>(q.nodes),
              static_cast<long>(q.boundary_nodes), r.fill_seconds);
  for (std::size_t k = 0; k < r.parts.size(); ++k)
    std::printf("  part %-12s %8ld boundary nodes\n", r.parts[k].c_str(),
                static_cast<long>(r.part_nodes[k]));
  std::printf("separation / h: min %.4f (interior %.4f), mean %.4f; largest empty ball / h %.4f\n",
              q.min_separation, q.min_interior_separation, q.mean_separation, q.largest_empty_ball);
  for (const StencilAcceptance& s : r.stencils)
    std::printf(
        "%-7s stencils accepted without widening %.4f (interior %.4f), size %ld..%ld "
        "(mean %.1f)\n",
        s.method.c_str(), s.accepted_share, s.interior_accepted_share,
        static_cast<long>(s.min_size), static_cast<long>(s.max_size), s.mean_size);
  std::fflush(stdout);
}

NodesResult node_generation_steps(CaseRun& run, const NodesParams& params) {
  RunRecord& record = run.record();
  const Geometry& geometry = params.read();
  const SpacingField h = geometry.spacing();
  FillParams fill;
  fill.seed = params.seed;
  fill.candidates =
      params.candidates > 0 ? params.candidates : default_candidates(geometry.domain->dim());
  // Measured peaks: 0.68 KB per node for a 3D fill with its quality (benchmarks/
  // node_generation.sh), about twice that with the stencils.
  bound_fill(fill, params.max_nodes, 1500.0);
  record.lap("setup");
  NodesResult r;
  NodeSet nodes = fill_domain(*geometry.domain, h, fill);
  apply_part_conditions(nodes, geometry.conditions);
  record.lap("fill");
  r.fill_seconds = record.summary()["timings"]["fill"].get<double>();
  r.quality = measure_quality(nodes, *geometry.domain, h);
  if (r.quality.min_interior_separation < fill.zeta * (1.0 - 1e-12))
    throw RunError("the fill placed interior nodes closer than zeta h (" +
                   std::to_string(r.quality.min_interior_separation) + " h)");
  r.parts = geometry.domain->part_names();
  r.part_nodes = nodes_per_part(nodes, r.parts.size());
  record.lap("quality");
  if (params.stencils) {
    const NeighbourSearch search(nodes);
    for (const char* method : {"rbf-fd", "gsph"})
      r.stencils.push_back(stencil_acceptance(nodes, search, method));
    record.lap("stencils");
  }
  if (params.write_vtk) write_nodes_vtk(params, nodes, *geometry.domain);
  record.lap("vtk");
  record_nodes(record, params, geometry, fill, r);
  print_nodes(r);
  return r;
}

}  // namespace

NodesResult run_nodes(const NodesParams& params) {
  return run_case("nodes", params,
                  [&](CaseRun& run) { return node_generation_steps(run, params); });
}

}  // namespace meshfree
