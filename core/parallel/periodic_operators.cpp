#include "core/parallel/periodic_operators.hpp"

#include <algorithm>
#include <numeric>

#include "core/common/errors.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/parallel/graph_partition.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree {

PeriodicExtension periodic_extension(const NodeSet& nodes, const PeriodicAxis& pa, double reach) {
  require_param(pa.period > 0.0, "period", pa.period, "> 0");
  require_param(reach < 0.5 * pa.period, "periodic stencil reach", reach, "below half the period");
  PeriodicExtension ext{NodeSet(nodes.dim()), {}};
  ext.nodes.reserve(nodes.size() * 2);
  for (Index i = 0; i < nodes.size(); ++i) {
    const double x = nodes.coord(i, pa.axis);
    if (x < pa.lo - 1e-12 || x >= pa.lo + pa.period - 1e-12)
      throw InputError("periodic node set: node " + std::to_string(i) +
                       " lies outside [lo, lo + period)");
    ext.nodes.add(nodes.point(i), nodes.spacing(i), nodes.volume(i), nodes.tag(i));
    ext.origin.push_back(i);
  }
  for (Index i = 0; i < nodes.size(); ++i) {
    const double s = nodes.coord(i, pa.axis) - pa.lo;
    for (double shift : {pa.period, -pa.period}) {
      const double image = s + shift;
      if (image < -reach || image > pa.period + reach) continue;
      Eigen::VectorXd x = nodes.point(i);
      x[pa.axis] += shift;
      ext.nodes.add(x, nodes.spacing(i), nodes.volume(i), nodes.tag(i));
      ext.origin.push_back(i);
    }
  }
  // The periodic images of a tensor grid's columns extend the grid.
  if (nodes.is_tensor_grid()) ext.nodes.mark_tensor_grid();
  return ext;
}

namespace {

// The extension's reach: the largest stencil radius, with room for nearest-node fallbacks.
double periodic_reach(const NodeSet& nodes, WeightEngine& engine) {
  double reach = 0.0;
  for (Index i = 0; i < nodes.size(); ++i)
    reach = std::max(reach, engine.stencil_rule(nodes, i).radius);
  return 1.5 * reach;
}

PeriodicRows rows_of_part(const NodeSet& nodes, const PeriodicExtension& ext, WeightEngine& engine,
                          std::span<const Op> ops, const NodePartition& partition, int part) {
  PeriodicRows out;
  // The extension's first N nodes are the node set itself: the owned rows keep their indices.
  std::vector<Index> owned(partition.order.begin() + partition.offsets[part],
                           partition.order.begin() + partition.offsets[part + 1]);
  const WeightEngine* engines[] = {&engine};
  const DistributedBlock on_ext = block_owning(ext.nodes, engines, owned, nullptr);
  const std::vector<SparseMatrix> rows = owned_row_operators(on_ext, ext.nodes, engine, ops);
  // Fold: each column of the extension's block stands for a node of the set; the nodes that
  // are not owned are the halo, ascending.
  DistributedBlock& b = out.block;
  b.split = true;
  b.global_count = nodes.size();
  b.owned = std::move(owned);
  std::vector<Index> position(static_cast<std::size_t>(nodes.size()), -1);
  for (Index k = 0; k < b.owned_count(); ++k) position[b.owned[k]] = k;
  std::vector<Index> origin(static_cast<std::size_t>(on_ext.column_count()));
  for (Index c = 0; c < on_ext.column_count(); ++c) {
    origin[c] = ext.origin[column_node(on_ext, c)];
    if (position[origin[c]] < 0) b.ghosts.push_back(origin[c]);
  }
  std::sort(b.ghosts.begin(), b.ghosts.end());
  b.ghosts.erase(std::unique(b.ghosts.begin(), b.ghosts.end()), b.ghosts.end());
  for (std::size_t g = 0; g < b.ghosts.size(); ++g) {
    position[b.ghosts[g]] = b.owned_count() + static_cast<Index>(g);
    b.ghost_global.push_back(static_cast<int>(partition.new_index[b.ghosts[g]]));
  }
  std::vector<Index> listed = b.owned;
  listed.insert(listed.end(), b.ghosts.begin(), b.ghosts.end());
  b.local = node_subset(nodes, listed);
  for (const SparseMatrix& m : rows) {
    std::vector<Eigen::Triplet<double>> t;
    for (Index i = 0; i < m.rows(); ++i)
      for (SparseMatrix::InnerIterator it(m, i); it; ++it)
        t.emplace_back(i, position[origin[it.col()]], it.value());
    SparseMatrix& folded = out.ops.emplace_back(m.rows(), b.column_count());
    folded.setFromTriplets(t.begin(), t.end());  // sums a node and its images
  }
  return out;
}

}  // namespace

Operators build_periodic_operators(const NodeSet& nodes, WeightEngine& engine,
                                   std::span<const Op> ops, const PeriodicAxis& pa) {
  // The node set's own rows only, on the extension (the images' rows are not needed, and those
  // at the extension's ends are one-sided): the rows of a one-part split, folded.
  if (ops.empty()) throw RunError("build_periodic_operators: no operator asked for");
  const Index n = nodes.size();
  NodePartition whole;
  whole.order.resize(static_cast<std::size_t>(n));
  std::iota(whole.order.begin(), whole.order.end(), Index{0});
  whole.new_index = whole.order;
  whole.offsets = {0, n};
  PeriodicRows rows = rows_of_part(
      nodes, periodic_extension(nodes, pa, periodic_reach(nodes, engine)), engine, ops, whole, 0);
  Operators::Matrices mats;
  for (std::size_t k = 0; k < ops.size(); ++k)
    mats[static_cast<int>(ops[k])] = std::make_shared<SparseMatrix>(std::move(rows.ops[k]));
  return Operators(nodes, std::move(mats));
}

PeriodicRows distributed_periodic_operators(const ProcessGroup& group, const NodeSet& nodes,
                                            WeightEngine& engine, std::span<const Op> ops,
                                            const PeriodicAxis& pa) {
  PeriodicRows out;
  if (group.size == 1) {
    out.block = make_distributed_block(group, nodes, engine);
    const Operators whole = build_periodic_operators(nodes, engine, ops, pa);
    for (Op op : ops) out.ops.push_back(whole.get(op));
    return out;
  }
  check_process_count(group, nodes);
  // The Morton split refined on the stencil graph (core/parallel/graph_partition), the stencils
  // taken on the periodic extension and folded onto the nodes they stand for.
  const PeriodicExtension ext = periodic_extension(nodes, pa, periodic_reach(nodes, engine));
  const NodePartition initial = partition_nodes(nodes, group.size);
  const std::vector<Index> rows(initial.order.begin() + initial.offsets[group.rank],
                                initial.order.begin() + initial.offsets[group.rank + 1]);
  const Stencils on_ext = nearest_members(
      ext.nodes, build_stencils(ext.nodes, NeighbourSearch(ext.nodes), engine, rows), rows);
  Stencils folded;
  folded.offsets.assign(1, 0);
  std::vector<Index> row;
  for (Index r = 0; r < on_ext.size(); ++r) {
    row.clear();
    for (Index j : on_ext.of(r)) row.push_back(ext.origin[j]);
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    folded.indices.insert(folded.indices.end(), row.begin(), row.end());
    folded.offsets.push_back(static_cast<int>(folded.indices.size()));
  }
  const GraphPartition gp = refine_partition(group.comm, initial, folded, group.size);
  out = rows_of_part(nodes, ext, engine, ops, gp.partition, group.rank);
  out.block.partitioner = gp.partitioner;
  out.block.owned_counts = group.gather(static_cast<long>(out.block.owned_count()));
  out.block.ghost_counts = group.gather(static_cast<long>(out.block.ghosts.size()));
  return out;
}

PeriodicRows periodic_rows_of_part(const NodeSet& nodes, WeightEngine& engine,
                                   std::span<const Op> ops, const PeriodicAxis& pa, int parts,
                                   int part) {
  PeriodicRows out =
      rows_of_part(nodes, periodic_extension(nodes, pa, periodic_reach(nodes, engine)), engine, ops,
                   partition_nodes(nodes, parts), part);
  out.block.partitioner = "morton";
  return out;
}

}  // namespace meshfree
