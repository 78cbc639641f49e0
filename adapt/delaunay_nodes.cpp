#include "adapt/delaunay_nodes.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "adapt/box_nodes.hpp"
#include "core/errors.hpp"

namespace meshfree {

namespace {

struct VertexInfo {
  int desired = 0;  // the level the indicator asks for (before grading)
  int graded = 0;   // after grading
  Index index = -1; // position in node_set() order
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Vertex = Delaunay::Vertex_handle;
using Point = Kernel::Point_2;

// Coordinates are integers in units of the finest spacing, held exactly in doubles, so that
// midpoints and lattice levels are exact.
int axis_level(long long k, int max_levels) {
  if (k == 0) return 0;
  int zeros = 0;
  while (zeros < max_levels && (k & 1LL) == 0) {
    k >>= 1;
    ++zeros;
  }
  return max_levels - zeros;
}

}  // namespace

struct DelaunayNodes2d::Impl {
  Delaunay dt;
  long long extent = 0;  // the square is [0, extent]^2 in finest units
  int max_levels = 0;
  std::vector<Vertex> order;  // node_set() order

  int level(const Point& p) const {
    return std::max(axis_level(std::llround(p.x()), max_levels), axis_level(std::llround(p.y()), max_levels));
  }
  bool on_boundary(const Point& p) const {
    return p.x() == 0.0 || p.y() == 0.0 || p.x() == static_cast<double>(extent) ||
           p.y() == static_cast<double>(extent);
  }

  void reorder() {
    order.clear();
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) order.push_back(v);
    std::sort(order.begin(), order.end(), [](Vertex a, Vertex b) {
      return a->point().y() < b->point().y() || (a->point().y() == b->point().y() && a->point().x() < b->point().x());
    });
    for (std::size_t i = 0; i < order.size(); ++i) order[i]->info().index = static_cast<Index>(i);
  }

  template <class F>
  void for_each_neighbour(Vertex v, F&& f) const {
    auto c = dt.incident_vertices(v), done = c;
    if (c == nullptr) return;
    do {
      if (!dt.is_infinite(c)) f(Vertex(c));
    } while (++c != done);
  }

  // graded = desired raised until neighbours differ by at most one.
  void grade() {
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) v->info().graded = v->info().desired;
    for (bool changed = true; changed;) {
      changed = false;
      for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
        int need = v->info().graded;
        for_each_neighbour(v, [&](Vertex w) { need = std::max(need, w->info().graded - 1); });
        if (need > v->info().graded) {
          v->info().graded = need;
          changed = true;
        }
      }
    }
  }

  // Midpoints of the edges that the graded levels ask to split.
  std::vector<Point> split_points() const {
    std::vector<Point> out;
    for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
      const Vertex a = e->first->vertex(Delaunay::cw(e->second));
      const Vertex b = e->first->vertex(Delaunay::ccw(e->second));
      const long long sx = std::llround(a->point().x() + b->point().x());
      const long long sy = std::llround(a->point().y() + b->point().y());
      if ((sx & 1LL) || (sy & 1LL)) continue;  // finer than the finest lattice
      const Point m(static_cast<double>(sx / 2), static_cast<double>(sy / 2));
      if (level(m) <= std::max(a->info().graded, b->info().graded)) out.push_back(m);
    }
    return out;
  }
};

DelaunayNodes2d::DelaunayNodes2d(int n, double lo, double hi, int max_levels)
    : impl_(std::make_unique<Impl>()), lo_(lo), h0_((hi - lo) / (n - 1)), max_levels_(max_levels) {
  require_param(n >= 3 && n <= 4097, "--n0", n, "an integer in [3, 4097]");
  require_param(max_levels >= 0 && max_levels <= 20, "--max-levels", max_levels, "an integer in [0, 20]");
  require_param(hi > lo, "domain upper bound", hi, "> the lower bound");
  impl_->max_levels = max_levels;
  const long long step = 1LL << max_levels;
  impl_->extent = step * (n - 1);
  std::vector<std::pair<Point, VertexInfo>> pts;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) pts.push_back({Point(static_cast<double>(i * step), static_cast<double>(j * step)), {}});
  impl_->dt.insert(pts.begin(), pts.end());
  impl_->reorder();
}

DelaunayNodes2d::~DelaunayNodes2d() = default;

Index DelaunayNodes2d::size() const { return static_cast<Index>(impl_->order.size()); }

double DelaunayNodes2d::finest_spacing() const { return h0_ / static_cast<double>(1LL << max_levels_); }

NodeSet DelaunayNodes2d::node_set() const {
  const Impl& m = *impl_;
  const double unit = finest_spacing();
  std::vector<double> area(m.order.size(), 0.0);
  for (auto f = m.dt.finite_faces_begin(); f != m.dt.finite_faces_end(); ++f) {
    const double a = std::abs(m.dt.triangle(f).area()) * unit * unit / 3.0;
    for (int k = 0; k < 3; ++k) area[f->vertex(k)->info().index] += a;
  }
  std::vector<Eigen::Vector2d> points;
  points.reserve(m.order.size());
  for (Vertex v : m.order) points.emplace_back(lo_ + v->point().x() * unit, lo_ + v->point().y() * unit);
  // Lattice coordinates are exact, so the sides are recognised exactly.
  return box_node_set(points, area, lo_, lo_ + static_cast<double>(m.extent) * unit);
}

std::vector<int> DelaunayNodes2d::levels() const {
  std::vector<int> out;
  for (Vertex v : impl_->order) out.push_back(impl_->level(v->point()));
  return out;
}

std::vector<std::vector<Index>> DelaunayNodes2d::neighbours() const {
  std::vector<std::vector<Index>> out(impl_->order.size());
  for (Vertex v : impl_->order)
    impl_->for_each_neighbour(v, [&](Vertex w) { out[v->info().index].push_back(w->info().index); });
  for (auto& row : out) std::sort(row.begin(), row.end());
  return out;
}

DelaunayNodes2d::Change DelaunayNodes2d::adapt(const Eigen::Ref<const Eigen::VectorXd>& indicator,
                                               const AdaptParams& params) {
  params.validate();
  Impl& m = *impl_;
  if (indicator.size() != size())
    throw InputError("DelaunayNodes2d::adapt: indicator has " + std::to_string(indicator.size()) +
                     " values for " + std::to_string(size()) + " nodes");
  Change change;
  // 1. Desired levels from the indicator, graded.
  for (Vertex v : m.order) {
    const int own = m.level(v->point());
    const double ind = indicator[v->info().index];
    int want = own;
    if (ind > params.threshold) want = own + 1;
    else if (ind < params.threshold * params.coarsen_fraction) want = own - 1;
    v->info().desired = std::clamp(want, 0, std::min(params.max_levels, max_levels_));
  }
  m.grade();
  // 2. Coarsen: vertices finer than every graded level around them go.
  std::vector<Vertex> doomed;
  for (Vertex v : m.order) {
    const int own = m.level(v->point());
    if (own == 0) continue;
    int around = v->info().graded;
    m.for_each_neighbour(v, [&](Vertex w) { around = std::max(around, w->info().graded); });
    if (own > around) doomed.push_back(v);
  }
  for (Vertex v : doomed) m.dt.remove(v);
  change.removed = static_cast<int>(doomed.size());
  // 3. Refine: split edges until the graded levels are met (each round inserts lattice points
  //    of bounded level, so this ends).
  for (int round = 0; round < 4 * (max_levels_ + 1); ++round) {
    m.grade();
    const std::vector<Point> pts = m.split_points();
    if (pts.empty()) break;
    for (const Point& p : pts) {
      const std::size_t before = m.dt.number_of_vertices();
      const Vertex v = m.dt.insert(p);
      if (m.dt.number_of_vertices() == before)
        throw RunError("DelaunayNodes2d::adapt: midpoint (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                       ") coincides with an existing node");
      v->info().desired = m.level(p);
      ++change.inserted;
    }
  }
  m.reorder();
  return change;
}

}  // namespace meshfree
