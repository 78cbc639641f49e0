#include "problems/cases/derivative_study.hpp"

#include <omp.h>
#include <petscsys.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "core/common/errors.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/parallel/distributed_block.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/output_lock.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/distributed_profile.hpp"
#include "problems/common/error_norms.hpp"
#include "problems/common/method_label.hpp"
#include "problems/common/run_record.hpp"

namespace meshfree {

double DerivativeStudyField::u(double x, double y) { return std::sin(x) * std::cos(y * y); }
double DerivativeStudyField::dudx(double x, double y) { return std::cos(x) * std::cos(y * y); }
double DerivativeStudyField::laplacian(double x, double y) {
  const double s = std::sin(x), y2 = y * y;
  // u_xx = -sin x cos y^2;  u_yy = -2 sin x sin y^2 - 4 y^2 sin x cos y^2
  return -s * std::cos(y2) - 2.0 * s * std::sin(y2) - 4.0 * y2 * s * std::cos(y2);
}

DerivativeStudyField::Samples DerivativeStudyField::sample(const NodeSet& nodes) {
  Samples s{Eigen::VectorXd(nodes.size()), Eigen::VectorXd(nodes.size()),
            Eigen::VectorXd(nodes.size())};
  for (Index i = 0; i < nodes.size(); ++i) {
    const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
    s.u[i] = u(x, y);
    s.dudx[i] = dudx(x, y);
    s.laplacian[i] = laplacian(x, y);
  }
  return s;
}

void DerivativeStudyParams::validate() const {
  if (n.empty()) throw InputError("invalid parameter --n: give at least one node count");
  for (int k : n) require_param(k >= 3 && k <= 2001, "--n", k, "an integer in [3, 2001]");
  if (methods.empty()) throw InputError("invalid parameter --methods: give at least one method");
  for (const auto& m : methods) parse_method_label(m, base);
}

namespace {

using clock_type = std::chrono::steady_clock;
double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

// The operators of one method on this process's rows (each process its owned block's, or all
// of them on one process) and the mean stencil size over the whole node set.
std::vector<SparseMatrix> study_operators(const ProcessGroup& group, const DistributedBlock& block,
                                          const NodeSet& nodes, WeightEngine& engine,
                                          std::span<const Op> ops, double& mean_stencil) {
  if (block.split) {
    std::vector<SparseMatrix> D = owned_row_operators(block, nodes, engine, ops);
    double members = 0.0;
    for (Index i = 0; i < block.owned_count(); ++i)
      members += double(block.local_stencils[0].of(i).size());
    mean_stencil = group.sum(members) / double(nodes.size());
    return D;
  }
  Stencils stencils;
  const Operators built = build_operators(nodes, engine, ops, nullptr, &stencils);
  mean_stencil = stencils.mean_size();
  return {built[Op::Dx], built[Op::Laplacian]};
}

// errors.csv: one row per method, size and operator.
CsvTable errors_csv(const std::vector<DerivativeStudyRow>& rows) {
  CsvTable csv({"method", "n", "h", "operator", "max_all", "rms_all", "max_interior",
                "rms_interior", "build_seconds", "mean_stencil_size"},
               {"meshfree derivative-study: errors of du/dx and of the Laplacian of "
                "u = sin(x)cos(y^2) on [0,1]^2 (SPEC 6.1); interior = nodes not on the boundary"});
  for (const auto& r : rows)
    csv.add_row({r.method, static_cast<long long>(r.n), r.h, r.op, r.max_all, r.rms_all,
                 r.max_interior, r.rms_interior, r.build_seconds, r.mean_stencil});
  return csv;
}

// The same rows in summary.json's metrics.
Json errors_json(const std::vector<DerivativeStudyRow>& rows) {
  Json table = Json::array();
  for (const auto& r : rows)
    table.push_back({{"method", r.method},
                     {"n", r.n},
                     {"h", r.h},
                     {"operator", r.op},
                     {"max_all", r.max_all},
                     {"rms_all", r.rms_all},
                     {"max_interior", r.max_interior},
                     {"rms_interior", r.rms_interior},
                     {"build_seconds", r.build_seconds}});
  return table;
}

// The observed orders of each method's max errors over the sizes, interior and all nodes.
Json observed_orders(const std::vector<std::string>& methods,
                     const std::vector<DerivativeStudyRow>& rows) {
  Json orders = Json::object();
  for (const auto& label : methods) {
    std::vector<double> h, dx, dx_all, lap, lap_all;
    for (const auto& r : rows) {
      if (r.method != label) continue;
      if (r.op == "dx") {
        h.push_back(r.h);
        dx.push_back(r.max_interior);
        dx_all.push_back(r.max_all);
      } else {
        lap.push_back(r.max_interior);
        lap_all.push_back(r.max_all);
      }
    }
    orders[label] = {{"dx_max_interior", observed_order(h, dx)},
                     {"dx_max_all", observed_order(h, dx_all)},
                     {"laplacian_max_interior", observed_order(h, lap)},
                     {"laplacian_max_all", observed_order(h, lap_all)}};
  }
  return orders;
}

void print_header(const DerivativeStudyParams& params) {
  std::printf(
      "derivative-study: u = sin(x) cos(y^2) on [0,1]^2, %zu method(s), %zu size(s), %d "
      "thread(s)\n",
      params.methods.size(), params.n.size(), omp_get_max_threads());
  std::printf("%-12s %5s %10s %11s %11s %11s %11s %9s\n", "method", "n", "h", "dx max int",
              "dx max all", "lap max int", "lap max all", "build s");
}

}  // namespace

static DerivativeStudyResult derivative_study_steps(CaseRun& run,
                                                    const DerivativeStudyParams& params) {
  const auto t_start = clock_type::now();
  const ProcessGroup& group = run.group();

  DerivativeStudyResult result;
  Json methods_json = Json::object();
  double t_build = 0.0, t_eval = 0.0, t_setup = 0.0;
  VtkSeriesWriter vtk(params.out, "derivative-study", params.vtk_cells, std::nullopt, &group);
  Json processes = Json::array();  // per node count: the owned and halo nodes of every process

  print_header(params);
  // On several processes each owns a block of the rows (core/parallel/distributed_block; one split
  // per n, made on the first method's stencil graph, so that every method's owned rows are the same
  // and fill one VTK piece): it builds their weights and multiplies them with u at its owned
  // and halo nodes, computed from their coordinates; the norms are reduced over the processes.
  for (int n : params.n) {
    auto t0 = clock_type::now();
    const NodeSet nodes = uniform_grid(2, n);
    std::optional<NodeSet> piece;  // the owned nodes when split
    PointFields fields;
    std::optional<GraphPartition> split;
    t_setup += seconds_since(t0);
    for (const auto& label : params.methods) {
      const MethodParams mp = parse_method_label(label, params.base);
      auto engine = make_engine(mp, 2);
      methods_json[label] = method_json(mp, *engine);
      const Op ops[] = {Op::Dx, Op::Laplacian};
      t0 = clock_type::now();
      if (!split) {
        const WeightEngine* first[] = {engine.get()};
        split.emplace(distributed_partition(group, nodes, first));
      }
      const DistributedBlock block = make_distributed_block(group, nodes, *engine, &*split);
      const NodeSet& row_nodes = block.split ? block.local : nodes;
      double mean_stencil = 0.0;
      const std::vector<SparseMatrix> D =
          study_operators(group, block, nodes, *engine, ops, mean_stencil);
      const double build = group.max(seconds_since(t0));  // the slowest process's
      t_build += build;
      t0 = clock_type::now();
      if (fields.scalars.empty()) {
        const DerivativeStudyField::Samples owned = DerivativeStudyField::sample(row_nodes);
        const Index m = block.owned_count();
        fields.scalars = {{"u", owned.u.head(m)},
                          {"dudx_exact", owned.dudx.head(m)},
                          {"laplacian_exact", owned.laplacian.head(m)}};
        if (block.split) piece.emplace(owned_node_set(block, nodes));
        vtk.close_seams(block, nodes);
        processes.push_back({{"n", n},
                             {"owned_nodes", block.owned_counts},
                             {"halo_nodes", block.ghost_counts},
                             {"partitioner", block.partitioner}});
      }
      const Eigen::VectorXd u =
          DerivativeStudyField::sample(row_nodes).u.head(block.column_count());
      const Eigen::VectorXd dx_num = D[0] * u;
      const Eigen::VectorXd lap_num = D[1] * u;
      const ErrorNorms e_dx = error_norms(group, row_nodes, dx_num, fields.scalars[1].second);
      const ErrorNorms e_lap = error_norms(group, row_nodes, lap_num, fields.scalars[2].second);
      t_eval += seconds_since(t0);
      const double h = 1.0 / (n - 1);
      for (const auto& [opname, e] : {std::pair{"dx", e_dx}, std::pair{"laplacian", e_lap}})
        result.rows.push_back({label, opname, n, h, e.max_all, e.rms_all, e.max_interior,
                               e.rms_interior, build, mean_stencil});
      fields.scalars.emplace_back("dudx_" + label, dx_num);
      fields.scalars.emplace_back("laplacian_" + label, lap_num);
      std::printf("%-12s %5d %10.4g %11.3e %11.3e %11.3e %11.3e %9.3f\n", label.c_str(), n, h,
                  e_dx.max_interior, e_dx.max_all, e_lap.max_interior, e_lap.max_all, build);
      std::fflush(stdout);
    }
    if (params.write_vtk) vtk.write(static_cast<double>(n), piece ? *piece : nodes, fields);
  }

  const CsvTable csv = errors_csv(result.rows);
  Json& s = run.record().summary();
  s["parameters"] = {{"field", "u = sin(x) cos(y^2)"},
                     {"domain", "[0,1]^2"},
                     {"n", params.n},
                     {"methods", methods_json},
                     {"threads", omp_get_max_threads()},
                     {"out", params.out.string()},
                     {"vtk", params.write_vtk}};
  s["metrics"] = {{"errors", errors_json(result.rows)},
                  {"observed_order", observed_orders(params.methods, result.rows)}};
  s["processes"] = {{"count", group.size}, {"per_size", processes}};
  s["timings"] = {{"setup", t_setup},
                  {"operator_build", t_build},
                  {"solve", t_eval},
                  {"total", seconds_since(t_start)}};
  s["files"] = {"errors.csv", "summary.json"};
  if (params.write_vtk) s["files"].push_back(vtk.pvd_path().filename().string());
  group.on_root([&] {  // a failed write stops every process
    csv.write(params.out / "errors.csv");
    std::printf("wrote %s\n", (params.out / "errors.csv").c_str());
  });
  return result;
}

DerivativeStudyResult run_derivative_study(const DerivativeStudyParams& params) {
  return run_case("derivative-study", params,
                  [&](CaseRun& run) { return derivative_study_steps(run, params); });
}

}  // namespace meshfree
