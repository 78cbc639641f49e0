// Cells over a node set for visualisation: segments between neighbours in 1D, the Delaunay
// triangles in 2D and tetrahedra in 3D (CGAL), so that ParaView's filters that interpolate
// inside cells (Contour, Slice, StreamTracer, PlotOverLine) work on the fields as written,
// without a Delaunay2D/3D filter added by hand. The cells cover the convex hull of the nodes:
// every domain of the cases is a box, so that is the domain.
#pragma once

#include <vector>

#include "core/node_set.hpp"

namespace meshfree {

struct NodeCells {
  int points_per_cell = 0;          // 2, 3 or 4; 0: no cells (fewer than dim + 1 nodes in general position)
  std::vector<Index> connectivity;  // points_per_cell node indices per cell
  Index count() const { return points_per_cell ? Index(connectivity.size()) / points_per_cell : 0; }
};

NodeCells delaunay_cells(const NodeSet& nodes);

}  // namespace meshfree
