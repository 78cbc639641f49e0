#include "adapt/spacing_layout.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "adapt/box_nodes.hpp"
#include "adapt/indexed_delaunay_2.hpp"
#include "core/common/errors.hpp"

namespace meshfree {

namespace {

using cgal2::Delaunay;
using cgal2::Kernel;

double checked_h(const SpacingFunction& h, double x, double y, double floor) {
  const double v = h(x, y);
  if (!(v >= floor) || !std::isfinite(v))
    throw InputError("spacing function h(" + std::to_string(x) + ", " + std::to_string(y) + ") = " +
                     std::to_string(v) + ": must be finite and >= " + std::to_string(floor));
  return v;
}

// Points from a to b (both included) spaced by h: equal steps of the integral of 1/h.
void side_points(const SpacingFunction& h, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 double floor, std::vector<Eigen::Vector2d>& out) {
  const int fine = 4000;
  std::vector<double> cum(fine + 1, 0.0);
  const double len = (b - a).norm();
  for (int k = 0; k < fine; ++k) {
    const Eigen::Vector2d m = a + (b - a) * ((k + 0.5) / fine);
    cum[k + 1] = cum[k] + len / fine / checked_h(h, m.x(), m.y(), floor);
  }
  const int steps = std::max(1, static_cast<int>(std::lround(cum[fine])));
  out.push_back(a);
  for (int s = 1; s < steps; ++s) {
    const double target = cum[fine] * s / steps;
    const int k = static_cast<int>(std::lower_bound(cum.begin(), cum.end(), target) - cum.begin());
    const double frac =
        (k == 0) ? 0.0 : (k - 1 + (target - cum[k - 1]) / (cum[k] - cum[k - 1])) / fine;
    out.push_back(a + (b - a) * frac);
  }
}

}  // namespace

NodeSet spacing_function_layout(const SpacingFunction& h, double lo, double hi) {
  require_param(hi > lo, "spacing layout upper bound", hi, "> the lower bound");
  const double width = hi - lo, floor = width / 2000.0;
  // 1. Side nodes, counter-clockwise from (lo, lo); each side adds its start corner.
  std::vector<Eigen::Vector2d> points;
  const Eigen::Vector2d c[4] = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
  for (int s = 0; s < 4; ++s) side_points(h, c[s], c[(s + 1) % 4], floor, points);

  // 2. The sweep: potential positions start on the bottom side, finer than the smallest h there.
  double h_min = 1e300;
  for (int j = 0; j <= 100; ++j)
    for (int i = 0; i <= 100; ++i)
      h_min = std::min(h_min, checked_h(h, lo + width * i / 100, lo + width * j / 100, floor));
  const int n_pdp = static_cast<int>(std::ceil(width / (0.2 * h_min))) + 1;
  std::vector<Eigen::Vector2d> pdp(n_pdp);
  for (int k = 0; k < n_pdp; ++k)  // a tiny deterministic ripple breaks the ties of a flat front
    pdp[k] = {lo + width * k / (n_pdp - 1), lo + 1e-4 * h_min * std::sin(7.0 * k)};
  std::vector<Eigen::Vector2d> interior;
  while (!pdp.empty()) {
    std::size_t i = 0;
    for (std::size_t k = 1; k < pdp.size(); ++k)
      if (pdp[k].y() < pdp[i].y()) i = k;
    const Eigen::Vector2d p = pdp[i];
    if (p.y() > hi) break;
    const double r = checked_h(h, std::clamp(p.x(), lo, hi), std::clamp(p.y(), lo, hi), floor);
    interior.push_back(p);
    std::size_t left = i, right = i;
    while (left > 0 && (pdp[left - 1] - p).norm() < r) --left;
    while (right + 1 < pdp.size() && (pdp[right + 1] - p).norm() < r) ++right;
    double a_left = std::numbers::pi, a_right = 0.0;
    if (left > 0) a_left = std::atan2(pdp[left - 1].y() - p.y(), pdp[left - 1].x() - p.x());
    if (right + 1 < pdp.size())
      a_right = std::atan2(pdp[right + 1].y() - p.y(), pdp[right + 1].x() - p.x());
    if (a_left < 0.0) a_left += 2.0 * std::numbers::pi;  // the left neighbour below p
    if (a_right > a_left) a_right = 0.0, a_left = std::numbers::pi;
    std::vector<Eigen::Vector2d> fresh;
    for (int k = 1; k <= 5; ++k) {
      const double a = a_left - (a_left - a_right) * k / 6.0;
      const Eigen::Vector2d q = p + r * Eigen::Vector2d(std::cos(a), std::sin(a));
      if (q.x() >= lo && q.x() <= hi) fresh.push_back(q);
    }
    pdp.erase(pdp.begin() + static_cast<std::ptrdiff_t>(left),
              pdp.begin() + static_cast<std::ptrdiff_t>(right + 1));
    pdp.insert(pdp.begin() + static_cast<std::ptrdiff_t>(left), fresh.begin(), fresh.end());
  }
  for (const Eigen::Vector2d& p : interior) {
    const double d = std::min({p.x() - lo, hi - p.x(), p.y() - lo, hi - p.y()});
    if (d > 0.5 * checked_h(h, std::clamp(p.x(), lo, hi), std::clamp(p.y(), lo, hi), floor))
      points.push_back(p);
  }

  // 3. Dual areas from the Delaunay triangulation of all nodes.
  std::vector<std::pair<Kernel::Point_2, std::size_t>> pts;
  for (std::size_t k = 0; k < points.size(); ++k)
    pts.push_back({Kernel::Point_2(points[k].x(), points[k].y()), k});
  Delaunay dt(pts.begin(), pts.end());
  if (dt.number_of_vertices() != points.size())
    throw RunError("spacing_function_layout: coincident nodes (" +
                   std::to_string(points.size() - dt.number_of_vertices()) + ")");
  std::vector<double> area(points.size(), 0.0);
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const double a = std::abs(dt.triangle(f).area()) / 3.0;
    for (int k = 0; k < 3; ++k) area[f->vertex(k)->info()] += a;
  }
  Eigen::MatrixXd xy(2, static_cast<Eigen::Index>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k) xy.col(static_cast<Eigen::Index>(k)) = points[k];
  return box_node_set(xy, area, lo, hi, 1e-12 * width);
}

}  // namespace meshfree
