// Scattered nodes on the square [lo, hi]^2 with a prescribed local spacing h(x, y) (the
// general graded layout). Interior nodes come from an advancing-front sweep of potential node
// positions in the manner of Fornberg & Flyer (2015, "Fast generation of 2-D node distributions
// for mesh-free PDE discretizations"): the lowest potential position becomes a node, the
// positions within h of it are replaced by five on its circle of radius h. Side nodes are spaced
// by h along each side (equal steps of the integral of 1/h, corners included); interior nodes
// closer than h/2 to a side are dropped. Volumes are the Delaunay dual areas (CGAL).
// Invariant: deterministic; no two nodes closer than about h/2.
#pragma once

#include <functional>

#include "core/nodes/node_set.hpp"

namespace meshfree {

using SpacingFunction = std::function<double(double x, double y)>;

// h must be positive and at least (hi - lo) / 2000 everywhere on the square.
NodeSet spacing_function_layout(const SpacingFunction& h, double lo = 0.0, double hi = 1.0);

}  // namespace meshfree
