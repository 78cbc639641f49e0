// Node-set generators: uniform and tensor-product grids on boxes, with the SPEC §1 volumes
// (product over the axes of the half-distances to both neighbours; the one-sided gap at the
// ends, so V = dx^d on a uniform grid) and boundary tags carrying the
// sides and outward normals. Invariant: nodes on the box faces are tagged Dirichlet(0); drivers
// re-tag them with their own conditions.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/nodes/node_set.hpp"

namespace meshfree {

// n equally spaced coordinates from lo to hi inclusive (n >= 2).
std::vector<double> uniform_axis(double lo, double hi, int n);

// Tensor product of strictly increasing axis coordinate lists (one per dimension). Node order
// is x fastest. dx_i is the largest local axis step, V_i the product of the axis cell widths.
NodeSet tensor_grid(const std::vector<std::vector<double>>& axes);
// The nodes of the same tensor grid whose axis indices lie in [lo[a], hi[a]) (a box of index
// ranges; entries past dim are ignored), x fastest: each node exactly as tensor_grid makes it
// (coordinates, spacings, volume, tag), so a distributed run generates its part alone.
NodeSet tensor_grid_box(const std::vector<std::vector<double>>& axes, const std::array<int, 3>& lo,
                        const std::array<int, 3>& hi);

// n^dim uniform nodes on [lo, hi]^dim.
NodeSet uniform_grid(int dim, int n, double lo = 0.0, double hi = 1.0);

// Moves every interior node by a uniform random offset of at most amplitude * dx_i per axis
// (boundary nodes stay on their faces). Deterministic for a given seed.
void perturb_interior(NodeSet& nodes, double amplitude, std::uint64_t seed);

}  // namespace meshfree
