// NeighbourSearch: radius and k-nearest queries over a NodeSet through a nanoflann KD-tree that
// reads the node storage directly (SPEC §1). nanoflann stays behind this header. Invariant: the
// index belongs to one NodeSet version; queries on a changed set throw.
#pragma once

#include <memory>
#include <vector>

#include "core/nodes/node_set.hpp"

namespace meshfree {

class NeighbourSearch {
 public:
  explicit NeighbourSearch(const NodeSet& nodes);
  ~NeighbourSearch();
  NeighbourSearch(const NeighbourSearch&) = delete;
  NeighbourSearch& operator=(const NeighbourSearch&) = delete;

  // Indices of all nodes with |x_j - query| <= radius, sorted by distance. Thread-safe.
  std::vector<Index> within(const double* query, double radius) const;
  // The k nearest nodes (k clipped to the set size), sorted by distance. Nodes exactly as far
  // as the k-th are picked by the tree's traversal, so another node set holding the same points
  // may pick others; `tied` (if given) says whether that happened. Thread-safe.
  std::vector<Index> nearest(const double* query, Index k, bool* tied = nullptr) const;

  const NodeSet& nodes() const { return nodes_; }

 private:
  void check_version() const;
  struct Tree;
  const NodeSet& nodes_;
  std::uint64_t version_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace meshfree
