// Operators on a node set that is periodic along one axis (the channel of SPEC §6.4): image
// copies of the nodes within one support radius of either end are added on the other side, the
// stencils and weights are built on the extended set by any engine, and the image columns are
// folded back onto the nodes they copy. The node set itself must not contain both ends: with
// period P, positions lie in [lo, lo + P).
#pragma once

#include <span>

#include "core/operators.hpp"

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
PeriodicExtension periodic_extension(const NodeSet& nodes, const PeriodicAxis& periodic, double reach);

// Operators for nodes (N x N) with periodic coupling across the axis.
Operators build_periodic_operators(const NodeSet& nodes, WeightEngine& engine, std::span<const Op> ops,
                                   const PeriodicAxis& periodic);

}  // namespace meshfree
