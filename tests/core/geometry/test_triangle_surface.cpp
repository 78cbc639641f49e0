// Closed triangle surfaces from files (core/geometry/triangle_surface): an OFF cube of quads and
// an STL triangle soup of the same cube (every facet with its own vertices) both become the
// cube — the inside test, nodes on its faces with the faces' exact normals; an open surface and
// one that crosses itself are refused naming the file; a geometry file cuts an STL body out of
// a box with the body's normals pointing into it.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/common/errors.hpp"
#include "core/geometry/domain.hpp"
#include "core/geometry/geometry_file.hpp"
#include "core/nodes/node_quality.hpp"
#include "core/nodes/poisson_fill.hpp"

using namespace meshfree;

namespace {

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(MESHFREE_TEST_SCRATCH) / "surfaces";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

const double kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
// The cube's faces as quads, counter-clockwise seen from outside.
const int kQuad[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                         {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

// The cube [0, 1]^3 scaled by s and moved by o, as OFF; without face `skip` (-1: none).
std::string cube_off(double s = 1.0, double o = 0.0, int skip = -1) {
  std::string t = "OFF\n8 " + std::to_string(skip < 0 ? 6 : 5) + " 0\n";
  for (const auto& c : kCorner)
    t += std::to_string(o + s * c[0]) + " " + std::to_string(o + s * c[1]) + " " +
         std::to_string(o + s * c[2]) + "\n";
  for (int f = 0; f < 6; ++f)
    if (f != skip)
      t += "4 " + std::to_string(kQuad[f][0]) + " " + std::to_string(kQuad[f][1]) + " " +
           std::to_string(kQuad[f][2]) + " " + std::to_string(kQuad[f][3]) + "\n";
  return t;
}

// The same cube as an ASCII STL soup: two triangles per face, each with its own vertices, and
// half of the faces listed the wrong way round (orient_polygon_soup turns them).
std::string cube_stl(double s, double o) {
  std::string t = "solid cube\n";
  auto vertex = [&](int k) {
    return "      vertex " + std::to_string(o + s * kCorner[k][0]) + " " +
           std::to_string(o + s * kCorner[k][1]) + " " + std::to_string(o + s * kCorner[k][2]) +
           "\n";
  };
  for (int f = 0; f < 6; ++f)
    for (int tri = 0; tri < 2; ++tri) {
      int v[3] = {kQuad[f][0], kQuad[f][1 + tri], kQuad[f][2 + tri]};
      if (f % 2) std::swap(v[1], v[2]);
      t += "  facet normal 0 0 0\n    outer loop\n" + vertex(v[0]) + vertex(v[1]) + vertex(v[2]) +
           "    endloop\n  endfacet\n";
    }
  return t + "endsolid cube\n";
}

void check_cube(const Shape& cube) {
  CHECK(cube.contains({0.5, 0.5, 0.5}));
  CHECK(cube.contains({0.01, 0.99, 0.5}));
  CHECK_FALSE(cube.contains({1.01, 0.5, 0.5}));
  CHECK_FALSE(cube.contains({0.5, -0.01, 0.5}));
  const double h = 0.1;
  const std::vector<BoundarySample> s = cube.sample([h](const Eigen::Vector3d&) { return h; });
  Index on_face = 0;
  for (const BoundarySample& b : s) {
    int on = 0, axis = -1;
    for (int a = 0; a < 3; ++a)
      if (std::abs(b.x[a]) < 1e-12 || std::abs(b.x[a] - 1.0) < 1e-12) {
        ++on;
        axis = a;
      }
    REQUIRE(on >= 1);  // every node on the cube's surface
    if (on == 1) {     // inside a face: that face's normal
      ++on_face;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = b.x[axis] > 0.5 ? 1.0 : -1.0;
      CHECK((b.normal - n).norm() < 1e-12);
    }
  }
  // As dense as a Poisson-disk set on the 6 unit faces, nearly all inside a face.
  const double density = double(s.size()) * h * h / 6.0;
  INFO("density " << density);
  CHECK(density > 0.7);
  CHECK(density < 2.0 / std::sqrt(3.0) + 0.05);
  CHECK(2 * on_face > static_cast<Index>(s.size()));
}

}  // namespace

TEST_CASE("an OFF cube of quads and an STL soup of it are the cube", "[core][geometry][quick]") {
  check_cube(*make_triangle_surface(write_file("cube.off", cube_off()), "body"));
  check_cube(*make_triangle_surface(write_file("cube.stl", cube_stl(1.0, 0.0)), "body"));
}

TEST_CASE("an open surface and a surface that crosses itself are refused",
          "[core][geometry][quick]") {
  CHECK_THROWS_WITH(make_triangle_surface(write_file("open.off", cube_off(1.0, 0.0, 2)), "b"),
                    Catch::Contains("open.off: the surface is not closed (4 border edges)"));
  // Two cubes that overlap, in one file: closed, but each crosses the other.
  std::string two = cube_stl(1.0, 0.0);
  two += cube_stl(1.0, 0.5);
  CHECK_THROWS_WITH(make_triangle_surface(write_file("two.stl", two), "b"),
                    Catch::Contains("two.stl: the surface intersects itself"));
  CHECK_THROWS_WITH(make_triangle_surface(write_file("junk.off", "OFF\nnot numbers\n"), "b"),
                    Catch::Contains("junk.off: not a surface CGAL can read"));
}

TEST_CASE("a geometry file cuts an STL body out of a box; the fill keeps out of the body",
          "[core][geometry][nodes][quick]") {
  write_file("body.stl", cube_stl(0.4, 0.3));
  const Geometry g = read_geometry(write_file("channel3d.toml", R"(dimension = 3
[spacing]
h = 0.08
[[shape]]
type = "box"
lo = [0.0, 0.0, 0.0]
hi = [1.0, 1.0, 1.0]
name = "wall"
[[shape]]
type = "surface"
combine = "difference"
file = "body.stl"
name = "body"
)"));
  const int body = g.domain->part_index("body");
  REQUIRE(body >= 0);
  FillParams p;
  p.max_nodes = 100000;
  const NodeSet nodes = fill_domain(*g.domain, g.spacing(), p);
  Index on_body = 0;
  for (Index i = 0; i < nodes.size(); ++i) {
    const Eigen::Vector3d x = nodes.point(i);
    const bool in_body = (x.array() > 0.3 + 1e-9).all() && (x.array() < 0.7 - 1e-9).all();
    CHECK_FALSE(in_body);
    if (nodes.tag(i).part != body) continue;
    ++on_body;
    // Into the body: against the face's outward normal at a face node.
    const Eigen::Vector3d n = nodes.tag(i).normal;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(x[a] - 0.3) < 1e-12 && std::abs(n[a]) == 1.0) CHECK(n[a] == 1.0);
      if (std::abs(x[a] - 0.7) < 1e-12 && std::abs(n[a]) == 1.0) CHECK(n[a] == -1.0);
    }
  }
  CHECK(on_body > 50);
  const NodeQuality q = measure_quality(nodes, *g.domain, g.spacing());
  CHECK(q.min_interior_separation >= 1.0 - 1e-9);
  CHECK(q.largest_empty_ball < 1.4);
}
