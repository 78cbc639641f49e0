#include "core/nodes/node_quality.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

#include "core/nodes/neighbour_search.hpp"

namespace meshfree {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Each node's distance to its nearest neighbour over the smaller of their spacings.
void measure_separation(const NodeSet& nodes, NodeQuality& q) {
  const NeighbourSearch search(nodes);
  const Index n = nodes.size();
  double low = INFINITY, low_interior = INFINITY, sum = 0.0;
#pragma omp parallel for reduction(min : low, low_interior) reduction(+ : sum) schedule(static)
  for (Index i = 0; i < n; ++i) {
    const std::vector<Index> two = search.nearest(nodes.point_data(i), 2);
    const Index j = two[0] == i ? two[1] : two[0];
    const double s =
        (nodes.point(j) - nodes.point(i)).norm() / std::min(nodes.spacing(i), nodes.spacing(j));
    low = std::min(low, s);
    if (nodes.tag(i).kind == BoundaryKind::Interior) low_interior = std::min(low_interior, s);
    sum += s;
  }
  q.min_separation = low;
  q.min_interior_separation = low_interior;
  q.mean_separation = sum / static_cast<double>(n);
}

// A circumcircle (sphere) of the triangulation: an empty ball when its centre is in the domain.
void offer_ball(const Eigen::Vector3d& centre, double radius, const Domain& domain,
                const SpacingField& h, NodeQuality& q) {
  if (!domain.contains(centre)) return;
  const double r = radius / h(centre);
  if (r > q.largest_empty_ball) {
    q.largest_empty_ball = r;
    q.empty_ball_centre = centre;
  }
}

void measure_empty_balls_2d(const NodeSet& nodes, const Domain& domain, const SpacingField& h,
                            NodeQuality& q) {
  std::vector<Kernel::Point_2> points;
  points.reserve(static_cast<std::size_t>(nodes.size()));
  for (Index i = 0; i < nodes.size(); ++i)
    points.emplace_back(nodes.coord(i, 0), nodes.coord(i, 1));
  const CGAL::Delaunay_triangulation_2<Kernel> dt(points.begin(), points.end());
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const Kernel::Point_2 c = dt.circumcenter(f);
    const double r = std::sqrt(CGAL::squared_distance(c, f->vertex(0)->point()));
    offer_ball(Eigen::Vector3d(c.x(), c.y(), 0.0), r, domain, h, q);
  }
}

void measure_empty_balls_3d(const NodeSet& nodes, const Domain& domain, const SpacingField& h,
                            NodeQuality& q) {
  std::vector<Kernel::Point_3> points;
  points.reserve(static_cast<std::size_t>(nodes.size()));
  for (Index i = 0; i < nodes.size(); ++i)
    points.emplace_back(nodes.coord(i, 0), nodes.coord(i, 1), nodes.coord(i, 2));
  const CGAL::Delaunay_triangulation_3<Kernel> dt(points.begin(), points.end());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    const Kernel::Point_3 x = CGAL::circumcenter(dt.tetrahedron(c));
    const double r = std::sqrt(CGAL::squared_distance(x, c->vertex(0)->point()));
    offer_ball(Eigen::Vector3d(x.x(), x.y(), x.z()), r, domain, h, q);
  }
}

}  // namespace

NodeQuality measure_quality(const NodeSet& nodes, const Domain& domain, const SpacingField& h) {
  NodeQuality q;
  q.nodes = nodes.size();
  for (Index i = 0; i < nodes.size(); ++i)
    if (nodes.tag(i).kind != BoundaryKind::Interior) ++q.boundary_nodes;
  if (q.nodes < 2) return q;
  measure_separation(nodes, q);
  if (nodes.dim() == 2)
    measure_empty_balls_2d(nodes, domain, h, q);
  else if (nodes.dim() == 3)
    measure_empty_balls_3d(nodes, domain, h, q);
  return q;
}

}  // namespace meshfree
