// The quality of a node set on a domain, in the measures the node-generation papers report
// (Slak & Kosec 2019, van der Sande & Fornberg 2021): the separation of each node from its
// nearest neighbour in units of the smaller of their spacings (what a fill at zeta h(x) keeps
// above zeta where h varies: each node is at least zeta h of its own from the ones before), and the
// largest empty ball — the largest circumscribed circle (sphere) of the nodes' Delaunay
// triangulation whose centre lies inside the domain, in units of h at its centre. A Poisson-disk
// fill at zeta h has separation >= zeta and empty balls below about h; a hole in the fill shows as
// an empty ball well above 1.
#pragma once

#include "core/geometry/domain.hpp"
#include "core/nodes/node_set.hpp"

namespace meshfree {

struct NodeQuality {
  Index nodes = 0, boundary_nodes = 0;
  double min_separation = 0.0;           // min over nodes of |x_i - x_j| / min(h_i, h_j), j nearest
  double min_interior_separation = 0.0;  // the same over the interior nodes
  double mean_separation = 0.0;          // the mean of the same
  double largest_empty_ball = 0.0;       // max circumradius / h(centre), centre in the domain
  Eigen::Vector3d empty_ball_centre = Eigen::Vector3d::Zero();
};

// The measures of `nodes` (boundary nodes: kind other than Interior) on `domain` with spacing h.
NodeQuality measure_quality(const NodeSet& nodes, const Domain& domain, const SpacingField& h);

}  // namespace meshfree
