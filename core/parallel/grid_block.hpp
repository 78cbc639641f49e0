// GridSplit and grid blocks: a distributed run's share of a tensor grid
// (core/nodes/node_generators) that each process generates alone, by index range, so that no
// process holds the global coordinates. The processes form a grid of p_0 x p_1 x p_2 boxes (the
// factorisation of P with the smallest cut area; the later axes split first on a tie, so two
// processes on a cube split along z and the new numbering is the node set's own). A box owns the
// nodes whose axis indices lie in its ranges; new indices run box by box, x fastest inside a box. A
// process generates its box widened by a margin, finds its halo there, and checks that every
// stencil it built looked no farther than that margin holds (a row's search reach,
// core/weights/stencils): otherwise the margin doubles. Its block is then the one block_owning
// gives on the whole grid, with the same stencils, halo and local set (node-set indices are the
// whole grid's, tensor_grid's x-fastest numbering), built from (owned + margin) nodes, unless a
// k-nearest search had to pick among equidistant nodes (the pick is the KD-tree's, and the box's
// tree is not the whole grid's): then the caller splits the whole grid instead. Ties that only
// change the halo (in Dirichlet rows, whose operator rows are replaced by their values) are let be.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "core/parallel/distributed_block.hpp"

namespace meshfree {

struct GridSplit {
  std::vector<std::vector<double>> axes;  // the grid's coordinates, one list per axis
  std::array<int, 3> procs{1, 1, 1};      // boxes along each axis
  std::array<std::vector<int>, 3> cuts;   // per axis: procs[a] + 1 index bounds, 0 ... n_a
  std::vector<Index> offsets;  // parts + 1: box p's new indices are [offsets[p], offsets[p + 1])

  int dim() const { return static_cast<int>(axes.size()); }
  int parts() const { return procs[0] * procs[1] * procs[2]; }
  Index total() const;
  int axis_nodes(int a) const { return a < dim() ? static_cast<int>(axes[a].size()) : 1; }
  // Box `part`'s axis index ranges [lo, hi) (parts numbered x fastest).
  void box(int part, std::array<int, 3>& lo, std::array<int, 3>& hi) const;
  Index box_size(int part) const;
  Index flat(const std::array<int, 3>& k) const;  // the node-set index of axis indices k
  Index new_index(const std::array<int, 3>& k) const;
};

// The split of the grid with these axes into `parts` boxes. InputError (naming mpirun -np) when
// parts cannot be factored into boxes of at least one node each.
GridSplit split_grid(std::vector<std::vector<double>> axes, int parts);

// Box `part`'s block for the engines' stencils (no communication; the per-process counts stay
// empty). first_margin: the margin, in nodes, to try first (0: twice the first owned node's
// support radius). `tied` (if given) says whether a row that matters (an owned row that is not
// Dirichlet, or, for GSPH, a ghost's row) had a k-nearest search pick among equidistant nodes:
// the whole grid's KD-tree may pick others, so that row may differ from the whole grid's (and
// from a one-process run's). The nodes carry tensor_grid's tags (every face node Dirichlet).
DistributedBlock grid_block(const GridSplit& split, int part,
                            std::span<const WeightEngine* const> engines, int first_margin = 0,
                            bool* tied = nullptr);

// This process's block of the grid split over the group, with every process's counts;
// partitioner "grid"; none if any process's block has a tied row (the caller then splits the
// whole grid, make_distributed_block, whose stencils are the one-process run's). Collective.
std::optional<DistributedBlock> make_grid_block(const ProcessGroup& group,
                                                std::vector<std::vector<double>> axes,
                                                std::span<const WeightEngine* const> engines);

// True when PETSc's options name a partitioner (-mat_partitioning_type): the run then splits the
// stencil graph of the whole grid (make_distributed_block) instead of generating boxes.
bool graph_partitioner_requested();

}  // namespace meshfree
