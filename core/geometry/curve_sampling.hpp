// Points along a curve at a spacing h(x) measured along its arc length: the number of
// intervals is the integral of ds / h rounded (at least min_intervals), and the points are
// where that integral reaches equal shares of it, so the spacing follows h and the curve ends
// on a point. The curve is x(t), t in [0, 1].
#pragma once

#include <functional>
#include <vector>

#include "core/geometry/shapes.hpp"

namespace meshfree {

// The parameters t_0 = 0 < t_1 < ... < t_M = 1 of the points.
std::vector<double> arc_length_parameters(const std::function<Eigen::Vector3d(double)>& curve,
                                          const SpacingField& h, int min_intervals);

}  // namespace meshfree
