// Cells over a node set for visualisation: segments between neighbours in 1D, the Delaunay
// triangles in 2D and tetrahedra in 3D (CGAL), so that ParaView's filters that interpolate
// inside cells (Contour, Slice, StreamTracer, PlotOverLine) work on the fields as written,
// without a Delaunay2D/3D filter added by hand. The cells cover the convex hull of the nodes
// (the domain of a box; cells_inside keeps those of any other domain). On a tensor grid the cells
// follow from the indices alone: a grid's rectangles (boxes) have their corners on a circle
// (sphere) that holds no other node, so any split of them is a Delaunay triangulation; the one
// chosen here (each rectangle cut along the diagonal from its lowest corner, each box into the six
// Kuhn tetrahedra along its main diagonal) is one that the pieces of a distributed grid agree
// on without seeing each other's nodes (output/vtk_series_writer closes the seams with it).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "core/nodes/node_set.hpp"

namespace meshfree {

struct NodeCells {
  int points_per_cell = 0;  // 2, 3 or 4; 0: no cells (fewer than dim + 1 nodes in general position)
  std::vector<Index> connectivity;  // points_per_cell node indices per cell
  Index count() const { return points_per_cell ? Index(connectivity.size()) / points_per_cell : 0; }
};

// The Delaunay cells: a tensor grid's own split (below) when the nodes are one in flat order,
// CGAL's Delaunay triangulation otherwise.
NodeCells delaunay_cells(const NodeSet& nodes);

// The cells whose centroid `inside` accepts: the Delaunay cells of a domain that is not convex
// (a body, a hole, a notch) without the ones that span what is not the domain.
NodeCells cells_inside(const NodeCells& cells, const NodeSet& nodes,
                       const std::function<bool(const Eigen::Vector3d&)>& inside);

// The axis sizes {n0, n1, n2} (1 past dim) of a node set that is a tensor grid in flat order:
// node i + n0 (j + n1 k) at the i-th, j-th and k-th coordinates of its axes. nullopt for any
// other node set (not marked a tensor grid, moved nodes, another order).
std::optional<std::array<Index, 3>> flat_grid_size(const NodeSet& nodes);

// The cells of a tensor grid of the given size (dim 2 or 3) whose lowest corners are listed
// (flat indices; corners on the grid's last plane of an axis have no cell), two triangles or
// six tetrahedra each, positively oriented; each corner numbered by number(flat index).
NodeCells tensor_grid_cells(int dim, const std::array<Index, 3>& size,
                            std::span<const Index> lowest,
                            const std::function<Index(Index)>& number);

}  // namespace meshfree
