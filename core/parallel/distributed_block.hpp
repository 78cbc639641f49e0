// DistributedBlock: one process's share of a node set in a distributed run. The
// nodes are split into one contiguous block of new indices per process: the Morton curve's
// split (core/parallel/node_partition) refined by PETSc's MatPartitioning (PT-Scotch) on the
// stencil graph (core/parallel/graph_partition); this process owns one block, reads the values of
// its halo (the nodes outside it that its rows' stencils hold, the "ghosts") and builds its weights
// on a local node set: the owned nodes, the ghosts and the ghosts' own stencil members (GSPH's h of
// a ghost follows the ghost's stencil), with the stencils the whole node set gives them (a search
// on the local set would cut off the stencils at its edge). Its operators are the owned rows only,
// with columns numbered owned first, then ghosts, so a product needs the owned values and the
// ghosts' (PETSc's ghosted vectors, core/parallel/ghosted_fields, bring the latter). On one process
// there is no split: the local set is the node set itself, in its own order, and every result is
// the serial one. A case whose rows use more than one engine (heat: the Laplacian's and the Neumann
// rows' gradient) gives them all: the halo covers every engine's stencils, and each engine has its
// own local stencils. Here the global coordinates are on every process (they decide the split
// and the halos): 40 bytes a node, so up to about 10^7 nodes a process; a grid's processes can
// generate their parts alone instead (core/parallel/grid_block).
#pragma once

#include <mpi.h>

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/operators/fields.hpp"
#include "core/operators/operators.hpp"
#include "core/parallel/graph_partition.hpp"
#include "core/parallel/node_partition.hpp"
#include "core/weights/stencils.hpp"
#include "core/weights/weight_engine.hpp"

namespace meshfree {

// The processes of comm, and sums and maxima over them.
struct ProcessGroup {
  MPI_Comm comm = MPI_COMM_SELF;
  int rank = 0, size = 1;
  explicit ProcessGroup(MPI_Comm c);
  bool is_root() const { return rank == 0; }
  double sum(double local) const;
  int max(int local) const;
  double max(double local) const;
  // Element-wise sums of v over the processes, in place, on every process.
  void sum_in_place(std::vector<double>& v) const;
  // Every process's value, on every process.
  std::vector<long> gather(long local) const;
  // Runs fn on the first process only (a file the run writes once); an exception there is
  // thrown on every process, as a RunError with its message, so that no process waits for one
  // that stopped. Collective. On one process: fn itself, its exceptions unchanged.
  void on_root(const std::function<void()>& fn) const;
};

struct DistributedBlock {
  std::vector<Index> owned;       // node-set indices of the owned nodes, in new-index order
  std::vector<Index> ghosts;      // node-set indices of the halo the owned rows read
  std::vector<int> ghost_global;  // the ghosts' new (global) indices, for PETSc
  Index global_count = 0;         // nodes over all processes
  std::vector<long> owned_counts, ghost_counts;  // per process
  // owned, then ghosts, then the ghosts' other stencil members; empty on one process (the
  // node set itself is the local set then).
  NodeSet local{1};
  // The local set's stencils, one set per engine, the whole node set's mapped to local
  // numbering (the owned rows active, the outer halo's rows only themselves); empty on one
  // process.
  std::vector<Stencils> local_stencils;
  bool split = false;  // more than one process
  // How the split was made: PETSc's MatPartitioning type on the stencil graph ("ptscotch"),
  // "morton" where that left a part empty or for make_block's, "grid" for the generated boxes
  // of a grid (core/parallel/grid_block), "none" on one process.
  std::string partitioner = "none";

  Index owned_count() const { return static_cast<Index>(owned.size()); }
  Index column_count() const { return owned_count() + static_cast<Index>(ghosts.size()); }
};

// The block of one process that owns n rows in their order, without a halo.
DistributedBlock one_process_block(Index n);
// Part `part` of the node set's Morton split in `parts` for the engines' stencils (no
// communication; the per-process counts stay empty).
DistributedBlock make_block(const NodeSet& nodes, std::span<const WeightEngine* const> engines,
                            int parts, int part);
DistributedBlock make_block(const NodeSet& nodes, const WeightEngine& engine, int parts, int part);
// The block that owns the listed nodes (in that order) of the node set, split: its halo, local
// set and stencils as make_block's; the ghosts' global indices from new_index (node set index
// -> new index), or none when it is null (a block whose columns the caller renumbers, e.g. on
// a periodic extension, core/parallel/periodic_operators). With `searched`: how each owned, then
// each ghost row was searched (build_stencils'), the largest reach and any tie over the engines.
DistributedBlock block_owning(const NodeSet& nodes, std::span<const WeightEngine* const> engines,
                              std::vector<Index> owned, const std::vector<Index>* new_index,
                              std::vector<RowSearch>* searched = nullptr);
// InputError unless every process can own a node (an empty block has nothing to split and
// nothing to solve).
void check_process_count(const ProcessGroup& group, const NodeSet& nodes);
// The union of several stencil sets of the same rows, row by row (members ascending).
Stencils merged_stencils(std::span<const Stencils> each);
// The split of a distributed run: the Morton split refined by MatPartitioning on the graph of
// the engines' stencils (core/parallel/graph_partition); the Morton split itself, unrefined, on one
// process. Collective.
GraphPartition distributed_partition(const ProcessGroup& group, const NodeSet& nodes,
                                     std::span<const WeightEngine* const> engines);
// This process's block, with every process's owned and ghost counts: of the given split (e.g.
// one split shared by several engines' blocks, so that they own the same rows), or of
// distributed_partition(group, nodes, engines). Collective.
DistributedBlock make_distributed_block(const ProcessGroup& group, const NodeSet& nodes,
                                        std::span<const WeightEngine* const> engines,
                                        const GraphPartition* split = nullptr);
DistributedBlock make_distributed_block(const ProcessGroup& group, const NodeSet& nodes,
                                        const WeightEngine& engine,
                                        const GraphPartition* split = nullptr);

// The processes and this process's block of a distributed solver (empty: one process, all rows).
// An empty one is one process owning every row.
struct FlowPartition {
  const ProcessGroup* group = nullptr;
  const DistributedBlock* block = nullptr;
  bool split() const { return block != nullptr && block->split; }
  // The rows' products read values of other processes' rows (fetched through ghosted vectors).
  bool has_halo() const { return block != nullptr && !block->ghosts.empty(); }
  double max(double local) const { return group ? group->max(local) : local; }  // collective
};

// The wall row that pins the pressure: walls.front() on one process (walls: rows); split, the
// owned wall row of smallest node-set index over all processes (walls.front() of a wall list
// in node-set order), or -1 on the other processes. InputError if there is no wall at all.
// Collective when split.
Index pinned_wall(const FlowPartition& partition, const std::vector<Index>& walls);

// A change of stencils applied row by row before the weights (it may only drop members), in
// the numbering of the node set it is given: the whole set's on one process, the local set's
// otherwise (e.g. decouple_neumann_members of core/boundary/boundary_conditions).
using StencilFilter = std::function<void(const NodeSet& nodes, Stencils& stencils)>;

// The listed nodes of a node set, in that order, with their spacings and tags.
NodeSet node_subset(const NodeSet& nodes, std::span<const Index> list);

// The owned nodes alone, in owned-row order (a VTK piece): the node set itself on one process.
NodeSet owned_node_set(const DistributedBlock& block, const NodeSet& nodes);

// The requested operators' owned rows (block.owned_count() x block.column_count(), columns as
// above), built on the local node set (the whole node set on one process) with the stencils of
// engine number `engine_set` of the block's list, changed by the filter if one is given.
std::vector<SparseMatrix> owned_row_operators(const DistributedBlock& block, const NodeSet& nodes,
                                              WeightEngine& engine, std::span<const Op> ops,
                                              int engine_set = 0, const StencilFilter& filter = {});

// Node-set index of column c of an owned-row operator (owned nodes, then ghosts).
inline Index column_node(const DistributedBlock& block, Index c) {
  return c < block.owned_count() ? block.owned[c] : block.ghosts[c - block.owned_count()];
}

// Largest |eigenvalue| of the distributed operator (owned rows, columns owned then ghosts) by
// the power iteration of spectral_radius_estimate, with the start vector of the node set's
// numbering: the same estimate on any number of processes (to rounding).
double distributed_spectral_radius(const ProcessGroup& group, const DistributedBlock& block,
                                   const SparseMatrix& a, int iterations = 80);
// The same for an operator given as y = A x on the owned rows (A does its own halo exchange),
// x and y with `columns` columns (an operator on a vector field).
double distributed_spectral_radius(const ProcessGroup& group, const DistributedBlock& block,
                                   const std::function<void(const Fields& x, Fields& y)>& a,
                                   int iterations = 80, int columns = 1);

}  // namespace meshfree
