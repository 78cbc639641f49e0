// The 3D primitives: boxes, spheres and finite cylinders. Their sharp edges (a box's, a
// cylinder's rims) are sampled as curves first (core/geometry/curve_sampling), with the mean of
// the adjacent faces' normals; their faces are then filled from those nodes by the surface
// fill (core/geometry/surface_fill) with each face's exact normal.
#include <array>
#include <cmath>
#include <string>

#include "core/common/errors.hpp"
#include "core/geometry/curve_sampling.hpp"
#include "core/geometry/shapes.hpp"
#include "core/geometry/surface_fill.hpp"

namespace meshfree {

namespace {

Eigen::Vector3d unit(int axis, double sign) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[axis] = sign;
  return e;
}

// [lo, hi]; face 2a + s is the side x_a = lo_a (s = 0) or hi_a (s = 1). An edge or corner node
// belongs to the lowest-numbered face it lies on.
class Box : public Shape {
 public:
  Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<std::string> names)
      : lo_(lo), hi_(hi) {
    piece_names_ = std::move(names);
  }
  int dim() const override { return 3; }
  std::string kind() const override { return "box"; }
  bool contains(const Eigen::Vector3d& x) const override {
    return (x.array() > lo_.array()).all() && (x.array() < hi_.array()).all();
  }
  std::vector<BoundarySample> sample(const SpacingField& h) const override {
    std::vector<BoundarySample> out;
    PointIndex placed(3);
    for (int c = 0; c < 8; ++c) {  // corners
      const Eigen::Vector3d x = corner(c);
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (int a = 0; a < 3; ++a) n[a] = (c >> a) & 1 ? 1.0 : -1.0;
      placed.add(x);
      out.push_back({x, n.normalized(), lowest_face(c, -1)});
    }
    for (int c = 0; c < 8; ++c)  // edges: from a corner along each axis it is low on
      for (int a = 0; a < 3; ++a) {
        if ((c >> a) & 1) continue;
        const int d = c | (1 << a);
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        for (int b = 0; b < 3; ++b)
          if (b != a) n[b] = (c >> b) & 1 ? 1.0 : -1.0;
        sample_segment(corner(c), corner(d), n.normalized(), lowest_face(c, a), h, placed, out);
      }
    for (int f = 0; f < 6; ++f) {
      const int a = f / 2;
      const double plane = f % 2 ? hi_[a] : lo_[a];
      SurfacePiece face;
      face.piece = f;
      face.project = [a, plane](const Eigen::Vector3d& x) {
        Eigen::Vector3d p = x;
        p[a] = plane;
        return p;
      };
      face.on_piece = [this, a](const Eigen::Vector3d& x) {
        for (int b = 0; b < 3; ++b)
          if (b != a && (x[b] < lo_[b] || x[b] > hi_[b])) return false;
        return true;
      };
      const Eigen::Vector3d n = unit(a, f % 2 ? 1.0 : -1.0);
      face.normal = [n](const Eigen::Vector3d&) { return n; };
      for (const BoundarySample& s : out)
        if (s.x[a] == plane) face.seeds.push_back(s.x);
      fill_surface(face, h, placed, out);
    }
    return out;
  }
  BoundarySample nearest(int piece, const Eigen::Vector3d& x) const override {
    const int a = piece / 2;
    Eigen::Vector3d p = x.cwiseMax(lo_).cwiseMin(hi_);
    p[a] = piece % 2 ? hi_[a] : lo_[a];
    return {p, unit(a, piece % 2 ? 1.0 : -1.0), piece};
  }
  Eigen::Vector3d lo() const override { return lo_; }
  Eigen::Vector3d hi() const override { return hi_; }

 private:
  Eigen::Vector3d corner(int c) const {
    Eigen::Vector3d x;
    for (int a = 0; a < 3; ++a) x[a] = (c >> a) & 1 ? hi_[a] : lo_[a];
    return x;
  }
  // The lowest face through corner c, not counting axis `along` (an edge's own direction).
  static int lowest_face(int c, int along) {
    for (int a = 0; a < 3; ++a)
      if (a != along) return 2 * a + ((c >> a) & 1);
    return 0;
  }
  Eigen::Vector3d lo_, hi_;
};

class Sphere : public Shape {
 public:
  Sphere(const Eigen::Vector3d& c, double r, const std::string& name) : c_(c), r_(r) {
    piece_names_ = {name};
  }
  int dim() const override { return 3; }
  std::string kind() const override { return "sphere"; }
  bool contains(const Eigen::Vector3d& x) const override { return (x - c_).norm() < r_; }
  std::vector<BoundarySample> sample(const SpacingField& h) const override {
    std::vector<BoundarySample> out;
    PointIndex placed(3);
    const Eigen::Vector3d top = c_ + r_ * Eigen::Vector3d::UnitZ();
    placed.add(top);
    out.push_back({top, Eigen::Vector3d::UnitZ(), 0});
    SurfacePiece surface;
    surface.project = [this](const Eigen::Vector3d& x) {
      return Eigen::Vector3d(c_ + r_ * (x - c_).normalized());
    };
    surface.on_piece = [](const Eigen::Vector3d&) { return true; };
    surface.normal = [this](const Eigen::Vector3d& x) {
      return Eigen::Vector3d((x - c_).normalized());
    };
    surface.seeds = {top};
    fill_surface(surface, h, placed, out);
    return out;
  }
  BoundarySample nearest(int, const Eigen::Vector3d& x) const override {
    const Eigen::Vector3d n = (x - c_).normalized();
    return {c_ + r_ * n, n, 0};
  }
  Eigen::Vector3d lo() const override { return c_ - Eigen::Vector3d::Constant(r_); }
  Eigen::Vector3d hi() const override { return c_ + Eigen::Vector3d::Constant(r_); }

 private:
  Eigen::Vector3d c_;
  double r_;
};

// The cylinder of radius r around the segment start -> end: piece 0 its side, 1 the cap at
// start, 2 the cap at end. The rims' nodes belong to the side.
class Cylinder : public Shape {
 public:
  Cylinder(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double r,
           std::vector<std::string> names)
      : s_(start), a_((end - start).normalized()), length_((end - start).norm()), r_(r) {
    piece_names_ = std::move(names);
    Eigen::Index least = 0;
    a_.cwiseAbs().minCoeff(&least);
    u_ = a_.cross(unit(static_cast<int>(least), 1.0)).normalized();
    v_ = a_.cross(u_);
  }
  int dim() const override { return 3; }
  std::string kind() const override { return "cylinder"; }
  bool contains(const Eigen::Vector3d& x) const override {
    const double t = (x - s_).dot(a_);
    return t > 0.0 && t < length_ && radial(x).norm() < r_;
  }
  std::vector<BoundarySample> sample(const SpacingField& h) const override {
    std::vector<BoundarySample> out;
    PointIndex placed(3);
    std::array<std::vector<Eigen::Vector3d>, 2> rims;
    for (int end = 0; end < 2; ++end) {
      const Eigen::Vector3d base = s_ + (end ? length_ : 0.0) * a_;
      auto at = [&](double t) -> Eigen::Vector3d {
        return base + r_ * (std::cos(2.0 * M_PI * t) * u_ + std::sin(2.0 * M_PI * t) * v_);
      };
      const std::vector<double> t = arc_length_parameters(at, h, 3);
      for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        const Eigen::Vector3d x = at(t[i]);
        const Eigen::Vector3d n =
            ((x - base) / r_ + (end ? a_ : Eigen::Vector3d(-a_))).normalized();
        placed.add(x);
        out.push_back({x, n, 0});
        rims[end].push_back(x);
      }
    }
    SurfacePiece side;
    side.piece = 0;
    side.project = [this](const Eigen::Vector3d& x) {
      const double t = (x - s_).dot(a_);
      return Eigen::Vector3d(s_ + t * a_ + r_ * radial(x).normalized());
    };
    side.on_piece = [this](const Eigen::Vector3d& x) {
      const double t = (x - s_).dot(a_);
      return t >= 0.0 && t <= length_;
    };
    side.normal = [this](const Eigen::Vector3d& x) {
      return Eigen::Vector3d(radial(x).normalized());
    };
    side.seeds = rims[0];
    side.seeds.insert(side.seeds.end(), rims[1].begin(), rims[1].end());
    fill_surface(side, h, placed, out);
    for (int end = 0; end < 2; ++end) {
      const double plane = end ? length_ : 0.0;
      SurfacePiece cap;
      cap.piece = 1 + end;
      cap.project = [this, plane](const Eigen::Vector3d& x) {
        return Eigen::Vector3d(x + (plane - (x - s_).dot(a_)) * a_);
      };
      cap.on_piece = [this](const Eigen::Vector3d& x) { return radial(x).norm() <= r_; };
      const Eigen::Vector3d n = end ? a_ : Eigen::Vector3d(-a_);
      cap.normal = [n](const Eigen::Vector3d&) { return n; };
      cap.seeds = rims[end];
      fill_surface(cap, h, placed, out);
    }
    return out;
  }
  BoundarySample nearest(int piece, const Eigen::Vector3d& x) const override {
    const double t = (x - s_).dot(a_);
    const Eigen::Vector3d r = radial(x), along = r.norm() > 0.0 ? r.normalized() : u_;
    if (piece == 0) return {s_ + std::clamp(t, 0.0, length_) * a_ + r_ * along, along, 0};
    const double plane = piece == 1 ? 0.0 : length_;
    return {s_ + plane * a_ + std::min(r.norm(), r_) * along,
            piece == 1 ? Eigen::Vector3d(-a_) : a_, piece};
  }
  Eigen::Vector3d lo() const override {
    return s_.cwiseMin(s_ + length_ * a_) - Eigen::Vector3d::Constant(r_);
  }
  Eigen::Vector3d hi() const override {
    return s_.cwiseMax(s_ + length_ * a_) + Eigen::Vector3d::Constant(r_);
  }

 private:
  Eigen::Vector3d radial(const Eigen::Vector3d& x) const {
    const Eigen::Vector3d q = x - s_;
    return q - q.dot(a_) * a_;
  }
  Eigen::Vector3d s_, a_;
  double length_, r_;
  Eigen::Vector3d u_, v_;
};

}  // namespace

std::unique_ptr<Shape> make_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                const std::vector<std::string>& face_names) {
  if (!lo.allFinite() || !hi.allFinite() || !(lo.array() < hi.array()).all())
    throw InputError("a box needs finite lo < hi in every coordinate");
  if (face_names.size() != 6) throw InputError("a box has 6 face names");
  return std::make_unique<Box>(lo, hi, face_names);
}

std::unique_ptr<Shape> make_sphere(const Eigen::Vector3d& c, double r, const std::string& name) {
  if (!c.allFinite() || !(r > 0.0) || !std::isfinite(r))
    throw InputError("the radius must be positive and finite");
  return std::make_unique<Sphere>(c, r, name);
}

std::unique_ptr<Shape> make_cylinder(const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                                     double r, const std::vector<std::string>& names) {
  if (!start.allFinite() || !end.allFinite() || !((end - start).norm() > 0.0))
    throw InputError("the cylinder's start and end must be distinct finite points");
  if (!(r > 0.0) || !std::isfinite(r)) throw InputError("the radius must be positive and finite");
  if (names.size() != 3) throw InputError("a cylinder has 3 part names (side, start, end)");
  return std::make_unique<Cylinder>(start, end, r, names);
}

}  // namespace meshfree
