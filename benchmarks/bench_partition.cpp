// Benchmark of the split: the halo of every part of an n^3 lattice's RBF-FD stencil graph
// cut into P parts, by the Morton split and by PT-Scotch (core/parallel/graph_partition, on one
// process asked for P parts; a run on P processes gets the same kind of split), against the
// cubic-block model of docs/parallel.md ((s + 6)^3 - s^3 with s = (N/P)^(1/3)): mean and largest
// halo, the cut (stencil entries across parts) and the partitioner's time. Its halos anchor the
// cluster model's. `--graph full` splits the whole stencil graph instead of its nearest members.
// Sample: bench_partition --n 61 --parts 8,64,512
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/nodes/node_generators.hpp"
#include "core/parallel/graph_partition.hpp"
#include "core/parallel/node_partition.hpp"
#include "core/parallel/petsc_session.hpp"
#include "core/weights/engine_registry.hpp"
#include "core/weights/stencils.hpp"

namespace {

using namespace meshfree;

struct HaloStats {
  double mean = 0.0;
  Index largest = 0;
};

HaloStats halos(const NodePartition& p, const Stencils& stencils) {
  HaloStats h;
  for (int q = 0; q < p.parts(); ++q) {
    const Index size = static_cast<Index>(halo_nodes(p, stencils, q).size());
    h.mean += double(size) / p.parts();
    h.largest = std::max(h.largest, size);
  }
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Halo sizes of the Morton and PT-Scotch splits of an n^3 lattice's RBF-FD stencil graph"};
  int n = 41;
  std::vector<int> parts{2, 8, 64, 512};
  app.add_option("--n", n, "Nodes per side")->capture_default_str()->check(CLI::Range(3, 201));
  app.add_option("--parts", parts, "Part counts, comma-separated")
      ->delimiter(',')
      ->check(CLI::Range(2, 65536));
  std::string graph = "nearest";
  app.add_option("--graph", graph,
                 "The graph PT-Scotch splits: nearest (each row's 3^3 nearest members, as runs do) "
                 "| full (the whole stencils)")
      ->capture_default_str()
      ->check(CLI::IsMember({"nearest", "full"}));
  CLI11_PARSE(app, argc, argv);
  const PetscSession petsc({});
  MethodParams method;
  method.method = "rbf-fd";
  const NodeSet nodes = uniform_grid(3, n);
  const auto engine = make_engine(method, 3);
  const NeighbourSearch search(nodes);
  const Stencils stencils = build_stencils(nodes, search, *engine);
  const NodePartition one = partition_nodes(nodes, 1);
  Stencils in_order =
      build_stencils(nodes, search, *engine, one.order);  // the one process's rows, in Morton order
  if (graph == "nearest") in_order = nearest_members(nodes, in_order, one.order);
  std::printf("%d^3 = %lld nodes, RBF-FD stencils (mean %.1f nodes), PT-Scotch on the %s graph\n",
              n, static_cast<long long>(nodes.size()), stencils.mean_size(), graph.c_str());
  std::printf(
      "| parts | owned a part | halo, cubic-block model | Morton halo mean / largest | PT-Scotch "
      "halo mean / "
      "largest | cut entries Morton / PT-Scotch | PT-Scotch s |\n|---|---|---|---|---|---|---|\n");
  for (int p : parts) {
    if (p > nodes.size()) continue;
    const double owned = double(nodes.size()) / p;
    const double s = std::cbrt(owned);
    const double model = std::pow(s + 6.0, 3) - owned;
    const NodePartition morton = partition_nodes(nodes, p);
    const auto t0 = std::chrono::steady_clock::now();
    const GraphPartition scotch = refine_partition(MPI_COMM_SELF, one, in_order, p);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const HaloStats hm = halos(morton, stencils), hs = halos(scotch.partition, stencils);
    std::printf("| %d | %.0f | %.0f | %.0f / %lld | %.0f / %lld | %ld / %ld | %.2f |\n", p, owned,
                model, hm.mean, static_cast<long long>(hm.largest), hs.mean,
                static_cast<long long>(hs.largest), cut_entries(morton, stencils),
                cut_entries(scotch.partition, stencils), secs);
  }
  return 0;
}
