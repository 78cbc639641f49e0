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
  std::sort(order.begin(), order.end(),
            [&](Index a, Index b) { return nodes.coord(a, 0) < nodes.coord(b, 0); });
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
  using Triangulation =
      CGAL::Delaunay_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<VertexBase>>;
  std::vector<std::pair<Kernel::Point_2, Index>> points;
  points.reserve(static_cast<std::size_t>(nodes.size()));
  for (Index i = 0; i < nodes.size(); ++i)
    points.emplace_back(Kernel::Point_2(nodes.coord(i, 0), nodes.coord(i, 1)), i);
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
  using Triangulation =
      CGAL::Delaunay_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<VertexBase>>;
  std::vector<std::pair<Kernel::Point_3, Index>> points;
  points.reserve(static_cast<std::size_t>(nodes.size()));
  for (Index i = 0; i < nodes.size(); ++i)
    points.emplace_back(Kernel::Point_3(nodes.coord(i, 0), nodes.coord(i, 1), nodes.coord(i, 2)),
                        i);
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

std::optional<std::array<Index, 3>> flat_grid_size(const NodeSet& nodes) {
  if (!nodes.is_tensor_grid() || nodes.size() == 0) return std::nullopt;
  const int dim = nodes.dim();
  std::array<std::vector<double>, 3> axes;
  std::array<Index, 3> size{1, 1, 1};
  long long count = 1;
  for (int a = 0; a < dim; ++a) {
    std::vector<double>& x = axes[static_cast<std::size_t>(a)];
    x.reserve(static_cast<std::size_t>(nodes.size()));
    for (Index i = 0; i < nodes.size(); ++i) x.push_back(nodes.coord(i, a));
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
    size[static_cast<std::size_t>(a)] = static_cast<Index>(x.size());
    count *= static_cast<long long>(x.size());
  }
  if (count != nodes.size()) return std::nullopt;
  for (Index f = 0; f < nodes.size(); ++f) {
    Index rest = f;
    for (int a = 0; a < dim; ++a) {
      const Index n = size[static_cast<std::size_t>(a)];
      if (nodes.coord(f, a) !=
          axes[static_cast<std::size_t>(a)][static_cast<std::size_t>(rest % n)])
        return std::nullopt;
      rest /= n;
    }
  }
  return size;
}

NodeCells tensor_grid_cells(int dim, const std::array<Index, 3>& size,
                            std::span<const Index> lowest,
                            const std::function<Index(Index)>& number) {
  const Index n0 = size[0], n1 = size[1], n2 = size[2];
  NodeCells c;
  c.points_per_cell = dim == 2 ? 3 : 4;
  const Index step[3] = {1, n0, n0 * n1};
  for (Index f : lowest) {
    const Index i = f % n0, j = (f / n0) % n1, k = f / (n0 * n1);
    if (i + 1 >= n0 || j + 1 >= n1 || (dim == 3 && k + 1 >= n2))
      continue;  // no cell beyond the last plane
    if (dim == 2) {
      const Index a = number(f), b = number(f + 1), d = number(f + n0), e = number(f + 1 + n0);
      c.connectivity.insert(c.connectivity.end(), {a, b, e, a, e, d});
      continue;
    }
    // Kuhn's split: one tetrahedron per order (p, q, r) of the axes, along the path from the
    // lowest corner through +e_p, +e_q to the highest; odd orders are swapped to keep the
    // orientation positive.
    static constexpr int orders[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1},
                                         {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    for (int o = 0; o < 6; ++o) {
      const Index v1 = f + step[orders[o][0]], v2 = v1 + step[orders[o][1]],
                  v3 = v2 + step[orders[o][2]];
      if (o < 3)
        c.connectivity.insert(c.connectivity.end(),
                              {number(f), number(v1), number(v2), number(v3)});
      else
        c.connectivity.insert(c.connectivity.end(),
                              {number(f), number(v2), number(v1), number(v3)});
    }
  }
  return c;
}

NodeCells delaunay_cells(const NodeSet& nodes) {
  if (nodes.dim() >= 2)
    if (const std::optional<std::array<Index, 3>> size = flat_grid_size(nodes)) {
      std::vector<Index> all(static_cast<std::size_t>(nodes.size()));
      std::iota(all.begin(), all.end(), Index{0});
      return tensor_grid_cells(nodes.dim(), *size, all, [](Index f) { return f; });
    }
  switch (nodes.dim()) {
    case 1:
      return line_cells(nodes);
    case 2:
      return triangle_cells(nodes);
    default:
      return tetrahedron_cells(nodes);
  }
}

NodeCells cells_inside(const NodeCells& cells, const NodeSet& nodes,
                       const std::function<bool(const Eigen::Vector3d&)>& inside) {
  NodeCells kept;
  kept.points_per_cell = cells.points_per_cell;
  const int per = cells.points_per_cell;
  for (Index c = 0; c < cells.count(); ++c) {
    const Index* corner = cells.connectivity.data() + std::size_t(c) * per;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < per; ++k)
      for (int a = 0; a < nodes.dim(); ++a) centroid[a] += nodes.coord(corner[k], a) / per;
    if (inside(centroid)) kept.connectivity.insert(kept.connectivity.end(), corner, corner + per);
  }
  return kept;
}

}  // namespace meshfree
