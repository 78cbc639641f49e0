// DyadicLine: an adaptive 1D node layout on [a, b] whose nodes sit on the dyadic grid of the
// finest level (SPEC §6.7): refining an interval inserts its midpoint (the 1D insertion rule),
// coarsening removes a midpoint whose two half-intervals are both marked smooth. Invariants:
// both end nodes stay; no two nodes coincide; neighbouring intervals differ by at most a factor
// 2; no interval is finer than level max_levels or coarser than the initial spacing.
#pragma once

#include <string>
#include <vector>

#include "core/nodes/node_set.hpp"

namespace meshfree {

struct AdaptParams {
  double threshold = 20.0;         // refine where the indicator exceeds this (paper: 20)
  double coarsen_fraction = 0.25;  // coarsen where it is below threshold * this (hysteresis)
  int max_levels = 6;              // halvings of the initial spacing at most
  // false (the paper's rule): a node's desired level is its own plus or minus one. true (for
  // the scaled indicator, |d2u| (dx/dx0)^2, in 2D/3D): the level the indicator asks for
  // directly, own + ceil(log4(value / threshold)) above the threshold and own +
  // floor(log4(value / (threshold * coarsen_fraction))) below its coarsening bound, since each
  // halving divides the scaled indicator by four (the +-1 rule made it flap).
  bool direct_levels = false;
  // 0, or the most nodes a pass may leave (the memory bound of the run): a pass that would
  // refine beyond it stops with a RunError before it inserts.
  long max_nodes = 0;
  std::string max_nodes_reason;  // what the bound is, for the message
  void validate() const;
};

class DyadicLine {
 public:
  DyadicLine(double a, double b, int initial_nodes, int max_levels);

  std::vector<double> positions() const;
  Index size() const { return static_cast<Index>(k_.size()); }
  double finest_spacing() const { return unit_; }
  double initial_spacing() const { return unit_ * coarse_; }
  // Refinement level of the interval [node i, node i+1]: 0 initial, 1 halved once, ...
  int level(Index i) const;

  struct Change {
    int inserted = 0, removed = 0;
  };
  // One marking pass with the indicator at the current nodes: refine intervals with an end
  // above threshold, coarsen midpoints where the node and both neighbours are below
  // threshold * coarsen_fraction, then restore the 2:1 grading.
  Change adapt(const Eigen::Ref<const Eigen::VectorXd>& indicator, const AdaptParams& params);

  // The node positions in finest-lattice units (for checkpoints), and their restoration:
  // InputError naming --restart unless they are a layout of this line (same ends, increasing,
  // on the lattice of the initial spacing's halvings, graded).
  const std::vector<long long>& lattice() const { return k_; }
  void set_lattice(std::vector<long long> k);

 private:
  bool graded() const;
  double a_, unit_;
  long long coarse_;  // initial spacing in finest units
  int max_levels_;
  std::vector<long long> k_;  // node positions in finest units, increasing
};

// A 1D node set with the DyadicLine's positions, Dirichlet(0) tags at both ends.
NodeSet line_node_set(const DyadicLine& line);

}  // namespace meshfree
