// DelaunayNodes2d: an adaptive 2D node set on a square, kept as a CGAL Delaunay triangulation
// (SPEC §6.7 in 2D; issue: CGAL insertion). Refinement inserts the midpoints of triangulation
// edges, coarsening removes vertices through the triangulation, and node volumes are the
// triangles' barycentric dual areas. Every node lies on the dyadic lattice of the finest level,
// so a node's level is a property of its position (the coarsest lattice h0 / 2^c holding it).
// Invariants: the initial lattice and the boundary stay (new side nodes are tagged with their
// side); no two nodes coincide; neighbouring desired levels differ by at most one; no node is
// finer than max_levels.
#pragma once

#include <memory>
#include <vector>

#include "adapt/dyadic_line.hpp"
#include "core/node_set.hpp"

namespace meshfree {

class DelaunayNodes2d {
 public:
  // The n x n uniform lattice on [lo, hi]^2 (level 0).
  DelaunayNodes2d(int n, double lo, double hi, int max_levels);
  ~DelaunayNodes2d();
  DelaunayNodes2d(const DelaunayNodes2d&) = delete;
  DelaunayNodes2d& operator=(const DelaunayNodes2d&) = delete;

  Index size() const;
  double initial_spacing() const { return h0_; }
  double finest_spacing() const;
  int max_levels() const { return max_levels_; }

  // The nodes in a fixed order (by y, then x): dx_i = sqrt of the dual area scaled by the
  // fraction of the full angle the domain occupies at the node (1 inside, 2 on a side, 4 at a
  // corner), V_i = the dual area (the V_i sum to the square's area), every box-side node
  // Dirichlet(0) with its sides and outward normal. Indicators passed to adapt() follow this order.
  NodeSet node_set() const;
  // Lattice level of each node, in node_set() order.
  std::vector<int> levels() const;
  // The neighbours of each node in the triangulation, in node_set() order.
  std::vector<std::vector<Index>> neighbours() const;

  struct Change {
    int inserted = 0, removed = 0;
  };
  // One marking pass (the paper's rule in 2D). A node's desired level is its own level plus one
  // where the indicator exceeds threshold, minus one where it is below threshold *
  // coarsen_fraction, its own level otherwise; clamped to [0, max_levels] and graded so that
  // neighbours differ by at most one. Vertices finer than every desired level around them are
  // removed; then every edge whose midpoint's level is at most the larger desired level of its
  // ends is split, repeated (new nodes desire their own level) until no edge qualifies.
  Change adapt(const Eigen::Ref<const Eigen::VectorXd>& indicator, const AdaptParams& params);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double lo_, h0_;
  int max_levels_;
};

}  // namespace meshfree
