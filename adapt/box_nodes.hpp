// A 2D node set on the square [lo, hi]^2 from points and their dual areas (the node volumes of
// the Delaunay-based layouts): nodes on the sides are Dirichlet(0) with their sides and outward
// normal, dx_i = sqrt(area_i times the fraction of the full angle the square occupies there:
// 1 inside, 2 on a side, 4 at a corner). Invariant: sum of the volumes = the areas' sum.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/node_set.hpp"

namespace meshfree {

// side_tolerance: distance from a side within which a point counts as on it (0: exact).
NodeSet box_node_set(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& areas, double lo,
                     double hi, double side_tolerance = 0.0);

}  // namespace meshfree
