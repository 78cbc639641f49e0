// A closed triangle surface read from a file (OFF, STL, OBJ, PLY: CGAL's polygon-soup reader) as
// a 3D primitive. The soup is repaired and oriented into a mesh as CGAL's Polygon Mesh
// Processing advises for STL (whose facets carry their own copies of shared vertices):
// repair_polygon_soup merges duplicate points and drops degenerate facets, orient_polygon_soup
// makes the orientations consistent, polygon_soup_to_polygon_mesh builds the Surface_mesh,
// whose faces are then triangulated and turned outward. An open or self-intersecting surface is
// refused. One AABB tree answers the inside test (Side_of_triangle_mesh, a ray parity), the
// distance and the nearest point with its face, whose normal is the node's. Nodes: the sharp
// edges (faces meeting at more than 60 degrees) sampled first, then the surface fill from them
// and from every point of the faces that no node covers yet.
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/common/errors.hpp"
#include "core/geometry/shapes.hpp"
#include "core/geometry/surface_fill.hpp"

namespace meshfree {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;
using Tree = Side::AABB_tree;
namespace PMP = CGAL::Polygon_mesh_processing;

Point point_of(const Eigen::Vector3d& x) { return {x[0], x[1], x[2]}; }
Eigen::Vector3d vector_of(const Point& p) { return {p.x(), p.y(), p.z()}; }

// The closed, outward, triangulated mesh of the file; InputError saying what is wrong.
Mesh read_mesh(const std::filesystem::path& file) {
  const std::string f = file.string();
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> facets;
  if (!CGAL::IO::read_polygon_soup(f, points, facets) || facets.empty())
    throw InputError("file = " + f + ": not a surface CGAL can read (OFF, STL, OBJ, PLY)");
  PMP::repair_polygon_soup(points, facets);
  PMP::orient_polygon_soup(points, facets);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, facets, mesh);
  if (mesh.is_empty()) throw InputError("file = " + f + ": the surface has no faces left");
  PMP::triangulate_faces(mesh);
  if (!CGAL::is_closed(mesh)) {
    std::size_t border = 0;
    for (auto h : mesh.halfedges()) border += mesh.is_border(h);
    throw InputError("file = " + f + ": the surface is not closed (" + std::to_string(border) +
                     " border edges): it must bound a volume");
  }
  if (PMP::does_self_intersect(mesh))
    throw InputError("file = " + f + ": the surface intersects itself");
  if (!PMP::is_outward_oriented(mesh)) PMP::reverse_face_orientations(mesh);
  return mesh;
}

class TriangleSurface : public Shape {
 public:
  TriangleSurface(Mesh mesh, const std::string& name)
      : mesh_(std::move(mesh)),
        tree_(faces(mesh_).first, faces(mesh_).second, mesh_),
        side_(tree_) {
    piece_names_ = {name};
    tree_.accelerate_distance_queries();
    const CGAL::Bbox_3 box = tree_.bbox();
    lo_ = {box.xmin(), box.ymin(), box.zmin()};
    hi_ = {box.xmax(), box.ymax(), box.zmax()};
    find_sharp_edges();
  }
  int dim() const override { return 3; }
  std::string kind() const override { return "surface"; }
  bool contains(const Eigen::Vector3d& x) const override {
    return side_(point_of(x)) == CGAL::ON_BOUNDED_SIDE;
  }
  std::vector<BoundarySample> sample(const SpacingField& h) const override {
    std::vector<BoundarySample> out;
    PointIndex placed(3);
    // The sharp edges first, as a box's: their vertices, then their interiors.
    for (const auto& [v, n] : corners_) {
      placed.add(v);
      out.push_back({v, n, 0});
    }
    for (const SharpEdge& e : sharp_) sample_segment(e.a, e.b, e.normal, 0, h, placed, out);
    SurfacePiece surface;
    surface.project = [this](const Eigen::Vector3d& x) {
      return vector_of(tree_.closest_point(point_of(x)));
    };
    surface.on_piece = [](const Eigen::Vector3d&) { return true; };
    surface.normal = [this](const Eigen::Vector3d& x) { return normal_at(x); };
    surface.seeds.reserve(out.size());
    for (const BoundarySample& b : out) surface.seeds.push_back(b.x);
    fill_surface(surface, h, placed, out);
    // A front stops at a sharp edge it cannot cross (its tangent steps project onto the edge):
    // every face's points at h/2 spacing that no node covers seed the fill again.
    for (auto f : mesh_.faces()) {
      std::array<Eigen::Vector3d, 3> p;
      int k = 0;
      for (auto v : vertices_around_face(mesh_.halfedge(f), mesh_))
        p[k++] = vector_of(mesh_.point(v));
      const double longest =
          std::max({(p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm()});
      const int m = static_cast<int>(
          std::clamp(std::ceil(2.0 * longest / h((p[0] + p[1] + p[2]) / 3.0)), 1.0, 1000.0));
      for (int i = 0; i <= m; ++i)
        for (int j = 0; i + j <= m; ++j) {
          const Eigen::Vector3d x =
              p[0] + (double(i) / m) * (p[1] - p[0]) + (double(j) / m) * (p[2] - p[0]);
          if (placed.any_within(x, h(x))) continue;
          placed.add(x);
          out.push_back({x, normal_at(x), 0});
          surface.seeds = {x};
          fill_surface(surface, h, placed, out);
        }
    }
    return out;
  }
  BoundarySample nearest(int, const Eigen::Vector3d& x) const override {
    const auto hit = tree_.closest_point_and_primitive(point_of(x));
    return {vector_of(hit.first), face_normal(hit.second), 0};
  }
  Eigen::Vector3d lo() const override { return lo_; }
  Eigen::Vector3d hi() const override { return hi_; }

 private:
  // The outward normal of the face nearest x.
  Eigen::Vector3d normal_at(const Eigen::Vector3d& x) const {
    return face_normal(tree_.closest_point_and_primitive(point_of(x)).second);
  }
  // The edges whose faces meet at more than 60 degrees (CGAL's detect_sharp_edges), with the
  // mean of their faces' normals, and their vertices with the mean of their faces' normals.
  struct SharpEdge {
    Eigen::Vector3d a, b, normal;
  };
  void find_sharp_edges() {
    auto sharp = mesh_.add_property_map<Mesh::Edge_index, bool>("e:meshfree_sharp", false).first;
    PMP::detect_sharp_edges(mesh_, 60.0, sharp);
    std::vector<bool> corner(mesh_.number_of_vertices(), false);
    for (auto e : mesh_.edges()) {
      if (!sharp[e]) continue;
      const auto h0 = mesh_.halfedge(e), h1 = mesh_.opposite(h0);
      const Eigen::Vector3d n =
          (face_normal(mesh_.face(h0)) + face_normal(mesh_.face(h1))).normalized();
      const auto va = mesh_.source(h0), vb = mesh_.target(h0);
      sharp_.push_back({vector_of(mesh_.point(va)), vector_of(mesh_.point(vb)), n});
      corner[va] = corner[vb] = true;
    }
    for (auto v : mesh_.vertices())
      if (corner[v]) {
        const Kernel::Vector_3 n = PMP::compute_vertex_normal(v, mesh_);
        corners_.emplace_back(vector_of(mesh_.point(v)),
                              Eigen::Vector3d(n.x(), n.y(), n.z()).normalized());
      }
    mesh_.remove_property_map(sharp);
  }
  Eigen::Vector3d face_normal(Mesh::Face_index f) const {
    const Kernel::Vector_3 n = PMP::compute_face_normal(f, mesh_);
    return Eigen::Vector3d(n.x(), n.y(), n.z()).normalized();
  }
  Mesh mesh_;
  Tree tree_;
  Side side_;
  Eigen::Vector3d lo_, hi_;
  std::vector<SharpEdge> sharp_;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> corners_;
};

}  // namespace

std::unique_ptr<Shape> make_triangle_surface(const std::filesystem::path& file,
                                             const std::string& name) {
  return std::make_unique<TriangleSurface>(read_mesh(file), name);
}

}  // namespace meshfree
