// DelaunayNodes<Dim>: an adaptive node set on a square (Dim 2) or cube (Dim 3), kept as a CGAL
// Delaunay triangulation (SPEC §6.7 beyond 1D; issue: CGAL insertion). Refinement inserts the
// midpoints of triangulation edges, coarsening removes vertices through the triangulation, and
// node volumes are the simplices' barycentric dual volumes. Every node lies on the dyadic lattice
// of the finest level, so a node's level is a property of its position (the coarsest lattice h0 /
// 2^c holding it). Invariants: the initial lattice and the boundary stay (new side nodes are tagged
// with their side); no two nodes coincide; neighbouring desired levels differ by at most one; no
// node is finer than max_levels.
#pragma once

#include <memory>
#include <vector>

#include "adapt/dyadic_line.hpp"
#include "core/nodes/node_set.hpp"

namespace meshfree {

template <int Dim>
class DelaunayNodes {
 public:
  // The n^Dim uniform lattice on [lo, hi]^Dim (level 0).
  DelaunayNodes(int n, double lo, double hi, int max_levels);
  ~DelaunayNodes();
  DelaunayNodes(const DelaunayNodes&) = delete;
  DelaunayNodes& operator=(const DelaunayNodes&) = delete;

  Index size() const;
  double initial_spacing() const { return h0_; }
  double finest_spacing() const;
  int max_levels() const { return max_levels_; }

  // The nodes in a fixed order (by the last coordinate, then the previous ones): V_i = the dual
  // volume (the V_i sum to the box's), dx_i from it (adapt/box_nodes.hpp), every node on the box
  // Dirichlet(0) with its sides and outward normal. Indicators passed to adapt() follow this order.
  NodeSet node_set() const;
  // Lattice level of each node, in node_set() order.
  std::vector<int> levels() const;
  // The neighbours of each node in the triangulation, in node_set() order.
  std::vector<std::vector<Index>> neighbours() const;

  // The triangulation's simplices, each as its ascending node_set() indices, in ascending order.
  std::vector<std::vector<Index>> simplices() const;

  struct Change {
    int inserted = 0, removed = 0;
  };
  // One marking pass (the paper's rule in 2D). A node's desired level is its own level plus one
  // where the indicator exceeds threshold, minus one where it is below threshold *
  // coarsen_fraction, its own level otherwise (with params.direct_levels: the level the
  // indicator asks for, adapt/dyadic_line.hpp); clamped to [0, max_levels] and graded so that
  // neighbours differ by at most one. Vertices finer than every desired level around them are
  // removed; then every edge whose midpoint's level is at most the larger desired level of its
  // ends is split, repeated (new nodes desire their own level) until no edge qualifies.
  Change adapt(const Eigen::Ref<const Eigen::VectorXd>& indicator, const AdaptParams& params);

  // The node positions in finest-lattice units (Dim x N, node_set() order), for checkpoints,
  // and their restoration: the triangulation is a function of the point set (rebuilt in
  // coordinate order after every change), so restoring the points restores it exactly.
  // InputError naming --restart when they are not lattice points of this box.
  Eigen::MatrixXd lattice_points() const;
  void restore(const Eigen::MatrixXd& points);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double lo_, h0_;
  int max_levels_;
};

using DelaunayNodes2d = DelaunayNodes<2>;
using DelaunayNodes3d = DelaunayNodes<3>;

}  // namespace meshfree
