// DomainNodes: an adaptive node set on a domain a user describes (core/geometry/domain), kept as
// a CGAL Delaunay triangulation (2D). The generated nodes (core/nodes/poisson_fill) are level 0
// and stay. Refinement inserts at the midpoints of triangulation edges between nodes that ask
// for a finer level: the midpoint of two nodes of one boundary part that lies along that part
// (its nearest point on the part within a quarter of the edge) becomes a boundary node at that
// nearest point, with the part's exact normal and name; any other midpoint becomes an interior
// node when it is inside the domain and no node is nearer than half the new spacing.
// Coarsening removes inserted nodes, never generated ones, so that coarsening all the way
// returns the generated set. Invariants: every node is in the domain or on its boundary; a
// boundary node carries its part and the exact outward normal; levels are in [0, max_levels]
// and neighbours' desired levels differ by at most one.
#pragma once

#include <memory>
#include <vector>

#include "core/geometry/domain.hpp"
#include "core/nodes/node_set.hpp"

namespace meshfree {

class DomainNodes {
 public:
  // generated: the domain's node set (boundary nodes first, tagged with their parts).
  DomainNodes(std::shared_ptr<const Domain> domain, const NodeSet& generated, int max_levels);
  ~DomainNodes();
  DomainNodes(const DomainNodes&) = delete;
  DomainNodes& operator=(const DomainNodes&) = delete;

  Index size() const;
  // The nodes: the generated ones in their order, then the inserted ones in insertion order;
  // spacing h (an inserted node: half the mean of its edge's ends'), volume h^2, the generated
  // tags, inserted boundary nodes Dirichlet like the generated ones.
  NodeSet node_set() const;
  std::vector<int> levels() const;  // node_set() order

  struct Change {
    int inserted = 0, removed = 0;
  };
  // One marking pass: a node asks for its level plus one where indicator (node_set() order)
  // exceeds refine_above, minus one where it is below coarsen_below, its own level otherwise;
  // clamped to [0, max_levels] and graded so that neighbours differ by at most one. Inserted
  // nodes finer than they ask for are removed; then every edge whose ends ask for more than the
  // finer end's level gets its midpoint (as above).
  Change adapt(const Eigen::Ref<const Eigen::VectorXd>& indicator, double refine_above,
               double coarsen_below);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace meshfree
