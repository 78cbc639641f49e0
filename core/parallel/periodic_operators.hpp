// Operators on a node set that is periodic along one axis (the channel of SPEC §6.4): image
// copies of the nodes within one support radius of either end are added on the other side, the
// stencils and weights are built on the extended set by any engine, and the image columns are
// folded back onto the nodes they copy. The node set itself must not contain both ends: with
// period P, positions lie in [lo, lo + P). Distributed: a process builds its owned
// rows on the extension (its owned nodes, their members with the images among them, and the
// members' members) and folds the image columns onto the nodes they copy, which then make
// the halo.
#pragma once

#include <span>

#include "core/operators/operators.hpp"
#include "core/parallel/distributed_block.hpp"

namespace meshfree {

struct PeriodicAxis {
  int axis = 0;
  double lo = 0.0;
  double period = 1.0;
};

// The extended node set: the nodes, then their images (image k copies origin[k - N]).
struct PeriodicExtension {
  NodeSet nodes{1};
  std::vector<Index> origin;  // for every node of the extended set, the node it stands for
};
PeriodicExtension periodic_extension(const NodeSet& nodes, const PeriodicAxis& periodic,
                                     double reach);

// Operators for nodes (N x N) with periodic coupling across the axis: the node set's own rows
// built on the periodic extension (the images' rows are not built), columns folded onto the
// nodes they stand for. ops must not be empty.
Operators build_periodic_operators(const NodeSet& nodes, WeightEngine& engine,
                                   std::span<const Op> ops, const PeriodicAxis& periodic);

// This process's block of the periodic node set (the halo: the nodes the folded rows read;
// local: the owned nodes, then the ghosts, no further members) and the ops' owned rows in its
// columns. Split by PT-Scotch on the stencil graph of the periodic extension, folded onto the
// nodes (core/parallel/graph_partition). On one process: the whole set's block and
// build_periodic_operators' matrices. Collective.
struct PeriodicRows {
  DistributedBlock block;
  std::vector<SparseMatrix> ops;
};
PeriodicRows distributed_periodic_operators(const ProcessGroup& group, const NodeSet& nodes,
                                            WeightEngine& engine, std::span<const Op> ops,
                                            const PeriodicAxis& periodic);
// Part `part` of the set's Morton split in parts > 1 (no communication; the per-process counts
// stay empty).
PeriodicRows periodic_rows_of_part(const NodeSet& nodes, WeightEngine& engine,
                                   std::span<const Op> ops, const PeriodicAxis& periodic, int parts,
                                   int part);

}  // namespace meshfree
