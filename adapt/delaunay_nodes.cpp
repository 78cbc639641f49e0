#include "adapt/delaunay_nodes.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <optional>
#include <string>

#include "adapt/box_nodes.hpp"
#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"

namespace meshfree {

namespace {

struct VertexInfo {
  int desired = 0;   // the level the indicator asks for (before grading)
  int graded = 0;    // after grading
  int before = -1;   // graded at the previous refinement round (-1: inserted since)
  Index index = -1;  // position in node_set() order
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// What differs between the 2D and the 3D triangulation: its types, the ends of its edges, a
// vertex's neighbours and the simplices with their measures.
template <int Dim>
struct Cgal;

template <>
struct Cgal<2> {
  using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
  using Triangulation =
      CGAL::Delaunay_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<VertexBase>>;
  using Vertex = Triangulation::Vertex_handle;
  using Point = Kernel::Point_2;
  static Point point(const std::array<double, 3>& k) { return Point(k[0], k[1]); }
  static Vertex insert_near(Triangulation& t, const Point& p, Vertex hint) {
    return hint == Vertex() ? t.insert(p) : t.insert(p, hint->face());
  }
  template <class F>
  static void for_each_edge(const Triangulation& t, F&& f) {
    for (auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e)
      f(e->first->vertex(Triangulation::cw(e->second)),
        e->first->vertex(Triangulation::ccw(e->second)));
  }
  template <class F>
  static void for_each_neighbour(const Triangulation& t, Vertex v, F&& f) {
    auto c = t.incident_vertices(v), done = c;
    if (c == nullptr) return;
    do {
      if (!t.is_infinite(c)) f(Vertex(c));
    } while (++c != done);
  }
  template <class F>
  static void for_each_simplex(const Triangulation& t, F&& f) {
    for (auto s = t.finite_faces_begin(); s != t.finite_faces_end(); ++s)
      f(std::abs(t.triangle(s).area()),
        std::array<Vertex, 3>{s->vertex(0), s->vertex(1), s->vertex(2)});
  }
};

template <>
struct Cgal<3> {
  using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<VertexInfo, Kernel>;
  using CellBase = CGAL::Delaunay_triangulation_cell_base_3<Kernel>;
  using Triangulation =
      CGAL::Delaunay_triangulation_3<Kernel,
                                     CGAL::Triangulation_data_structure_3<VertexBase, CellBase>>;
  using Vertex = Triangulation::Vertex_handle;
  using Point = Kernel::Point_3;
  static Point point(const std::array<double, 3>& k) { return Point(k[0], k[1], k[2]); }
  static Vertex insert_near(Triangulation& t, const Point& p, Vertex hint) {
    return hint == Vertex() ? t.insert(p) : t.insert(p, hint->cell());
  }
  template <class F>
  static void for_each_edge(const Triangulation& t, F&& f) {
    for (auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e)
      f(e->first->vertex(e->second), e->first->vertex(e->third));
  }
  template <class F>
  static void for_each_neighbour(const Triangulation& t, Vertex v, F&& f) {
    std::vector<Vertex> around;
    t.finite_adjacent_vertices(v, std::back_inserter(around));
    for (Vertex w : around) f(w);
  }
  template <class F>
  static void for_each_simplex(const Triangulation& t, F&& f) {
    for (auto s = t.finite_cells_begin(); s != t.finite_cells_end(); ++s)
      f(std::abs(t.tetrahedron(s).volume()),
        std::array<Vertex, 4>{s->vertex(0), s->vertex(1), s->vertex(2), s->vertex(3)});
  }
};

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

template <int Dim>
struct DelaunayNodes<Dim>::Impl {
  using C = Cgal<Dim>;
  using Vertex = typename C::Vertex;
  using Point = typename C::Point;
  typename C::Triangulation dt;
  long long extent = 0;  // the box is [0, extent]^Dim in finest units
  int max_levels = 0;
  std::vector<Vertex> order;  // node_set() order

  int level(const Point& p) const {
    int l = 0;
    for (int a = 0; a < Dim; ++a) l = std::max(l, axis_level(std::llround(p[a]), max_levels));
    return l;
  }

  // The triangulation of the current points, built afresh by inserting them in coordinate
  // order: a function of the point set alone. (Incremental removal and insertion leave one that
  // depends on the history and, through CGAL's address-ordered handle sets, on where the
  // allocator put the faces: lattice points are co-circular, so which Delaunay triangulation
  // results, and the volumes summed over it, changed from run to run.)
  // interruptible: a signal stops it (the triangulation then stays as it was); a restore, which
  // undoes an interrupted pass, is not.
  void rebuild(std::vector<std::pair<Point, VertexInfo>> pts, bool interruptible = false) {
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
      for (int k = Dim - 1; k >= 0; --k)
        if (a.first[k] != b.first[k]) return a.first[k] < b.first[k];
      return false;
    });
    typename C::Triangulation fresh;
    Vertex hint;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (interruptible && k % 256 == 0) throw_if_interrupted("the adaptation", -1, 0.0);
      hint = C::insert_near(fresh, pts[k].first, hint);
      hint->info() = pts[k].second;
    }
    dt.swap(fresh);
    reorder();
  }

  // Makes the triangulation the function of the point set that rebuild() gives, keeping each
  // vertex's levels (desired, graded). In 3D CGAL already keeps it so: its insertion and removal
  // break co-spherical ties by the symbolic perturbation of Devillers and Teillaud (in xyz order
  // of the points), which makes the Delaunay triangulation unique, whatever the history; only
  // the numbering is redone. CGAL's 2D triangulation has no such perturbation: rebuilt.
  void canonicalise() {
    if constexpr (Dim == 3) {
      reorder();
      return;
    }
    std::vector<std::pair<Point, VertexInfo>> pts;
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
      pts.emplace_back(v->point(), v->info());
    rebuild(std::move(pts), true);
  }

  void reorder() {
    order.clear();
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
      order.push_back(v);
    std::sort(order.begin(), order.end(), [](Vertex a, Vertex b) {
      for (int k = Dim - 1; k >= 0; --k)
        if (a->point()[k] != b->point()[k]) return a->point()[k] < b->point()[k];
      return false;
    });
    for (std::size_t i = 0; i < order.size(); ++i) order[i]->info().index = static_cast<Index>(i);
  }

  template <class F>
  void for_each_neighbour(Vertex v, F&& f) const {
    C::for_each_neighbour(dt, v, f);
  }

  // graded = desired raised until neighbours differ by at most one: the least such levels,
  // found by a work list from the vertices that can raise a neighbour (graded 2 and above; a
  // level only rises, at most to max_levels, so each vertex is listed at most max_levels times).
  void grade() {
    std::vector<Vertex> work;
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
      v->info().graded = v->info().desired;
      if (v->info().graded >= 2) work.push_back(v);
    }
    while (!work.empty()) {
      const Vertex v = work.back();
      work.pop_back();
      const int floor = v->info().graded - 1;
      for_each_neighbour(v, [&](Vertex w) {
        if (w->info().graded >= floor) return;
        w->info().graded = floor;
        if (floor >= 2) work.push_back(w);
      });
    }
  }

  // The midpoint of edge (a, b) when the graded levels ask to split it.
  std::optional<Point> split_point(Vertex a, Vertex b) const {
    std::array<double, 3> m{0.0, 0.0, 0.0};
    for (int k = 0; k < Dim; ++k) {
      const long long s = std::llround(a->point()[k] + b->point()[k]);
      if (s & 1LL) return std::nullopt;  // finer than the finest lattice
      m[k] = static_cast<double>(s / 2);
    }
    const Point p = C::point(m);
    if (level(p) <= std::max(a->info().graded, b->info().graded)) return p;
    return std::nullopt;
  }

  // Midpoints of the edges that the graded levels ask to split, in the order of the points.
  // first: every edge. Afterwards only the edges at a vertex inserted or regraded since the
  // previous round: any other edge was there then with the same levels at its ends, and was
  // either not asked for or split (a point inserted at an edge's midpoint removes the edge).
  std::vector<Point> split_points(bool first) const {
    std::vector<Point> out;
    auto add = [&](Vertex a, Vertex b) {
      if (const auto p = split_point(a, b)) out.push_back(*p);
    };
    if (first) {
      C::for_each_edge(dt, add);
    } else {
      for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
        if (v->info().graded != v->info().before)
          for_each_neighbour(v, [&](Vertex w) { add(v, w); });
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
      for (int k = Dim - 1; k >= 0; --k)
        if (a[k] != b[k]) return a[k] < b[k];
      return false;
    });
    out.erase(std::unique(out.begin(), out.end()), out.end());  // an edge seen from both ends
    return out;
  }
};

template <int Dim>
DelaunayNodes<Dim>::DelaunayNodes(int n, double lo, double hi, int max_levels)
    : impl_(std::make_unique<Impl>()), lo_(lo), h0_((hi - lo) / (n - 1)), max_levels_(max_levels) {
  require_param(n >= 3 && n <= (Dim == 2 ? 4097 : 257), "--n0", n,
                Dim == 2 ? "an integer in [3, 4097]" : "an integer in [3, 257]");
  require_param(max_levels >= 0 && max_levels <= 20, "--max-levels", max_levels,
                "an integer in [0, 20]");
  require_param(hi > lo, "domain upper bound", hi, "> the lower bound");
  impl_->max_levels = max_levels;
  const long long step = 1LL << max_levels;
  impl_->extent = step * (n - 1);
  std::vector<std::pair<typename Impl::Point, VertexInfo>> pts;
  const int nz = Dim == 3 ? n : 1;
  for (int l = 0; l < nz; ++l)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        pts.emplace_back(
            Cgal<Dim>::point({static_cast<double>(i * step), static_cast<double>(j * step),
                              static_cast<double>(l * step)}),
            VertexInfo{});
  impl_->rebuild(std::move(pts));
}

template <int Dim>
DelaunayNodes<Dim>::~DelaunayNodes() = default;

template <int Dim>
Index DelaunayNodes<Dim>::size() const {
  return static_cast<Index>(impl_->order.size());
}

template <int Dim>
double DelaunayNodes<Dim>::finest_spacing() const {
  return h0_ / static_cast<double>(1LL << max_levels_);
}

template <int Dim>
NodeSet DelaunayNodes<Dim>::node_set() const {
  const Impl& m = *impl_;
  const double unit = finest_spacing();
  // The barycentric dual volume of a vertex, summed exactly: in lattice units a simplex's
  // measure times Dim! is an integer (its determinant), so the sums do not depend on the order in
  // which CGAL lists the cells, which changes when the triangulation changes elsewhere (summed in
  // doubles, an unchanged node's volume and spacing moved in their last bits, and the operator
  // rows copied across an adaptation no longer equalled rows built afresh).
  const double factorial = Dim == 2 ? 2.0 : 6.0;
  std::vector<double> determinants(m.order.size(), 0.0);
  Cgal<Dim>::for_each_simplex(m.dt, [&](double measure, const auto& corners) {
    const double det = std::round(measure * factorial);
    for (const auto& v : corners) determinants[v->info().index] += det;
  });
  std::vector<double> volume(m.order.size());
  const double scale = std::pow(unit, Dim) / (factorial * (Dim + 1));
  for (std::size_t i = 0; i < volume.size(); ++i) volume[i] = determinants[i] * scale;
  Eigen::MatrixXd points(Dim, static_cast<Eigen::Index>(m.order.size()));
  for (std::size_t i = 0; i < m.order.size(); ++i)
    for (int a = 0; a < Dim; ++a)
      points(a, static_cast<Eigen::Index>(i)) = lo_ + m.order[i]->point()[a] * unit;
  // Lattice coordinates are exact, so the sides are recognised exactly.
  return box_node_set(points, volume, lo_, lo_ + static_cast<double>(m.extent) * unit);
}

template <int Dim>
std::vector<int> DelaunayNodes<Dim>::levels() const {
  std::vector<int> out;
  for (const auto& v : impl_->order) out.push_back(impl_->level(v->point()));
  return out;
}

template <int Dim>
std::vector<std::vector<Index>> DelaunayNodes<Dim>::neighbours() const {
  std::vector<std::vector<Index>> out(impl_->order.size());
  for (const auto& v : impl_->order)
    impl_->for_each_neighbour(
        v, [&](const auto& w) { out[v->info().index].push_back(w->info().index); });
  for (auto& row : out) std::sort(row.begin(), row.end());
  return out;
}

template <int Dim>
std::vector<std::vector<Index>> DelaunayNodes<Dim>::simplices() const {
  std::vector<std::vector<Index>> out;
  Cgal<Dim>::for_each_simplex(impl_->dt, [&](double, const auto& corners) {
    std::vector<Index> s;
    for (const auto& v : corners) s.push_back(v->info().index);
    std::sort(s.begin(), s.end());
    out.push_back(std::move(s));
  });
  std::sort(out.begin(), out.end());
  return out;
}

template <int Dim>
typename DelaunayNodes<Dim>::Change DelaunayNodes<Dim>::adapt(
    const Eigen::Ref<const Eigen::VectorXd>& indicator, const AdaptParams& params) {
  using Vertex = typename Impl::Vertex;
  params.validate();
  Impl& m = *impl_;
  if (indicator.size() != size())
    throw InputError("DelaunayNodes::adapt: indicator has " + std::to_string(indicator.size()) +
                     " values for " + std::to_string(size()) + " nodes");
  Change change;
  // 1. Desired levels from the indicator, graded.
  for (Vertex v : m.order) {
    const int own = m.level(v->point());
    const double ind = indicator[v->info().index];
    int want = own;
    const double low = params.threshold * params.coarsen_fraction;
    if (params.direct_levels) {
      // log4 clamped to the level range before the conversion to int (an indicator of 0 or 1e300).
      if (ind > params.threshold)
        want = own + static_cast<int>(std::ceil(
                         std::min(40.0, std::log(ind / params.threshold) / std::log(4.0))));
      else if (ind < low)
        want = ind > 0.0 ? own + static_cast<int>(std::floor(
                                     std::max(-40.0, std::log(ind / low) / std::log(4.0))))
                         : 0;
    } else if (ind > params.threshold) {
      want = own + 1;
    } else if (ind < low) {
      want = own - 1;
    }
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
  if (change.removed > 0)
    m.canonicalise();  // the edges split below must not depend on the removal's history
  // 3. Refine: split edges until the graded levels are met (each round inserts lattice points
  //    of bounded level, so this ends).
  for (int round = 0; round < 4 * (max_levels_ + 1); ++round) {
    m.grade();
    const std::vector<typename Impl::Point> pts = m.split_points(round == 0);
    if (pts.empty()) break;
    for (auto v = m.dt.finite_vertices_begin(); v != m.dt.finite_vertices_end(); ++v)
      v->info().before = v->info().graded;
    const double after = double(m.dt.number_of_vertices()) + double(pts.size());
    if (params.max_nodes > 0 && after > double(params.max_nodes))
      throw RunError("adaptation stopped: refining would take the node set from " +
                     std::to_string(m.dt.number_of_vertices()) + " to " +
                     std::to_string(static_cast<long long>(after)) +
                     " nodes, beyond its bound of " + std::to_string(params.max_nodes) + " (" +
                     params.max_nodes_reason + "); raise --threshold or lower --max-levels");
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (k % 64 == 0) throw_if_interrupted("the adaptation", -1, 0.0);  // flips can be slow
      const auto& p = pts[k];
      const std::size_t before = m.dt.number_of_vertices();
      const Vertex v = m.dt.insert(p);
      if (m.dt.number_of_vertices() == before)
        throw RunError("DelaunayNodes::adapt: a midpoint coincides with an existing node");
      v->info().desired = m.level(p);
      ++change.inserted;
    }
  }
  if (change.inserted + change.removed > 0) m.canonicalise();
  return change;
}

template <int Dim>
Eigen::MatrixXd DelaunayNodes<Dim>::lattice_points() const {
  Eigen::MatrixXd out(Dim, static_cast<Eigen::Index>(impl_->order.size()));
  for (std::size_t i = 0; i < impl_->order.size(); ++i)
    for (int a = 0; a < Dim; ++a)
      out(a, static_cast<Eigen::Index>(i)) = impl_->order[i]->point()[a];
  return out;
}

template <int Dim>
void DelaunayNodes<Dim>::restore(const Eigen::MatrixXd& points) {
  bool ok = points.rows() == Dim && points.cols() >= (1 << Dim);
  std::vector<std::pair<typename Impl::Point, VertexInfo>> pts;
  for (Eigen::Index i = 0; ok && i < points.cols(); ++i) {
    std::array<double, 3> c{0.0, 0.0, 0.0};
    for (int a = 0; a < Dim; ++a) {
      c[a] = points(a, i);
      ok = ok && c[a] >= 0.0 && c[a] <= static_cast<double>(impl_->extent) &&
           c[a] == std::round(c[a]);
    }
    pts.emplace_back(Cgal<Dim>::point(c), VertexInfo{});
  }
  if (!ok)
    throw InputError(
        "invalid parameter --restart: the checkpoint's nodes are not a lattice layout of this "
        "domain "
        "(--n0, --max-levels)");
  impl_->rebuild(pts);
}

template class DelaunayNodes<2>;
template class DelaunayNodes<3>;

}  // namespace meshfree
