#include "core/stencils.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace meshfree {

void WeightEngine::prepare(const NodeSet&, const Stencils&) {}

Index Stencils::min_size() const {
  Index m = size() ? offsets[1] - offsets[0] : 0;
  for (Index i = 0; i < size(); ++i) m = std::min<Index>(m, offsets[i + 1] - offsets[i]);
  return m;
}

Index Stencils::max_size() const {
  Index m = 0;
  for (Index i = 0; i < size(); ++i) m = std::max<Index>(m, offsets[i + 1] - offsets[i]);
  return m;
}

double Stencils::mean_size() const {
  return size() ? static_cast<double>(indices.size()) / size() : 0.0;
}

namespace {

// The stencil of node i by the engine's rule (ascending node-set indices), and how it was
// searched: the distance within which every search looked (a node farther away cannot change
// it), and whether a k-nearest search had to pick among equidistant nodes.
std::vector<Index> stencil_of(const NodeSet& nodes, const NeighbourSearch& search, const WeightEngine& engine, Index i,
                              RowSearch& searched) {
  double& reach = searched.reach;
  const StencilRule rule = engine.stencil_rule(nodes, i);
  auto farthest = [&](const std::vector<Index>& row) {
    double far = 0.0;
    for (Index j : row) far = std::max(far, (nodes.point(j) - nodes.point(i)).norm());
    return far;
  };
  auto within = [&](double r) {
    reach = std::max(reach, r * (1.0 + 1e-9));  // within's own widening, and some
    return search.within(nodes.point_data(i), r);
  };
  auto nearest = [&](Index k) {
    bool tied = false;
    std::vector<Index> row = search.nearest(nodes.point_data(i), k, &tied);
    reach = std::max(reach, farthest(row) * (1.0 + 1e-9));
    searched.tied = searched.tied || tied;
    return row;
  };
  searched = RowSearch{};
  double radius = rule.radius;
  std::vector<Index> row = within(radius);
  bool capped = false;
  if (rule.min_nodes > 0 && static_cast<Index>(row.size()) < rule.min_nodes) {
    row = nearest(rule.min_nodes);
    if (rule.widen > 0.0 && !row.empty()) {
      radius = rule.widen * farthest(row);
      row = within(radius);
    }
  } else if (rule.max_nodes > 0 && static_cast<Index>(row.size()) > rule.max_nodes) {
    row = nearest(rule.max_nodes);
    capped = true;
  }
  // Growth where the engine cannot use the stencil: a 1.25 times wider radius, or, for a
  // stencil capped at the nearest max_nodes, 1.25 times as many nearest nodes.
  for (int grow = 0; grow < WeightEngine::kMaxStencilGrowth && static_cast<Index>(row.size()) >= rule.required_nodes &&
                     !engine.stencil_acceptable(nodes, i, row);
       ++grow) {
    if (capped) {
      row = nearest(static_cast<Index>(std::ceil(1.25 * row.size())));
    } else {
      radius *= 1.25;
      row = within(radius);
    }
  }
  std::sort(row.begin(), row.end());
  return row;
}

}  // namespace

Stencils build_stencils(const NodeSet& nodes, const NeighbourSearch& search, const WeightEngine& engine) {
  std::vector<Index> all(static_cast<std::size_t>(nodes.size()));
  for (Index i = 0; i < nodes.size(); ++i) all[i] = i;
  return build_stencils(nodes, search, engine, all);
}

Stencils build_stencils(const NodeSet& nodes, const NeighbourSearch& search, const WeightEngine& engine,
                        std::span<const Index> which, std::vector<RowSearch>* searched) {
  if (&search.nodes() != &nodes) throw RunError("build_stencils: search built on another node set");
  const Index n = static_cast<Index>(which.size());
  std::vector<std::vector<Index>> rows(n);
  if (searched) searched->assign(static_cast<std::size_t>(n), RowSearch{});
  Index bad_node = -1;
  Index bad_count = 0, bad_required = 0;
#pragma omp parallel for schedule(dynamic, 256)
  for (Index r = 0; r < n; ++r) {
    const Index i = which[r];
    RowSearch row_search;
    std::vector<Index> row = stencil_of(nodes, search, engine, i, row_search);
    if (searched) (*searched)[r] = row_search;
    const Index required = engine.stencil_rule(nodes, i).required_nodes;
    if (static_cast<Index>(row.size()) < required) {
#pragma omp critical(stencil_error)
      if (bad_node < 0 || i < bad_node) {
        bad_node = i;
        bad_count = static_cast<Index>(row.size());
        bad_required = required;
      }
    }
    rows[r] = std::move(row);
  }
  if (bad_node >= 0) {
    std::ostringstream msg;
    msg << "invalid parameter " << engine.radius_parameter() << " = "
        << engine.radius_parameter_value() << ": support radius too small for " << engine.name()
        << " (node " << bad_node << " has " << bad_count << " stencil node(s), needs at least "
        << bad_required << "); increase " << engine.radius_parameter();
    throw InputError(msg.str());
  }
  Stencils s;
  s.version = nodes.version();
  s.offsets.resize(n + 1, 0);
  for (Index i = 0; i < n; ++i) s.offsets[i + 1] = s.offsets[i] + static_cast<int>(rows[i].size());
  s.indices.resize(s.offsets[n]);
  for (Index i = 0; i < n; ++i) std::copy(rows[i].begin(), rows[i].end(), s.indices.begin() + s.offsets[i]);
  return s;
}

}  // namespace meshfree
