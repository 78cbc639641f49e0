#include "core/parallel/distributed_block.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/operators/fields.hpp"
#include "core/parallel/ghosted_fields.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree {

ProcessGroup::ProcessGroup(MPI_Comm c) : comm(c) {
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
}

double ProcessGroup::sum(double local) const {
  if (size == 1) return local;
  double out = 0.0;
  MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_SUM, comm);
  return out;
}

int ProcessGroup::max(int local) const {
  if (size == 1) return local;
  int out = 0;
  MPI_Allreduce(&local, &out, 1, MPI_INT, MPI_MAX, comm);
  return out;
}

void ProcessGroup::sum_in_place(std::vector<double>& v) const {
  if (size == 1 || v.empty()) return;
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm);
}

Index pinned_wall(const FlowPartition& partition, const std::vector<Index>& walls) {
  if (!partition.split()) {
    if (walls.empty()) throw InputError("the flow needs wall nodes (one of them pins p)");
    return walls.front();
  }
  const DistributedBlock& b = *partition.block;
  int mine = -static_cast<int>(b.global_count) - 1;  // minus the smallest owned wall node here
  for (Index i : walls) mine = std::max(mine, -static_cast<int>(b.owned[i]));
  const int pinned = -partition.group->max(mine);
  if (pinned > b.global_count) throw InputError("the flow needs wall nodes (one of them pins p)");
  for (Index i : walls)
    if (b.owned[i] == pinned) return i;
  return -1;
}

double ProcessGroup::max(double local) const {
  if (size == 1) return local;
  double out = 0.0;
  MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MAX, comm);
  return out;
}

std::vector<long> ProcessGroup::gather(long local) const {
  std::vector<long> all(static_cast<std::size_t>(size), local);
  if (size > 1) MPI_Allgather(&local, 1, MPI_LONG, all.data(), 1, MPI_LONG, comm);
  return all;
}

void ProcessGroup::on_root(const std::function<void()>& fn) const {
  if (size == 1) {
    fn();
    return;
  }
  std::string error;
  if (is_root()) {
    try {
      fn();
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "a write of the first process failed";
    }
  }
  int length = static_cast<int>(error.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  if (length == 0) return;
  error.resize(static_cast<std::size_t>(length));
  MPI_Bcast(error.data(), length, MPI_CHAR, 0, comm);
  throw RunError(is_root() ? error : "the first process failed: " + error);
}

namespace {

// Appends node i of `from` to `to` with its spacing, axis spacings, volume and tag.
void copy_node(const NodeSet& from, Index i, NodeSet& to, Eigen::VectorXd& axis) {
  const Index k = to.add(from.point(i), from.spacing(i), from.volume(i), from.tag(i));
  for (int a = 0; a < from.dim(); ++a) axis[a] = from.axis_spacing(i, a);
  to.set_axis_spacings(k, axis);
}

// The members of the stencils that are not in `known` (a node-set-indexed flag), ascending.
std::vector<Index> new_members(const Stencils& stencils, const std::vector<char>& known) {
  std::vector<Index> out;
  for (Index j : stencils.indices)
    if (!known[j]) out.push_back(j);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

void check_process_count(const ProcessGroup& group, const NodeSet& nodes) {
  if (nodes.size() < static_cast<Index>(group.size))
    throw InputError("invalid number of processes " + std::to_string(group.size) +
                     " (mpirun -np) for " + std::to_string(nodes.size()) +
                     " nodes: at most one process a node");
}

Stencils merged_stencils(std::span<const Stencils> each) {
  if (each.empty()) throw RunError("merged_stencils: no stencils");
  if (each.size() == 1) return each.front();
  Stencils out;
  out.version = each.front().version;
  out.offsets.assign(1, 0);
  std::vector<Index> row;
  for (Index r = 0; r < each.front().size(); ++r) {
    row.clear();
    for (const Stencils& st : each) {
      if (st.size() != each.front().size())
        throw RunError("merged_stencils: the stencils differ in rows");
      const auto m = st.of(r);
      row.insert(row.end(), m.begin(), m.end());
    }
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    out.indices.insert(out.indices.end(), row.begin(), row.end());
    out.offsets.push_back(static_cast<int>(out.indices.size()));
  }
  return out;
}

DistributedBlock one_process_block(Index n) {
  DistributedBlock b;
  b.global_count = n;
  b.owned.resize(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) b.owned[i] = i;
  b.owned_counts = {static_cast<long>(n)};
  b.ghost_counts = {0};
  return b;
}

DistributedBlock make_block(const NodeSet& nodes, std::span<const WeightEngine* const> engines,
                            int parts, int part) {
  if (engines.empty()) throw RunError("make_block: no engine");
  if (parts == 1) return one_process_block(nodes.size());
  if (part < 0 || part >= parts)
    throw RunError("make_block: part " + std::to_string(part) + " of " + std::to_string(parts));
  const NodePartition partition = partition_nodes(nodes, parts);
  DistributedBlock b =
      block_owning(nodes, engines,
                   std::vector<Index>(partition.order.begin() + partition.offsets[part],
                                      partition.order.begin() + partition.offsets[part + 1]),
                   &partition.new_index);
  b.partitioner = "morton";
  return b;
}

DistributedBlock block_owning(const NodeSet& nodes, std::span<const WeightEngine* const> engines,
                              std::vector<Index> owned, const std::vector<Index>* new_index,
                              std::vector<RowSearch>* searched) {
  DistributedBlock b;
  b.global_count = nodes.size();
  b.split = true;
  b.owned = std::move(owned);
  // The stencils come from the whole node set: the owned rows' (their members outside the
  // block are the ghosts) and the ghosts' (the nodes their h depends on), for every engine.
  const NeighbourSearch search(nodes);
  std::vector<char> known(static_cast<std::size_t>(nodes.size()), 0);
  for (Index i : b.owned) known[i] = 1;
  std::vector<Stencils> owned_st, ghost_st;
  std::vector<RowSearch> rows_searched;
  auto keep_search =
      [&](std::size_t from) {  // over the engines, row by row: the largest reach, any tie
        if (!searched) return;
        if (searched->size() < from + rows_searched.size())
          searched->resize(from + rows_searched.size());
        for (std::size_t r = 0; r < rows_searched.size(); ++r) {
          RowSearch& s = (*searched)[from + r];
          s.reach = std::max(s.reach, rows_searched[r].reach);
          s.tied = s.tied || rows_searched[r].tied;
        }
      };
  if (searched) searched->clear();
  for (const WeightEngine* e : engines) {
    owned_st.push_back(
        build_stencils(nodes, search, *e, b.owned, searched ? &rows_searched : nullptr));
    keep_search(0);
  }
  for (const Stencils& st : owned_st) {
    const std::vector<Index> more = new_members(st, known);
    for (Index i : more) known[i] = 1;
  }
  // The ghosts in ascending node-set order (the set of all engines' new members).
  {
    std::vector<char> owned_flag(static_cast<std::size_t>(nodes.size()), 0);
    for (Index i : b.owned) owned_flag[i] = 1;
    for (Index i = 0; i < nodes.size(); ++i)
      if (known[i] && !owned_flag[i]) b.ghosts.push_back(i);
  }
  for (const WeightEngine* e : engines) {
    ghost_st.push_back(
        build_stencils(nodes, search, *e, b.ghosts, searched ? &rows_searched : nullptr));
    keep_search(b.owned.size());
  }
  std::vector<Index> outer;
  for (const Stencils& st : ghost_st) {
    const std::vector<Index> more = new_members(st, known);
    for (Index i : more) known[i] = 1;
    outer.insert(outer.end(), more.begin(), more.end());
  }
  std::sort(outer.begin(), outer.end());
  if (new_index) {
    b.ghost_global.reserve(b.ghosts.size());
    for (Index i : b.ghosts) b.ghost_global.push_back(static_cast<int>((*new_index)[i]));
  }

  // The local node set (owned, ghosts, outer) and its stencils in local numbering; the outer
  // nodes' rows hold only themselves and are not active.
  b.local = NodeSet(nodes.dim());
  b.local.reserve(b.column_count() + static_cast<Index>(outer.size()));
  std::vector<Index> local_of(static_cast<std::size_t>(nodes.size()), -1);
  Eigen::VectorXd axis(nodes.dim());
  for (const std::vector<Index>* list : {static_cast<const std::vector<Index>*>(&b.owned),
                                         &std::as_const(b.ghosts), &std::as_const(outer)})
    for (Index i : *list) {
      local_of[i] = b.local.size();
      copy_node(nodes, i, b.local, axis);
    }
  if (nodes.is_tensor_grid()) b.local.mark_tensor_grid();
  for (std::size_t e = 0; e < engines.size(); ++e) {
    Stencils& st = b.local_stencils.emplace_back();
    st.version = b.local.version();
    st.active = b.owned_count();
    st.offsets.assign(1, 0);
    auto append = [&](std::span<const Index> members) {
      const std::size_t from = st.indices.size();
      for (Index j : members) st.indices.push_back(local_of[j]);
      std::sort(st.indices.begin() + static_cast<std::ptrdiff_t>(from), st.indices.end());
      st.offsets.push_back(static_cast<int>(st.indices.size()));
    };
    for (Index r = 0; r < owned_st[e].size(); ++r) append(owned_st[e].of(r));
    for (Index r = 0; r < ghost_st[e].size(); ++r) append(ghost_st[e].of(r));
    for (Index i : outer) append(std::span<const Index>(&i, 1));
  }
  return b;
}

DistributedBlock make_block(const NodeSet& nodes, const WeightEngine& engine, int parts, int part) {
  const WeightEngine* one[] = {&engine};
  return make_block(nodes, one, parts, part);
}

GraphPartition distributed_partition(const ProcessGroup& group, const NodeSet& nodes,
                                     std::span<const WeightEngine* const> engines) {
  if (engines.empty()) throw RunError("distributed_partition: no engine");
  check_process_count(group, nodes);
  const NodePartition initial = partition_nodes(nodes, group.size);
  if (group.size == 1) return {initial, "none"};
  // Each process gives its Morton rows' stencils, all engines' together, thinned to the nearest
  // members (core/parallel/graph_partition).
  const NeighbourSearch search(nodes);
  const std::vector<Index> rows(initial.order.begin() + initial.offsets[group.rank],
                                initial.order.begin() + initial.offsets[group.rank + 1]);
  std::vector<Stencils> each;
  for (const WeightEngine* e : engines) each.push_back(build_stencils(nodes, search, *e, rows));
  return refine_partition(group.comm, initial, nearest_members(nodes, merged_stencils(each), rows),
                          group.size);
}

DistributedBlock make_distributed_block(const ProcessGroup& group, const NodeSet& nodes,
                                        std::span<const WeightEngine* const> engines,
                                        const GraphPartition* split) {
  if (engines.empty()) throw RunError("make_distributed_block: no engine");
  check_process_count(group, nodes);
  DistributedBlock b;
  if (group.size == 1) {
    b = make_block(nodes, engines, 1, 0);
  } else {
    std::optional<GraphPartition> own;
    if (!split) split = &own.emplace(distributed_partition(group, nodes, engines));
    const NodePartition& p = split->partition;
    if (p.parts() != group.size || static_cast<Index>(p.order.size()) != nodes.size())
      throw RunError("make_distributed_block: the split is not of this node set and process count");
    b = block_owning(nodes, engines,
                     std::vector<Index>(p.order.begin() + p.offsets[group.rank],
                                        p.order.begin() + p.offsets[group.rank + 1]),
                     &p.new_index);
    b.partitioner = split->partitioner;
  }
  b.owned_counts = group.gather(b.owned_count());
  b.ghost_counts = group.gather(static_cast<long>(b.ghosts.size()));
  return b;
}

DistributedBlock make_distributed_block(const ProcessGroup& group, const NodeSet& nodes,
                                        const WeightEngine& engine, const GraphPartition* split) {
  const WeightEngine* one[] = {&engine};
  return make_distributed_block(group, nodes, one, split);
}

NodeSet node_subset(const NodeSet& nodes, std::span<const Index> list) {
  NodeSet out(nodes.dim());
  out.reserve(static_cast<Index>(list.size()));
  Eigen::VectorXd axis(nodes.dim());
  for (Index i : list) copy_node(nodes, i, out, axis);
  return out;
}

NodeSet owned_node_set(const DistributedBlock& block, const NodeSet& nodes) {
  if (!block.split) return nodes;
  NodeSet out(nodes.dim());
  out.reserve(block.owned_count());
  Eigen::VectorXd axis(nodes.dim());
  for (Index k = 0; k < block.owned_count(); ++k) copy_node(block.local, k, out, axis);
  return out;
}

std::vector<SparseMatrix> owned_row_operators(const DistributedBlock& block, const NodeSet& nodes,
                                              WeightEngine& engine, std::span<const Op> ops,
                                              int engine_set, const StencilFilter& filter) {
  Operators d;
  if (block.split) {
    if (engine_set < 0 || engine_set >= static_cast<int>(block.local_stencils.size()))
      throw RunError("owned_row_operators: the block has no stencils for engine " +
                     std::to_string(engine_set));
    if (filter) {
      Stencils st = block.local_stencils[engine_set];
      filter(block.local, st);
      d = assemble_operators(block.local, st, engine, ops);
    } else {
      d = assemble_operators(block.local, block.local_stencils[engine_set], engine, ops);
    }
  } else if (filter) {
    Stencils st = build_stencils(nodes, NeighbourSearch(nodes), engine);
    filter(nodes, st);
    d = assemble_operators(nodes, st, engine, ops);
  } else {
    d = build_operators(nodes, engine, ops);
  }
  std::vector<SparseMatrix> out;
  const Index rows = block.owned_count(), cols = block.column_count();
  for (Op op : ops) {
    const SparseMatrix& m = d[op];
    if (!block.split) {
      out.push_back(m);
      continue;
    }
    // Rows 0..rows-1 of the local CSR; their columns stay within owned + ghosts.
    SparseMatrix top(rows, cols);
    const int nnz = m.outerIndexPtr()[rows];
    top.resizeNonZeros(nnz);
    std::copy(m.outerIndexPtr(), m.outerIndexPtr() + rows + 1, top.outerIndexPtr());
    std::copy(m.innerIndexPtr(), m.innerIndexPtr() + nnz, top.innerIndexPtr());
    std::copy(m.valuePtr(), m.valuePtr() + nnz, top.valuePtr());
    for (int k = 0; k < nnz; ++k)
      if (top.innerIndexPtr()[k] >= cols)
        throw RunError(
            "owned_row_operators: an owned row's stencil reaches beyond the halo (column " +
            std::to_string(top.innerIndexPtr()[k]) + " of " + std::to_string(cols) + ")");
    out.push_back(std::move(top));
  }
  return out;
}

double distributed_spectral_radius(const ProcessGroup& group, const DistributedBlock& block,
                                   const SparseMatrix& a, int iterations) {
  const Index n = block.owned_count();
  if (a.rows() != n || a.cols() != block.column_count())
    throw RunError(
        "distributed_spectral_radius: the operator is not owned rows x (owned + ghosts)");
  GhostedFields x(group, block, 1);
  return distributed_spectral_radius(
      group, block,
      [&](const Fields& in, Fields& out) {
        x.assign(in);
        apply_interleaved(a, x.data(), out.data(), 1);
      },
      iterations);
}

double distributed_spectral_radius(const ProcessGroup& group, const DistributedBlock& block,
                                   const std::function<void(const Fields& x, Fields& y)>& a,
                                   int iterations, int columns) {
  const Index n = block.owned_count();
  Fields y(n, columns), owned(n, columns);
  for (Index i = 0; i < n; ++i)
    for (int c = 0; c < columns; ++c)  // not an eigenvector
      owned(i, c) = 1.0 + 0.5 * std::sin(1.7 * block.owned[i] + 0.3 + 1.1 * c);
  auto norm = [&](const Fields& f) { return std::sqrt(group.sum(f.squaredNorm())); };
  owned /= norm(owned);
  double best = 0.0;
  for (int it = 0; it < iterations; ++it) {
    throw_if_interrupted("the step limit's power iteration", -1, 0.0);
    a(owned, y);
    const double r = norm(y);
    if (r == 0.0) return 0.0;
    // A complex pair makes single-step ratios oscillate below |lambda|: keep the largest seen
    // over the last half of the iterations.
    if (it >= iterations / 2) best = std::max(best, r);
    owned = y / r;
  }
  return best;
}

}  // namespace meshfree
