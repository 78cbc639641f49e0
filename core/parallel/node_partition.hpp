// The split of a node set into P parts for distributed runs: nodes ordered along a
// Morton (Z-order) space-filling curve of their coordinates, cut into P contiguous blocks of
// near-equal size, so that each process owns one contiguous block of the renumbered set and
// its stencils reach few nodes of other blocks. The halo of a block is every node outside it
// that a stencil of one of its rows holds: what the block's rows need besides its own values
// (the rows' weights are computed on the owned nodes plus the halo). Invariant: every node is
// owned by exactly one block, and order and new_index are inverse permutations.
#pragma once

#include <vector>

#include "core/nodes/node_set.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree {

struct NodePartition {
  std::vector<Index> order;      // new index -> the node's index in the node set
  std::vector<Index> new_index;  // node set index -> new index
  std::vector<Index>
      offsets;  // parts + 1 entries: part p owns new indices [offsets[p], offsets[p + 1])

  int parts() const { return static_cast<int>(offsets.size()) - 1; }
  Index owned(int part) const { return offsets[part + 1] - offsets[part]; }
  int owner(Index new_idx) const;  // the part that owns a new index
};

// InputError unless parts is in 1..n (a part without nodes owns nothing to compute).
void require_part_count(int parts, Index n);
// The Morton split; parts in 1..size.
NodePartition partition_nodes(const NodeSet& nodes, int parts);
// The nodes in the given order (a permutation of the node set's indices) cut into `parts`
// contiguous blocks of near-equal size.
NodePartition partition_nodes_in_order(std::vector<Index> order, int parts);

// The halo of part p: the node-set indices, ascending, of the nodes outside p that the
// stencils of p's nodes hold (stencils in the node set's numbering).
std::vector<Index> halo_nodes(const NodePartition& partition, const Stencils& stencils, int part);

}  // namespace meshfree
