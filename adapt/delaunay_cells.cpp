#include "adapt/delaunay_cells.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <numeric>
#include <utility>

namespace meshfree {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

NodeCells line_cells(const NodeSet& nodes) {
  std::vector<Index> order(static_cast<std::size_t>(nodes.size()));
  std::iota(order.begin(), order.end(), Index(0));
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return nodes.coord(a, 0) < nodes.coord(b, 0); });
  NodeCells c;
  if (order.size() < 2) return c;
  c.points_per_cell = 2;
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    c.connectivity.push_back(order[k]);
    c.connectivity.push_back(order[k + 1]);
  }
  return c;
}

NodeCells triangle_cells(const NodeSet& nodes) {
  using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<Index, Kernel>;
  using Triangulation = CGAL::Delaunay_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<VertexBase>>;
  std::vector<std::pair<Kernel::Point_2, Index>> points;
  points.reserve(static_cast<std::size_t>(nodes.size()));
  for (Index i = 0; i < nodes.size(); ++i) points.emplace_back(Kernel::Point_2(nodes.coord(i, 0), nodes.coord(i, 1)), i);
  const Triangulation t(points.begin(), points.end());
  NodeCells c;
  if (t.dimension() < 2) return c;
  c.points_per_cell = 3;
  c.connectivity.reserve(3 * t.number_of_faces());
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
    for (int k = 0; k < 3; ++k) c.connectivity.push_back(f->vertex(k)->info());
  return c;
}

NodeCells tetrahedron_cells(const NodeSet& nodes) {
  using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<Index, Kernel>;
  using Triangulation = CGAL::Delaunay_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<VertexBase>>;
  std::vector<std::pair<Kernel::Point_3, Index>> points;
  points.reserve(static_cast<std::size_t>(nodes.size()));
  for (Index i = 0; i < nodes.size(); ++i)
    points.emplace_back(Kernel::Point_3(nodes.coord(i, 0), nodes.coord(i, 1), nodes.coord(i, 2)), i);
  const Triangulation t(points.begin(), points.end());
  NodeCells c;
  if (t.dimension() < 3) return c;
  c.points_per_cell = 4;
  c.connectivity.reserve(4 * t.number_of_finite_cells());
  for (auto cell = t.finite_cells_begin(); cell != t.finite_cells_end(); ++cell)
    for (int k = 0; k < 4; ++k) c.connectivity.push_back(cell->vertex(k)->info());
  return c;
}

}  // namespace

NodeCells delaunay_cells(const NodeSet& nodes) {
  switch (nodes.dim()) {
    case 1: return line_cells(nodes);
    case 2: return triangle_cells(nodes);
    default: return tetrahedron_cells(nodes);
  }
}

}  // namespace meshfree
