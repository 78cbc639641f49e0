// The node layouts a 2D case on the unit square can run on: the tensor grid (uniform or
// the Chebyshev-like grid of paper eq 12, adapt/graded_layouts) or scattered nodes from the
// spacing-function layout (adapt/spacing_layout) with the same local density: h(x, y) the
// smaller of the two axis steps the grid would have at (x, y), from the continuous eq-12 map
// x(xi) = (1 - sqrt(2) cos(pi/4 + xi pi/2)) / 2 (its step is x'(xi) / (n - 1)).
#pragma once

#include <string>

#include "adapt/graded_layouts.hpp"

namespace meshfree {

enum class NodeLayout { Grid, Scattered };

// "grid" | "scattered"; throws InputError naming --layout otherwise.
NodeLayout node_layout_from_name(const std::string& name);
std::string node_layout_name(NodeLayout layout);

// The grid step along one axis at coordinate x in [0, 1] for n nodes per side.
double axis_step(Grading g, int n, double x);

// The nodes of the layout on [0, 1]^2 (n per side for the grid; about as dense when scattered).
NodeSet layout_nodes(NodeLayout layout, Grading g, int n);

}  // namespace meshfree
