// Graded node layouts (SPEC §6.8, paper eq 12): the Chebyshev-like axis
// x_i = (1 - sqrt(2) cos(pi/4 + (i-1) pi / (2(n-1)))) / 2, i = 1..n, mapped to [lo, hi], and
// its tensor grid. The spacing is finest at the ends (ratio sqrt(2) between centre and end).
// Invariant: the axis is strictly increasing, symmetric about the centre, with exact end points.
#pragma once

#include <string>
#include <vector>

#include "core/nodes/node_set.hpp"

namespace meshfree {

enum class Grading { Uniform, Chebyshev };

// "uniform" | "chebyshev"; throws InputError naming the option otherwise.
Grading grading_from_name(const std::string& name, const std::string& option = "--grading");
std::string grading_name(Grading g);

// n coordinates on [lo, hi] (n >= 2) with the grading.
std::vector<double> graded_axis(Grading g, int n, double lo = 0.0, double hi = 1.0);

// n^dim nodes on [lo, hi]^dim, the same graded axis in every direction.
NodeSet graded_grid(Grading g, int dim, int n, double lo = 0.0, double hi = 1.0);

}  // namespace meshfree
