// Benchmark: operator build time per node (search + stencils, weights + assembly) for one
// method on an n^dim uniform grid. Sample: bench_operators --dim 3 --n 41 --method gsph
#include <omp.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"

int main(int argc, char** argv) {
  using namespace meshfree;
  CLI::App app{"Time the operator build of one method on a uniform grid"};
  int dim = 2, n = 81;
  std::string method = "gsph", kernel = "W4", ops_name = "all";
  double support = 3.0;
  app.add_option("--dim", dim)->capture_default_str();
  app.add_option("--n", n)->capture_default_str();
  app.add_option("--method", method)->capture_default_str();
  app.add_option("--kernel", kernel)->capture_default_str();
  app.add_option("--rbf-support", support)->capture_default_str();
  app.add_option("--ops", ops_name, "all | burgers (first derivatives and Laplacian)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  MethodParams p;
  p.method = method;
  p.gsph.kernel = Kernel::from_name(kernel).type();
  p.mq.support_factor = support;
  const NodeSet nodes = uniform_grid(dim, n);
  auto engine = make_engine(p, dim);
  std::vector<Op> ops;
  if (ops_name == "burgers") {
    for (int a = 0; a < dim; ++a) ops.push_back(first_derivative(a));
    ops.push_back(Op::Laplacian);
  }
  BuildTimings t;
  Stencils st;
  const auto t0 = std::chrono::steady_clock::now();
  const Operators D = build_operators(nodes, *engine, ops, &t, &st);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "{\"method\": \"%s\", \"dim\": %d, \"n\": %d, \"nodes\": %d, \"threads\": %d, "
      "\"mean_stencil\": %.1f, \"search_s\": %.3f, \"weights_s\": %.3f, \"total_s\": %.3f, "
      "\"us_per_node\": %.2f, \"nnz_per_operator\": %ld}\n",
      engine->name().c_str(), dim, n, nodes.size(), omp_get_max_threads(), st.mean_size(), t.search,
      t.weights, total, 1e6 * total / nodes.size(), static_cast<long>(D[Op::Dx].nonZeros()));
  return 0;
}
