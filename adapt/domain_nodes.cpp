#include "adapt/domain_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "adapt/indexed_delaunay_2.hpp"
#include "core/common/errors.hpp"

namespace meshfree {

namespace {

using Kernel = cgal2::Kernel;
using Triangulation = cgal2::Delaunay;
using Vertex = Triangulation::Vertex_handle;
using Point = Kernel::Point_2;

// A node: its place, spacing, level and tag; `vertex` its triangulation vertex.
struct Node {
  Eigen::Vector2d x;
  double h = 0.0;
  int level = 0;
  BoundaryTag tag;
  Vertex vertex;
  int desired = 0;
};

}  // namespace

struct DomainNodes::Impl {
  std::shared_ptr<const Domain> domain;
  int max_levels = 0;
  std::vector<Node> nodes;  // generated first; the vertex info is the index here
  Triangulation t;

  void insert(Node n) {
    n.vertex = t.insert(Point(n.x.x(), n.x.y()));
    n.vertex->info() = nodes.size();
    nodes.push_back(std::move(n));
  }
  void renumber() {
    for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i].vertex->info() = i;
  }
  template <class F>
  void for_each_neighbour(const Node& n, F&& f) const {
    auto c = t.incident_vertices(n.vertex), done = c;
    if (c == nullptr) return;
    do {
      if (!t.is_infinite(c)) f(nodes[c->info()]);
    } while (++c != done);
  }
  // The node an edge's midpoint would be, if it may be one.
  std::optional<Node> midpoint(const Node& a, const Node& b) const;
};

std::optional<Node> DomainNodes::Impl::midpoint(const Node& a, const Node& b) const {
  Node m;
  m.level = std::max(a.level, b.level) + 1;
  m.h = 0.25 * (a.h + b.h);
  m.desired = m.level;
  const Eigen::Vector3d mid(0.5 * (a.x.x() + b.x.x()), 0.5 * (a.x.y() + b.x.y()), 0.0);
  const double edge = (a.x - b.x).norm();
  if (a.tag.part >= 0 && a.tag.part == b.tag.part) {
    const BoundaryPoint q = domain->nearest_on_part(a.tag.part, mid);
    if ((q.x - mid).norm() < 0.25 * edge) {  // along the part, not a chord across the domain
      m.x = q.x.head<2>();
      m.tag = a.tag;
      m.tag.normal = q.normal;
      m.tag.sides = 0;
    }
  }
  if (m.tag.part < 0) {
    if (!domain->contains(mid)) return std::nullopt;
    m.x = mid.head<2>();
    for (int p = 0; p < static_cast<int>(domain->part_names().size()); ++p)
      if (domain->distance_to_part(p, mid) < 0.5 * m.h) return std::nullopt;
  }
  const Vertex near = t.nearest_vertex(Point(m.x.x(), m.x.y()));
  if ((nodes[near->info()].x - m.x).norm() < 0.5 * m.h) return std::nullopt;
  return m;
}

DomainNodes::DomainNodes(std::shared_ptr<const Domain> domain, const NodeSet& generated,
                         int max_levels)
    : impl_(std::make_unique<Impl>()) {
  if (generated.dim() != 2 || domain->dim() != 2)
    throw InputError("the domain refinement takes 2D node sets");
  if (max_levels < 0 || max_levels > 12)
    throw InputError("max_levels = " + std::to_string(max_levels) + ": must be in [0, 12]");
  impl_->domain = std::move(domain);
  impl_->max_levels = max_levels;
  for (Index i = 0; i < generated.size(); ++i) {
    Node n;
    n.x = generated.point(i);
    n.h = generated.spacing(i);
    n.tag = generated.tag(i);
    impl_->insert(n);
  }
}

DomainNodes::~DomainNodes() = default;

Index DomainNodes::size() const { return static_cast<Index>(impl_->nodes.size()); }

NodeSet DomainNodes::node_set() const {
  NodeSet s(2);
  s.reserve(size());
  for (const Node& n : impl_->nodes) s.add(n.x, n.h, n.h * n.h, n.tag);
  return s;
}

std::vector<int> DomainNodes::levels() const {
  std::vector<int> out;
  for (const Node& n : impl_->nodes) out.push_back(n.level);
  return out;
}

DomainNodes::Change DomainNodes::adapt(const Eigen::Ref<const Eigen::VectorXd>& indicator,
                                       double refine_above, double coarsen_below) {
  Impl& m = *impl_;
  if (indicator.size() != size())
    throw RunError("DomainNodes::adapt: " + std::to_string(indicator.size()) +
                   " indicator values for " + std::to_string(size()) + " nodes");
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    Node& n = m.nodes[i];
    const double v = indicator[static_cast<Index>(i)];
    n.desired = std::clamp(n.level + (v > refine_above    ? 1
                                      : v < coarsen_below ? -1
                                                          : 0),
                           0, m.max_levels);
  }
  // Grading: at most one level between neighbours (each sweep lifts by one; max_levels bound).
  for (int sweep = 0; sweep <= m.max_levels; ++sweep) {
    bool changed = false;
    for (Node& n : m.nodes)
      m.for_each_neighbour(n, [&](const Node& o) {
        if (o.desired - 1 > n.desired) {
          n.desired = o.desired - 1;
          changed = true;
        }
      });
    if (!changed) break;
  }
  Change change;
  // Removal: inserted nodes finer than they ask for.
  std::vector<Node> kept;
  for (Node& n : m.nodes) {
    if (n.level > 0 && n.desired < n.level) {
      m.t.remove(n.vertex);
      ++change.removed;
    } else {
      kept.push_back(n);
    }
  }
  m.nodes = std::move(kept);
  m.renumber();
  // Insertion at the midpoints of edges whose ends ask for a finer level than the edge has.
  std::vector<Node> fresh;
  for (auto e = m.t.finite_edges_begin(); e != m.t.finite_edges_end(); ++e) {
    const Node& a = m.nodes[e->first->vertex(Triangulation::cw(e->second))->info()];
    const Node& b = m.nodes[e->first->vertex(Triangulation::ccw(e->second))->info()];
    if (std::max(a.level, b.level) + 1 > std::max(a.desired, b.desired)) continue;
    if (std::optional<Node> mid = m.midpoint(a, b)) fresh.push_back(*mid);
  }
  // In the order of their places, not of the triangulation's edges: the edge iterator's order is
  // not repeatable between runs (measured on the DFG channel with two threads: the same nodes in
  // another order from the second refinement on), and the operators' rounding follows the order.
  std::sort(fresh.begin(), fresh.end(), [](const Node& p, const Node& q) {
    return p.x.x() < q.x.x() || (p.x.x() == q.x.x() && p.x.y() < q.x.y());
  });
  for (Node& n : fresh) {
    const Vertex near = m.t.nearest_vertex(Point(n.x.x(), n.x.y()));
    if ((m.nodes[near->info()].x - n.x).norm() < 0.5 * n.h) continue;  // two edges' midpoints
    m.insert(std::move(n));
    ++change.inserted;
  }
  return change;
}

}  // namespace meshfree
