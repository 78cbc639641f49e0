// The 3D primitives (core/geometry/shapes_3d) and the 3D fill: boundary nodes on the exact
// surface with the exact normals, turned round on a cut-out body; each face's nodes at the
// separation the surface fill promises and as dense as a Poisson-disk set can be; the interior
// fill's separation and holes; and RBF-FD Poisson in a ball with a spherical cavity converging.
#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/geometry/domain.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/nodes/node_quality.hpp"
#include "core/nodes/poisson_fill.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "tests/core/nodes/poisson_solve.hpp"

using namespace meshfree;

namespace {

SpacingField uniform(double h) {
  return [h](const Eigen::Vector3d&) { return h; };
}

// The smallest distance between two of the samples, over h.
double min_separation(const std::vector<BoundaryPoint>& b, double h) {
  NodeSet s(3);
  for (const BoundaryPoint& p : b) s.add(p.x, h, h * h * h);
  const NeighbourSearch search(s);
  double low = INFINITY;
  for (Index i = 0; i < s.size(); ++i) {
    const std::vector<Index> two = search.nearest(s.point_data(i), 2);
    low = std::min(low, (s.point(two[1]) - s.point(i)).norm() / h);
  }
  return low;
}

}  // namespace

TEST_CASE("a sphere's nodes lie on it with its exact normals, as dense as a Poisson-disk set",
          "[core][geometry][quick]") {
  Domain d(3);
  const Eigen::Vector3d c(0.1, -0.2, 0.3);
  d.add(make_sphere(c, 0.5, "ball"), Combine::Union, "sphere");
  const double h = 0.05;
  const std::vector<BoundaryPoint> b = d.boundary_nodes(uniform(h));
  for (const BoundaryPoint& p : b) {
    CHECK(std::abs((p.x - c).norm() - 0.5) < 1e-12);
    CHECK((p.normal - (p.x - c) / 0.5).norm() < 1e-12);
  }
  CHECK(min_separation(b, h) >= 1.0 - 1e-9);
  // Nodes per h^2 of surface: below the hexagonal packing's 2 / sqrt(3), above a loose set's.
  const double density = double(b.size()) * h * h / (4.0 * M_PI * 0.25);
  INFO("density " << density);
  CHECK(density > 0.7);
  CHECK(density < 2.0 / std::sqrt(3.0));
}

TEST_CASE("a box's faces: exact normals, named faces, edges and corners once",
          "[core][geometry][quick]") {
  Domain d(3);
  d.add(make_box({0.0, 0.0, 0.0}, {1.0, 0.5, 0.25}, {"a", "b", "c", "d", "e", "f"}), Combine::Union,
        "box");
  const double h = 0.05;
  const std::vector<BoundaryPoint> b = d.boundary_nodes(uniform(h));
  CHECK(min_separation(b, h) >= 1.0 - 1e-9);
  int corners = 0;
  std::vector<int> per_part(6, 0);
  for (const BoundaryPoint& p : b) {
    ++per_part[static_cast<std::size_t>(p.part)];
    int on = 0;  // faces the node lies on
    const Eigen::Vector3d hi(1.0, 0.5, 0.25);
    for (int a = 0; a < 3; ++a) on += (p.x[a] == 0.0) + (p.x[a] == hi[a]);
    REQUIRE(on >= 1);
    corners += on == 3;
    if (on == 1) {  // a face node: the face's own normal
      const int a = p.part / 2;
      CHECK(p.normal[a] == (p.part % 2 ? 1.0 : -1.0));
      CHECK(p.normal.norm() == 1.0);
    }
  }
  CHECK(corners == 8);
  for (int f = 0; f < 6; ++f) CHECK(per_part[static_cast<std::size_t>(f)] > 0);
  // Nodes per h^2 of the surface (area 1.75), as dense as a Poisson-disk set.
  CHECK(double(b.size()) * h * h / 1.75 > 0.7);
  CHECK(double(b.size()) * h * h / 1.75 < 2.0 / std::sqrt(3.0) + 0.05);
}

TEST_CASE("a sphere cut from a box: the sphere's normals point into it, the fill keeps out",
          "[core][geometry][nodes][quick]") {
  Domain d(3);
  d.add(make_box({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, std::vector<std::string>(6, "wall")),
        Combine::Union, "box");
  const Eigen::Vector3d c(0.5, 0.5, 0.5);
  d.add(make_sphere(c, 0.2, "body"), Combine::Difference, "sphere");
  d.add(make_cylinder({0.0, 0.5, 0.5}, {0.2, 0.5, 0.5}, 0.1, {"pipe", "pipe", "pipe"}),
        Combine::Difference, "inlet pipe");
  const SpacingField h = uniform(0.06);
  FillParams p;
  p.max_nodes = 100000;
  const NodeSet nodes = fill_domain(d, h, p);
  const int body = d.part_index("body"), pipe = d.part_index("pipe");
  Index on_body = 0, on_pipe = 0;
  for (Index i = 0; i < nodes.size(); ++i) {
    const Eigen::Vector3d x = nodes.point(i);
    if (nodes.tag(i).part == body) {
      ++on_body;
      CHECK((nodes.tag(i).normal + (x - c) / 0.2).norm() < 1e-12);
    } else if (nodes.tag(i).part == pipe) {
      ++on_pipe;
      CHECK(x[0] <= 0.2 + 1e-12);
    } else if (!nodes.is_boundary(i)) {
      CHECK(d.contains(x));
      CHECK((x - c).norm() > 0.2);
    }
  }
  CHECK(on_body > 30);
  CHECK(on_pipe > 10);
  const NodeQuality q = measure_quality(nodes, d, h);
  INFO("separation " << q.min_interior_separation << ", empty ball " << q.largest_empty_ball);
  CHECK(q.min_interior_separation >= 1.0 - 1e-9);
  CHECK(q.largest_empty_ball < 1.35);
}

TEST_CASE("RBF-FD Poisson in a ball with a spherical cavity converges on the 3D fill",
          "[core][nodes]") {
  Domain d(3);
  d.add(make_sphere({0.0, 0.0, 0.0}, 1.0, "outer"), Combine::Union, "ball");
  d.add(make_sphere({0.2, 0.0, 0.0}, 0.3, "cavity"), Combine::Difference, "cavity");
  auto exact = [](const Eigen::VectorXd& x) {
    return std::sin(x[0]) * std::cos(x[1]) * std::exp(0.5 * x[2]);
  };
  auto laplacian = [&](const Eigen::VectorXd& x) { return -1.75 * exact(x); };
  std::vector<double> hs, errors;
  for (double h : {0.2, 0.1}) {
    FillParams p;
    p.max_nodes = 200000;
    hs.push_back(h);
    errors.push_back(test::poisson_max_error(fill_domain(d, uniform(h), p), exact, laplacian));
  }
  const double order = std::log(errors[0] / errors[1]) / std::log(hs[0] / hs[1]);
  INFO("max errors " << errors[0] << ", " << errors[1] << ", order " << order);
  CHECK(errors[1] < 1e-3);
  CHECK(order > 1.8);
}
