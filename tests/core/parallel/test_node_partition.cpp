// The node partition for distributed runs (core/parallel/node_partition): on a 3D node set
// whose nodes come in a random order, every node is owned by exactly one part, the blocks are
// of near-equal size, the halos hold every stencil member outside the block (checked against
// the stencils directly) and nothing else, and the Morton order keeps halos small (a random
// split's halo is most of the set); a block's owned rows built on its local node set (owned,
// ghosts and the ghosts' stencils) equal the whole operator's rows, for RBF-FD and GSPH; and
// PT-Scotch's split of the stencil graph (core/parallel/graph_partition) beats the Morton split's
// cut.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <set>

#include "core/common/errors.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/parallel/graph_partition.hpp"
#include "core/parallel/node_partition.hpp"
#include "core/parallel/periodic_operators.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

namespace {

NodeSet shuffled(const NodeSet& grid, unsigned seed) {
  std::vector<Index> perm(grid.size());
  for (Index i = 0; i < grid.size(); ++i) perm[i] = i;
  std::mt19937 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  NodeSet out(grid.dim());
  for (Index k : perm) out.add(grid.point(k), grid.spacing(k), grid.volume(k), grid.tag(k));
  return out;
}

std::unique_ptr<WeightEngine> rbf_fd_engine(int dim) {
  MethodParams method;
  method.method = "rbf-fd";
  return make_engine(method, dim);
}

}  // namespace

TEST_CASE("a partition covers every node once and its halos hold every stencil member",
          "[core][partition][quick]") {
  const NodeSet nodes = shuffled(uniform_grid(3, 13), 7);
  const auto engine = rbf_fd_engine(3);
  const NeighbourSearch search(nodes);
  const Stencils stencils = build_stencils(nodes, search, *engine);
  for (int parts : {1, 2, 3, 8}) {
    INFO(parts << " parts");
    const NodePartition p = partition_nodes(nodes, parts);
    REQUIRE(p.parts() == parts);
    std::vector<int> owners(nodes.size(), 0);
    for (int q = 0; q < parts; ++q) {
      CHECK(std::abs(p.owned(q) - nodes.size() / parts) <= 1);
      for (Index k = p.offsets[q]; k < p.offsets[q + 1]; ++k) {
        ++owners[p.order[k]];
        CHECK(p.owner(k) == q);
        CHECK(p.new_index[p.order[k]] == k);
      }
    }
    CHECK(std::all_of(owners.begin(), owners.end(), [](int c) { return c == 1; }));
    std::size_t halo_total = 0;
    for (int q = 0; q < parts; ++q) {
      const std::vector<Index> halo = halo_nodes(p, stencils, q);
      const std::set<Index> halo_set(halo.begin(), halo.end());
      std::set<Index> needed;
      for (Index k = p.offsets[q]; k < p.offsets[q + 1]; ++k)
        for (Index j : stencils.of(p.order[k]))
          if (p.owner(p.new_index[j]) != q) needed.insert(j);
      CHECK(halo_set == needed);
      CHECK(halo.size() == halo_set.size());
      halo_total += halo.size();
    }
    if (parts == 1) CHECK(halo_total == 0);
    // Contiguous blocks of the curve: at 2 parts the halo is a slab about 3 dx thick on each
    // side of the cut (2 x 3 x 13^2 = 1014 nodes of 2197); a split of the shuffled order would
    // need nearly every node on each side.
    INFO("halo nodes in all " << halo_total);
    if (parts == 2) CHECK(halo_total < 0.6 * nodes.size());
  }
  CHECK_THROWS_AS(partition_nodes(nodes, 0), InputError);
  CHECK_THROWS_AS(partition_nodes(nodes, nodes.size() + 1), InputError);
}

TEST_CASE(
    "PT-Scotch's split of the stencil graph covers every node once, balanced, with a smaller cut "
    "than Morton's",
    "[core][partition]") {
  // core/parallel/graph_partition on one process asked for several parts (a run gives one process a
  // part): on the shuffled 3D lattice, with RBF-FD's stencils, every node is in one part, each
  // part is a contiguous block of new indices in Morton order, the parts' sizes are within
  // PT-Scotch's 1 % imbalance (2 % asserted) and the cut of the full stencils (entries across
  // parts) is smaller than the Morton split's at every part count, though the split is made on
  // the stencils' nearest members (core/parallel/graph_partition's nearest_members, as runs do).
  const NodeSet nodes = shuffled(uniform_grid(3, 17), 11);
  const auto engine = rbf_fd_engine(3);
  const NeighbourSearch search(nodes);
  const Stencils stencils = build_stencils(nodes, search, *engine);
  const NodePartition initial = partition_nodes(nodes, 1);
  // The one process's rows: the Morton order's.
  const Stencils in_morton_order = build_stencils(nodes, search, *engine, initial.order);
  for (Index k = 0; k < nodes.size(); ++k) {
    const auto a = in_morton_order.of(k), b = stencils.of(initial.order[k]);
    if (!std::equal(a.begin(), a.end(), b.begin(), b.end())) {
      FAIL_CHECK("row " << k << " differs");
      break;
    }
  }
  // The graph a run splits: the 27 nearest members of each stencil.
  const Stencils graph = nearest_members(nodes, in_morton_order, initial.order);
  CHECK(graph.max_size() == 27);
  CHECK(graph.min_size() == 27);  // every RBF-FD stencil holds more than 27 nodes
  for (int parts : {2, 4, 8, 16}) {
    INFO(parts << " parts");
    const GraphPartition g = refine_partition(MPI_COMM_SELF, initial, graph, parts);
    REQUIRE(g.partitioner == "ptscotch");
    const NodePartition& p = g.partition;
    REQUIRE(p.parts() == parts);
    std::vector<int> owners(nodes.size(), 0);
    for (int q = 0; q < parts; ++q) {
      CHECK(std::abs(double(p.owned(q)) - double(nodes.size()) / parts) <=
            0.02 * nodes.size() / parts + 1);
      for (Index k = p.offsets[q]; k < p.offsets[q + 1]; ++k) {
        ++owners[p.order[k]];
        CHECK(p.new_index[p.order[k]] == k);
        if (k > p.offsets[q])
          CHECK(initial.new_index[p.order[k - 1]] < initial.new_index[p.order[k]]);
      }
    }
    CHECK(std::all_of(owners.begin(), owners.end(), [](int c) { return c == 1; }));
    const long cut = cut_entries(p, stencils),
               morton = cut_entries(partition_nodes(nodes, parts), stencils);
    INFO("cut entries: PT-Scotch " << cut << ", Morton " << morton);
    CHECK(cut < morton);
  }
  // One part: nothing to refine.
  CHECK(refine_partition(MPI_COMM_SELF, initial, in_morton_order, 1).partitioner == "none");
  CHECK_THROWS_AS(refine_partition(MPI_COMM_SELF, initial, in_morton_order, 0), InputError);
}

TEST_CASE("a process's owned rows built on its local node set equal the global operator's rows",
          "[core][partition]") {
  // The weights of a block (core/parallel/distributed_block) come from the owned nodes, the ghosts
  // and the ghosts' stencils only; they must be the rows of the operator built on the whole set,
  // for RBF-FD (local weights) on shuffled, perturbed nodes and GSPH (h and grad h from the
  // neighbours' stencils; h grows where the boundary stencils are widened) on shuffled ones.
  NodeSet perturbed = shuffled(uniform_grid(3, 11), 3);
  perturb_interior(perturbed, 0.15, 9);
  const NodeSet lattice = shuffled(uniform_grid(3, 11), 4);
  for (const char* name : {"rbf-fd", "gsph"}) {
    const NodeSet& nodes = std::string(name) == "gsph" ? lattice : perturbed;
    MethodParams method;
    method.method = name;
    method.gsph.kernel =
        KernelType::W3;  // W4's positive Laplacian needs a wider kappa at 3D corners
    const auto engine = make_engine(method, 3);
    const Op ops[] = {Op::Dx, Op::Laplacian};
    const Operators whole = build_operators(nodes, *engine, ops);
    for (int parts : {2, 3}) {
      std::vector<int> covered(nodes.size(), 0);
      for (int part = 0; part < parts; ++part) {
        INFO(name << ", part " << part << " of " << parts);
        const DistributedBlock b = make_block(nodes, *engine, parts, part);
        CHECK(b.split);
        CHECK(!b.ghosts.empty());
        for (Index i : b.owned) ++covered[i];
        const std::vector<SparseMatrix> mine = owned_row_operators(b, nodes, *engine, ops);
        // Column c of a block row is node-set node owned[c] or ghosts[c - owned].
        auto node_of = [&](Index c) {
          return c < b.owned_count() ? b.owned[c] : b.ghosts[c - b.owned_count()];
        };
        double worst = 0.0;
        for (int o = 0; o < 2; ++o) {
          const SparseMatrix& g = whole[ops[o]];
          for (Index r = 0; r < b.owned_count(); ++r) {
            const Index i = b.owned[r];
            REQUIRE(mine[o].outerIndexPtr()[r + 1] - mine[o].outerIndexPtr()[r] ==
                    g.outerIndexPtr()[i + 1] - g.outerIndexPtr()[i]);
            double scale = 0.0;
            for (SparseMatrix::InnerIterator it(g, i); it; ++it)
              scale = std::max(scale, std::abs(it.value()));
            for (SparseMatrix::InnerIterator it(mine[o], r); it; ++it)
              worst = std::max(worst, std::abs(it.value() - g.coeff(i, node_of(it.col()))) / scale);
          }
        }
        CHECK(worst < 1e-10);
      }
      CHECK(std::all_of(covered.begin(), covered.end(), [](int c) { return c == 1; }));
    }
  }
}

TEST_CASE("a block for two engines holds both engines' stencils and gives each engine's owned rows",
          "[core][partition][quick]") {
  // heat's split: the Laplacian's engine and the Neumann rows' (a lower RBF-FD degree, smaller
  // stencils). The halo is the union; each engine's owned rows equal its whole-set rows, also
  // for the engine whose stencils do not set the halo's extent.
  NodeSet nodes = shuffled(uniform_grid(2, 21), 5);
  perturb_interior(nodes, 0.15, 11);
  MethodParams wide, narrow;
  wide.method = narrow.method = "rbf-fd";
  wide.rbf_fd.poly_degree = 4;
  narrow.rbf_fd.poly_degree = 2;
  const auto e_wide = make_engine(wide, 2), e_narrow = make_engine(narrow, 2);
  const WeightEngine* engines[] = {e_narrow.get(), e_wide.get()};
  const Op ops[] = {Op::Dx};
  const Operators whole_narrow = build_operators(nodes, *e_narrow, ops);
  const Operators whole_wide = build_operators(nodes, *e_wide, ops);
  const DistributedBlock alone = make_block(nodes, *e_narrow, 3, 1);
  for (int part = 0; part < 3; ++part) {
    INFO("part " << part << " of 3");
    const DistributedBlock b = make_block(nodes, engines, 3, part);
    REQUIRE(b.local_stencils.size() == 2);
    if (part == 1) CHECK(b.ghosts.size() > alone.ghosts.size());  // the wider engine's halo
    for (int e = 0; e < 2; ++e) {
      const SparseMatrix& g = (e == 0 ? whole_narrow : whole_wide)[Op::Dx];
      const std::vector<SparseMatrix> mine =
          owned_row_operators(b, nodes, *(e == 0 ? e_narrow : e_wide), ops, e);
      double worst = 0.0;
      for (Index r = 0; r < b.owned_count(); ++r) {
        const Index i = b.owned[r];
        REQUIRE(mine[0].outerIndexPtr()[r + 1] - mine[0].outerIndexPtr()[r] ==
                g.outerIndexPtr()[i + 1] - g.outerIndexPtr()[i]);
        for (SparseMatrix::InnerIterator it(mine[0], r); it; ++it)
          worst = std::max(worst, std::abs(it.value() - g.coeff(i, column_node(b, it.col()))));
      }
      CHECK(worst < 1e-8);  // weights of size 1/dx = 20
    }
  }
}

TEST_CASE(
    "a periodic block's folded rows equal the periodic operator's rows, the images' columns its "
    "halo",
    "[core][partition][periodic][quick]") {
  // A channel periodic in x (poiseuille's layout: 14 columns on a period of 1, 15 rows), split 3
  // ways: each part builds its rows on the periodic extension and folds the image columns onto
  // their nodes (core/parallel/periodic_operators). The rows must be the serial periodic
  // operator's, the parts must cover every node once, and a part that owns nodes at x = 0 must hold
  // nodes at x near 1 in its halo (the images' columns), for RBF-FD and GSPH-W3.
  std::vector<double> xs(14);
  for (int k = 0; k < 14; ++k) xs[static_cast<std::size_t>(k)] = k / 14.0;
  const NodeSet nodes = tensor_grid({xs, uniform_axis(0.0, 1.0, 15)});
  const PeriodicAxis periodic{0, 0.0, 1.0};
  for (const char* name : {"rbf-fd", "gsph"}) {
    MethodParams method;
    method.method = name;
    method.gsph.kernel = KernelType::W3;
    const auto engine = make_engine(method, 2);
    const Op ops[] = {Op::Dx, Op::Laplacian};
    const Operators whole = build_periodic_operators(nodes, *engine, ops, periodic);
    std::vector<int> covered(nodes.size(), 0);
    for (int part = 0; part < 3; ++part) {
      INFO(name << ", part " << part);
      const PeriodicRows rows = periodic_rows_of_part(nodes, *engine, ops, periodic, 3, part);
      const DistributedBlock& b = rows.block;
      REQUIRE(rows.ops.size() == 2);
      for (Index i : b.owned) ++covered[i];
      bool owns_left_edge = false, halo_at_right_edge = false;
      for (Index i : b.owned) owns_left_edge |= nodes.coord(i, 0) == 0.0;
      for (Index g : b.ghosts) halo_at_right_edge |= nodes.coord(g, 0) > 0.8;
      if (owns_left_edge) CHECK(halo_at_right_edge);
      double worst = 0.0;
      for (int o = 0; o < 2; ++o) {
        const SparseMatrix& g = whole[ops[o]];
        REQUIRE(rows.ops[o].cols() == b.column_count());
        for (Index r = 0; r < b.owned_count(); ++r) {
          const Index i = b.owned[r];
          REQUIRE(rows.ops[o].outerIndexPtr()[r + 1] - rows.ops[o].outerIndexPtr()[r] ==
                  g.outerIndexPtr()[i + 1] - g.outerIndexPtr()[i]);
          double scale = 0.0;
          for (SparseMatrix::InnerIterator it(g, i); it; ++it)
            scale = std::max(scale, std::abs(it.value()));
          for (SparseMatrix::InnerIterator it(rows.ops[o], r); it; ++it)
            worst = std::max(worst,
                             std::abs(it.value() - g.coeff(i, column_node(b, it.col()))) / scale);
        }
      }
      CHECK(worst < 1e-10);
    }
    CHECK(std::all_of(covered.begin(), covered.end(), [](int c) { return c == 1; }));
  }
}
