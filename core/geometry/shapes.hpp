// The primitives a domain is built from (core/geometry/domain combines them): in 2D rectangles,
// ellipses (discs) and simple polygons; in 3D boxes, spheres and cylinders (shapes_3d.cpp) and
// closed triangle surfaces from files (triangle_surface.cpp).
// Each primitive's boundary is a list of pieces (a side, a curve, a face), each with the name
// of the boundary part it belongs to. A piece is sampled at a spacing h(x) (along its arc
// length in 2D, by a surface fill in 3D) with the primitive's exact outward normals; a
// primitive also answers whether a point is inside it and how far a point is from a piece.
#pragma once

#include <Eigen/Dense>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace meshfree {

// The spacing h(x) > 0 at a point (x of the domain's dimension).
using SpacingField = std::function<double(const Eigen::Vector3d& x)>;

// A point of a boundary with its outward unit normal (of its primitive) and its piece.
struct BoundarySample {
  Eigen::Vector3d x = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  int piece = 0;
};

class Shape {
 public:
  virtual ~Shape() = default;
  virtual int dim() const = 0;
  // What the shape is, for messages: "rectangle", "disc", "ellipse", "polygon".
  virtual std::string kind() const = 0;
  // Strictly inside (a point on the boundary may go either way).
  virtual bool contains(const Eigen::Vector3d& x) const = 0;
  // The boundary's pieces and the part name of each.
  int piece_count() const { return static_cast<int>(piece_names_.size()); }
  const std::string& piece_name(int k) const { return piece_names_[static_cast<std::size_t>(k)]; }
  // Samples of every piece at spacing about h along the boundary (rounded so that each piece
  // ends on a sample); the corners of a polygonal boundary are samples, each once.
  virtual std::vector<BoundarySample> sample(const SpacingField& h) const = 0;
  // The point of piece k nearest x, with the primitive's outward normal there (at a corner or
  // an edge, the normal of the side it is reached from).
  virtual BoundarySample nearest(int piece, const Eigen::Vector3d& x) const = 0;
  // The distance from x to piece k.
  double distance(int piece, const Eigen::Vector3d& x) const {
    return (nearest(piece, x).x - x).norm();
  }
  // The axis-aligned bounding box.
  virtual Eigen::Vector3d lo() const = 0;
  virtual Eigen::Vector3d hi() const = 0;

 protected:
  std::vector<std::string> piece_names_;
};

// [lo, hi] in 2D; its sides are the pieces 0 left (x = lo_x), 1 right, 2 bottom, 3 top.
std::unique_ptr<Shape> make_rectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                      const std::vector<std::string>& side_names);
// The ellipse of centre c and half-axes (a, b), a disc when a = b: one piece.
std::unique_ptr<Shape> make_ellipse(const Eigen::Vector2d& c, double a, double b,
                                    const std::string& name);
// A closed simple polygon (counter-clockwise or not): its edges are its pieces, edge k from
// vertex k to vertex k + 1, named edge_names[k] (one name for all when edge_names has one).
// Throws InputError when it has fewer than 3 vertices or crosses itself.
std::unique_ptr<Shape> make_polygon(const std::vector<Eigen::Vector2d>& vertices,
                                    const std::vector<std::string>& edge_names);

// [lo, hi] in 3D; its faces are the pieces 2a (x_a = lo_a) and 2a + 1 (x_a = hi_a), named
// face_names[0..5] (xmin, xmax, ymin, ymax, zmin, zmax).
std::unique_ptr<Shape> make_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                const std::vector<std::string>& face_names);
// The ball of centre c and radius r: one piece.
std::unique_ptr<Shape> make_sphere(const Eigen::Vector3d& c, double r, const std::string& name);
// The cylinder of radius r around the segment start -> end: pieces side, start cap, end cap.
std::unique_ptr<Shape> make_cylinder(const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                                     double r, const std::vector<std::string>& names);

// The volume a closed triangle surface bounds, read from an OFF, STL, OBJ or PLY file
// (core/geometry/triangle_surface.cpp): one piece. Throws InputError naming the file when it
// cannot be read, is not closed or intersects itself.
std::unique_ptr<Shape> make_triangle_surface(const std::filesystem::path& file,
                                             const std::string& name);

}  // namespace meshfree
