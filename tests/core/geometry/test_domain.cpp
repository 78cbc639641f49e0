// Domains a user describes (core/geometry): primitives combined by union and difference, their
// boundary nodes on the exact curves with exact outward normals and the parts' names, polygons
// checked for self-intersection, and geometry files whose errors name the shape and the key.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/common/errors.hpp"
#include "core/geometry/domain.hpp"
#include "core/geometry/geometry_file.hpp"
#include "core/nodes/part_conditions.hpp"
#include "core/nodes/poisson_fill.hpp"
#include "tests/core/geometry/test_domains.hpp"

using namespace meshfree;
using meshfree::test::disc_with_hole;

namespace {

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(MESHFREE_TEST_SCRATCH) / "geometry";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

const char* kChannel = R"(dimension = 2
[spacing]
h = 0.05
[[spacing.refine]]
boundary = "cylinder"
h = 0.01
growth = 0.2
[[shape]]
type = "rectangle"
lo = [0.0, 0.0]
hi = [2.2, 0.41]
name = "wall"
sides = { left = "inlet", right = "outlet" }
[[shape]]
type = "disc"
combine = "difference"
center = [0.2, 0.2]
radius = 0.05
name = "cylinder"
)";

}  // namespace

TEST_CASE("a disc with a hole: boundary nodes on both circles with exact outward normals",
          "[core][geometry][quick]") {
  const Domain d = disc_with_hole();
  const double h = 0.05;
  const auto nodes = d.boundary_nodes([&](const Eigen::Vector3d&) { return h; });
  REQUIRE(d.part_names() == std::vector<std::string>{"outer", "hole"});
  int outer = 0, hole = 0;
  for (const BoundaryPoint& b : nodes) {
    if (b.part == 0) {
      ++outer;
      CHECK(std::abs(b.x.norm() - 1.0) < 1e-12);
      CHECK((b.normal - b.x.normalized()).norm() < 1e-12);
    } else {
      ++hole;
      const Eigen::Vector3d r = b.x - Eigen::Vector3d(0.1, 0.0, 0.0);
      CHECK(std::abs(r.norm() - 0.4) < 1e-12);
      CHECK((b.normal + r.normalized()).norm() < 1e-12);  // into the hole: out of the domain
    }
  }
  // The circumference over h, rounded.
  CHECK(outer == std::lround(2.0 * M_PI / h));
  CHECK(hole == std::lround(2.0 * M_PI * 0.4 / h));
  CHECK(d.contains({0.0, 0.8, 0.0}));
  CHECK_FALSE(d.contains({0.1, 0.0, 0.0}));
  CHECK_FALSE(d.contains({1.1, 0.0, 0.0}));
  CHECK(d.distance_to_part(1, {0.1, 0.0, 0.0}) == Approx(0.4));
}

TEST_CASE("rectangle sides and polygon edges carry their names, corners once, normals outward",
          "[core][geometry][quick]") {
  Domain d(2);
  d.add(make_rectangle({0.0, 0.0}, {2.0, 1.0}, {"inlet", "outlet", "wall", "wall"}), Combine::Union,
        "channel");
  const auto nodes = d.boundary_nodes([](const Eigen::Vector3d&) { return 0.1; });
  REQUIRE(d.part_names() == std::vector<std::string>{"inlet", "outlet", "wall"});
  CHECK(nodes.size() == 60);  // 2 (20 + 10) intervals, each corner once
  for (const BoundaryPoint& b : nodes) {
    const bool corner = (b.x.x() == 0.0 || b.x.x() == 2.0) && (b.x.y() == 0.0 || b.x.y() == 1.0);
    if (corner) {
      CHECK(std::abs(b.normal.x()) == Approx(std::sqrt(0.5)));
      continue;
    }
    if (b.x.x() == 0.0) CHECK((b.part == 0 && b.normal == Eigen::Vector3d(-1, 0, 0)));
    if (b.x.x() == 2.0) CHECK((b.part == 1 && b.normal == Eigen::Vector3d(1, 0, 0)));
    if (b.x.y() == 0.0) CHECK((b.part == 2 && b.normal == Eigen::Vector3d(0, -1, 0)));
    if (b.x.y() == 1.0) CHECK((b.part == 2 && b.normal == Eigen::Vector3d(0, 1, 0)));
  }
  // A clockwise L-shape: its normals still point out of it.
  Domain l(2);
  l.add(make_polygon({{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}}, {"l"}), Combine::Union, "L");
  for (const BoundaryPoint& b : l.boundary_nodes([](const Eigen::Vector3d&) { return 0.25; })) {
    CHECK_FALSE(l.contains(b.x + 1e-6 * b.normal));
    CHECK(l.contains(b.x - 1e-6 * b.normal));
  }
}

TEST_CASE("bad shapes are refused naming what is wrong", "[core][geometry][quick]") {
  CHECK_THROWS_WITH(make_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {"bow"}),
                    Catch::Contains("crosses itself"));
  CHECK_THROWS_WITH(make_polygon({{0, 0}, {1, 1}}, {"two"}), Catch::Contains("at least 3"));
  CHECK_THROWS_WITH(make_ellipse({0, 0}, -1.0, 1.0, "e"), Catch::Contains("positive"));
  Domain d(2);
  d.add(make_ellipse({0, 0}, 1.0, 1.0, "disc"), Combine::Union, "disc");
  d.add(make_ellipse({5, 0}, 0.5, 0.5, "far"), Combine::Difference, "shape 2 (far)");
  CHECK_THROWS_WITH(d.boundary_nodes([](const Eigen::Vector3d&) { return 0.1; }),
                    Catch::Contains("shape 2 (far) adds nothing"));
  Domain first(2);
  CHECK_THROWS_WITH(first.add(make_ellipse({0, 0}, 1, 1, "a"), Combine::Difference, "hole"),
                    Catch::Contains("first shape"));
}

TEST_CASE("a geometry file: the DFG channel with its named parts and refined spacing",
          "[core][geometry][quick]") {
  const Geometry g = read_geometry(write_file("channel.toml", kChannel));
  REQUIRE(g.domain->part_names() ==
          std::vector<std::string>{"inlet", "outlet", "wall", "cylinder"});
  const SpacingField h = g.spacing();
  CHECK(h({0.25, 0.2, 0.0}) == Approx(0.01));              // on the cylinder
  CHECK(h({0.35, 0.2, 0.0}) == Approx(0.01 + 0.2 * 0.1));  // 0.1 away from it
  CHECK(h({2.0, 0.2, 0.0}) == Approx(0.05));
  CHECK(g.smallest_spacing() == 0.01);
  CHECK_FALSE(g.domain->contains({0.2, 0.2, 0.0}));
}

TEST_CASE("bad geometry files exit as bad input naming the shape and the key",
          "[core][geometry][quick]") {
  const std::string base = kChannel;
  auto error_of = [&](const std::string& name, const std::string& text) {
    try {
      read_geometry(write_file(name, text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = base;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  CHECK_THAT(error_of("r.toml", replaced("radius = 0.05", "radius = -1")),
             Catch::Contains("shape 2 (disc 'cylinder'): radius = -1: must be positive"));
  CHECK_THAT(error_of("k.toml", replaced("radius = 0.05", "radius = 0.05\ncolour = 1")),
             Catch::Contains("shape 2 (disc 'cylinder'): unknown key 'colour'"));
  CHECK_THAT(error_of("t.toml", replaced("type = \"disc\"", "type = \"torus\"")),
             Catch::Contains("type = torus: must be rectangle, disc, ellipse or polygon"));
  CHECK_THAT(error_of("b.toml", replaced("boundary = \"cylinder\"", "boundary = \"cilinder\"")),
             Catch::Contains("refine 1: boundary = cilinder: no part of the domain"));
  CHECK_THAT(error_of("h.toml", replaced("h = 0.05", "h = 0.5")),
             Catch::Contains("[spacing]: h = 0.5: larger than the domain"));
  CHECK_THAT(error_of("c.toml", replaced("combine = \"difference\"", "combine = \"xor\"")),
             Catch::Contains("combine = xor: must be union or difference"));
  CHECK_THAT(error_of("n.toml", replaced("name = \"wall\"\n", "")),
             Catch::Contains("shape 1 (rectangle): the bottom side has no name"));
  CHECK_THAT(error_of("s.toml", "dimension = 2\n[spacing\nh = 1"),
             Catch::Contains("not a TOML file"));
  CHECK_THAT(
      error_of(
          "p.toml",
          replaced("type = \"disc\"\ncombine = \"difference\"\ncenter = [0.2, 0.2]\nradius = 0.05",
                   "type = \"polygon\"\ncombine = \"difference\"\nvertices = [[0.1, 0.1], [0.3, "
                   "0.3], [0.3, 0.1], [0.1, 0.3]]")),
      Catch::Contains("shape 2 (polygon 'cylinder'): the polygon crosses itself"));
  // Conditions by part name: every part needs one, each must name a part.
  const std::string conditions =
      "[boundary]\ninlet = { type = \"dirichlet\", value = 1.0 }\n"
      "outlet = { type = \"neumann\" }\nwall = { type = \"dirichlet\" }\n";
  CHECK_THAT(error_of("u.toml", base + conditions),
             Catch::Contains("[boundary]: the part 'cylinder' has no condition"));
  CHECK_THAT(error_of("v.toml", base + conditions +
                                    "cylinder = { type = \"dirichlet\" }\n"
                                    "cilinder = { type = \"dirichlet\" }\n"),
             Catch::Contains("[boundary], cilinder: no part of the domain has that name (the "
                             "parts are inlet, outlet, wall, cylinder)"));
  CHECK_THAT(error_of("w.toml", base + conditions + "cylinder = { type = \"robin\" }\n"),
             Catch::Contains(
                 "[boundary], cylinder: type = robin: must be dirichlet or neumann (a scalar's)"));
}

TEST_CASE("conditions attached by part name tag the generated nodes", "[core][geometry][quick]") {
  const Geometry g = read_geometry(write_file(
      "conditions.toml", std::string(kChannel) +
                             "[boundary]\ninlet = { type = \"dirichlet\", value = 1.5 }\n"
                             "outlet = { type = \"neumann\", value = -0.5 }\n"
                             "wall = { type = \"dirichlet\" }\n"
                             "cylinder = { type = \"neumann\" }\n"));
  FillParams p;
  p.max_nodes = 100000;
  NodeSet nodes = fill_domain(*g.domain, g.spacing(), p);
  apply_part_conditions(nodes, g.conditions);
  const int inlet = g.domain->part_index("inlet"), outlet = g.domain->part_index("outlet"),
            cylinder = g.domain->part_index("cylinder");
  Index counted[3] = {0, 0, 0};
  for (Index i = 0; i < nodes.size(); ++i) {
    const BoundaryTag& t = nodes.tag(i);
    if (t.part == inlet) {
      ++counted[0];
      CHECK((t.kind == BoundaryKind::Dirichlet && t.value == 1.5));
    } else if (t.part == outlet) {
      ++counted[1];
      CHECK((t.kind == BoundaryKind::Neumann && t.value == -0.5));
      // The side's normal, except at the corner the side starts from (counter-clockwise),
      // whose node is the side's with the bisector of the two sides' normals.
      if (t.normal[1] == 0.0) CHECK(t.normal == Eigen::Vector3d(1.0, 0.0, 0.0));
    } else if (t.part == cylinder) {
      ++counted[2];
      CHECK(t.kind == BoundaryKind::Neumann);
    } else if (t.part < 0) {
      CHECK(t.kind == BoundaryKind::Interior);
    }
  }
  CHECK((counted[0] > 0 && counted[1] > 0 && counted[2] > 0));
}
