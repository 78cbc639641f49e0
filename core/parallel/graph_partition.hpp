// The node partition of a distributed run: the Morton split of core/parallel/node_partition
// refined by PETSc's MatPartitioning on the stencil graph (node i and j adjacent when either's
// stencil holds the other; nearest_members below thins it), PT-Scotch by default. Each process
// gives the stencils of its Morton block's rows; the graph is symmetrised by PETSc (A + Aᵀ) and
// partitioned in `parts` parts; each part's nodes keep their Morton order, so every part is one
// contiguous block of new indices, as NodePartition requires. The partitioner is PETSc's
// -mat_partitioning_type (ptscotch, parmetis, ... as this PETSc has them; `current` keeps the
// Morton split). A part the partitioner leaves empty falls back to the Morton split. Collective
// over comm.
#pragma once

#include <mpi.h>

#include <span>
#include <string>

#include "core/nodes/node_set.hpp"
#include "core/parallel/node_partition.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree {

struct GraphPartition {
  NodePartition partition;
  std::string partitioner;  // PETSc's type name ("ptscotch", "current"), or "morton" on fallback
};

// initial: the Morton split with one part per process of comm; rows: the stencils of this
// process's part of it (row r is node initial.order[initial.offsets[rank] + r]; members in the
// node set's numbering). parts: the number of parts wanted (the process count in a run; more
// on one process for a study of the cut).
GraphPartition refine_partition(MPI_Comm comm, const NodePartition& initial, const Stencils& rows,
                                int parts);

// The graph the split is made on: each row's 3^dim nearest stencil members (itself included;
// ties by index), a quarter of a 3D RBF-FD stencil. Its split cuts the full stencils nearly as
// well (a split of a geometric graph is a surface either way: on 61^3 with RBF-FD stencils, 2 to
// 512 parts, the full cut within 2-6 % of the full graph's split, benchmarks/bench_partition)
// in a tenth of the time at 2 parts (0.7 s against 8.2 s) and a quarter of the memory.
Stencils nearest_members(const NodeSet& nodes, const Stencils& stencils,
                         std::span<const Index> rows);

// Stencil entries (i, j) whose two nodes are in different parts: the graph's cut, counted once
// per direction in which a stencil holds the other node.
long cut_entries(const NodePartition& partition, const Stencils& stencils);

}  // namespace meshfree
