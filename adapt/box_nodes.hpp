// A node set on the box [lo, hi]^dim (dim 2 or 3) from points and their dual volumes (the node
// volumes of the Delaunay-based layouts): nodes on the box are Dirichlet(0) with their sides and
// outward normal, dx_i = (V_i times 2^(number of sides the node is on))^(1/dim), the volume the
// node would have with the box continued past it. Invariant: sum of the volumes = the inputs' sum.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/nodes/node_set.hpp"

namespace meshfree {

// side_tolerance: distance from a side within which a point counts as on it (0: exact).
// points: dim x N, one node per column.
NodeSet box_node_set(const Eigen::Ref<const Eigen::MatrixXd>& points,
                     const std::vector<double>& volumes, double lo, double hi,
                     double side_tolerance = 0.0);

}  // namespace meshfree
