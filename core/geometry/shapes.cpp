#include "core/geometry/shapes.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <cmath>
#include <string>

#include "core/common/errors.hpp"
#include "core/geometry/curve_sampling.hpp"

namespace meshfree {

namespace {

Eigen::Vector3d lift(const Eigen::Vector2d& p) { return {p.x(), p.y(), 0.0}; }

// The point of the segment a -> b nearest x.
Eigen::Vector2d segment_point(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const Eigen::Vector3d& x) {
  const Eigen::Vector2d p = x.head<2>(), d = b - a;
  const double s = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return a + s * d;
}

// A closed loop of straight edges, counter-clockwise, each edge one piece (piece_of[k]).
// Samples: each edge's start vertex (normal: the bisector of the two edges' normals), then its
// interior points; so every corner is a sample once.
class EdgeLoop : public Shape {
 public:
  EdgeLoop(std::vector<Eigen::Vector2d> ccw, std::vector<int> piece_of)
      : v_(std::move(ccw)), piece_of_(std::move(piece_of)) {
    lo_ = hi_ = lift(v_[0]);
    for (const auto& p : v_) {
      lo_ = lo_.cwiseMin(lift(p));
      hi_ = hi_.cwiseMax(lift(p));
    }
  }
  int dim() const override { return 2; }
  bool contains(const Eigen::Vector3d& x) const override {
    bool in = false;  // crossings of a ray in +x
    for (std::size_t k = 0, j = v_.size() - 1; k < v_.size(); j = k++) {
      const Eigen::Vector2d &a = v_[k], &b = v_[j];
      if ((a.y() > x.y()) != (b.y() > x.y()) &&
          x.x() < (b.x() - a.x()) * (x.y() - a.y()) / (b.y() - a.y()) + a.x())
        in = !in;
    }
    return in;
  }
  std::vector<BoundarySample> sample(const SpacingField& h) const override {
    std::vector<BoundarySample> out;
    const std::size_t n = v_.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d a = v_[k], b = v_[(k + 1) % n], before = v_[(k + n - 1) % n];
      const Eigen::Vector3d normal = edge_normal(a, b);
      const Eigen::Vector3d corner = (normal + edge_normal(before, a)).normalized();
      const std::vector<double> t =
          arc_length_parameters([&](double s) { return lift(a + s * (b - a)); }, h, 1);
      for (std::size_t i = 0; i + 1 < t.size(); ++i)
        out.push_back({lift(a + t[i] * (b - a)), i == 0 ? corner : normal, piece_of_[k]});
    }
    return out;
  }
  BoundarySample nearest(int piece, const Eigen::Vector3d& x) const override {
    BoundarySample best;
    double d = INFINITY;
    for (std::size_t k = 0; k < v_.size(); ++k) {
      if (piece_of_[k] != piece) continue;
      const Eigen::Vector2d a = v_[k], b = v_[(k + 1) % v_.size()];
      const Eigen::Vector3d p = lift(segment_point(a, b, x));
      if ((p - x).norm() < d) {
        d = (p - x).norm();
        best = {p, edge_normal(a, b), piece};
      }
    }
    return best;
  }
  Eigen::Vector3d lo() const override { return lo_; }
  Eigen::Vector3d hi() const override { return hi_; }

 protected:
  static Eigen::Vector3d edge_normal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d d = (b - a).normalized();
    return {d.y(), -d.x(), 0.0};  // to the right of a counter-clockwise edge: outward
  }
  std::vector<Eigen::Vector2d> v_;
  std::vector<int> piece_of_;
  Eigen::Vector3d lo_, hi_;
};

class Rectangle : public EdgeLoop {
 public:
  Rectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, std::vector<std::string> names)
      : EdgeLoop({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, {2, 1, 3, 0}) {
    piece_names_ = std::move(names);
  }
  std::string kind() const override { return "rectangle"; }
};

class Polygon : public EdgeLoop {
 public:
  Polygon(std::vector<Eigen::Vector2d> ccw, std::vector<int> piece_of,
          std::vector<std::string> names)
      : EdgeLoop(std::move(ccw), std::move(piece_of)) {
    piece_names_ = std::move(names);
  }
  std::string kind() const override { return "polygon"; }
};

class Ellipse : public Shape {
 public:
  Ellipse(const Eigen::Vector2d& c, double a, double b, const std::string& name)
      : c_(c), a_(a), b_(b) {
    piece_names_ = {name};
  }
  int dim() const override { return 2; }
  std::string kind() const override { return a_ == b_ ? "disc" : "ellipse"; }
  bool contains(const Eigen::Vector3d& x) const override {
    const double u = (x.x() - c_.x()) / a_, v = (x.y() - c_.y()) / b_;
    return u * u + v * v < 1.0;
  }
  std::vector<BoundarySample> sample(const SpacingField& h) const override {
    const std::vector<double> t =
        arc_length_parameters([&](double s) { return point(2.0 * M_PI * s); }, h, 3);
    std::vector<BoundarySample> out;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      const double phi = 2.0 * M_PI * t[i];
      const Eigen::Vector3d n(b_ * std::cos(phi), a_ * std::sin(phi), 0.0);
      out.push_back({point(phi), n.normalized(), 0});
    }
    return out;
  }
  BoundarySample nearest(int, const Eigen::Vector3d& x) const override {
    // The nearest point of an ellipse: Newton on the angle from the scaled direction (exact on a
    // disc from the start).
    const Eigen::Vector2d p = x.head<2>() - c_;
    double phi = std::atan2(p.y() * a_, p.x() * b_);
    for (int it = 0; it < 50 && a_ != b_; ++it) {
      const double c = std::cos(phi), s = std::sin(phi);
      const Eigen::Vector2d q(a_ * c, b_ * s), dq(-a_ * s, b_ * c), ddq(-a_ * c, -b_ * s);
      const double f = (q - p).dot(dq), df = dq.squaredNorm() + (q - p).dot(ddq);
      if (df == 0.0) break;
      const double step = f / df;
      phi -= step;
      if (std::abs(step) < 1e-14) break;
    }
    const Eigen::Vector3d n(b_ * std::cos(phi), a_ * std::sin(phi), 0.0);
    return {point(phi), n.normalized(), 0};
  }
  Eigen::Vector3d lo() const override { return lift(c_) - Eigen::Vector3d(a_, b_, 0.0); }
  Eigen::Vector3d hi() const override { return lift(c_) + Eigen::Vector3d(a_, b_, 0.0); }

 private:
  Eigen::Vector3d point(double phi) const {
    return {c_.x() + a_ * std::cos(phi), c_.y() + b_ * std::sin(phi), 0.0};
  }
  Eigen::Vector2d c_;
  double a_, b_;
};

}  // namespace

std::unique_ptr<Shape> make_rectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                      const std::vector<std::string>& side_names) {
  if (!(lo.array() < hi.array()).all())
    throw InputError("a rectangle needs lo < hi in every coordinate");
  if (side_names.size() != 4) throw InputError("a rectangle has 4 side names");
  return std::make_unique<Rectangle>(lo, hi, side_names);
}

std::unique_ptr<Shape> make_ellipse(const Eigen::Vector2d& c, double a, double b,
                                    const std::string& name) {
  if (!(a > 0.0) || !(b > 0.0) || !std::isfinite(a) || !std::isfinite(b))
    throw InputError("the radii must be positive and finite");
  return std::make_unique<Ellipse>(c, a, b, name);
}

std::unique_ptr<Shape> make_polygon(const std::vector<Eigen::Vector2d>& vertices,
                                    const std::vector<std::string>& edge_names) {
  const std::size_t n = vertices.size();
  if (n < 3) throw InputError("a polygon needs at least 3 vertices, not " + std::to_string(n));
  if (edge_names.size() != 1 && edge_names.size() != n)
    throw InputError("a polygon has one name or one per edge (" + std::to_string(n) + "), not " +
                     std::to_string(edge_names.size()));
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_2> p;
  for (const auto& v : vertices) {
    if (!v.allFinite()) throw InputError("a polygon vertex is not finite");
    p.emplace_back(v.x(), v.y());
  }
  if (!CGAL::is_simple_2(p.begin(), p.end(), K()))
    throw InputError("the polygon crosses itself (or repeats a vertex): it must be simple");
  std::vector<Eigen::Vector2d> v = vertices;
  std::vector<std::string> names = edge_names.size() == 1 ? edge_names : std::vector<std::string>{};
  std::vector<int> piece_of(n, 0);
  if (edge_names.size() == n)  // one piece per distinct name
    for (std::size_t k = 0; k < n; ++k) {
      const auto at = std::find(names.begin(), names.end(), edge_names[k]);
      piece_of[k] = static_cast<int>(at - names.begin());
      if (at == names.end()) names.push_back(edge_names[k]);
    }
  if (CGAL::orientation_2(p.begin(), p.end(), K()) == CGAL::CLOCKWISE) {
    std::reverse(v.begin(), v.end());
    // Edge k ran from vertex k to k + 1; reversed, edge n-2-k runs back along it.
    std::vector<int> reversed(n);
    for (std::size_t k = 0; k < n; ++k) reversed[(2 * n - 2 - k) % n] = piece_of[k];
    piece_of = reversed;
  }
  return std::make_unique<Polygon>(std::move(v), std::move(piece_of), std::move(names));
}

}  // namespace meshfree
