#include "core/weights/stencils.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"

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
std::vector<Index> stencil_of(const NodeSet& nodes, const NeighbourSearch& search,
                              const WeightEngine& engine, Index i, RowSearch& searched) {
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
    searched.widened = true;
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
  for (int grow = 0; grow < WeightEngine::kMaxStencilGrowth &&
                     static_cast<Index>(row.size()) >= rule.required_nodes &&
                     !engine.stencil_acceptable(nodes, i, row);
       ++grow) {
    searched.widened = true;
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

Stencils build_stencils(const NodeSet& nodes, const NeighbourSearch& search,
                        const WeightEngine& engine) {
  std::vector<Index> all(static_cast<std::size_t>(nodes.size()));
  for (Index i = 0; i < nodes.size(); ++i) all[i] = i;
  std::vector<RowSearch> searched;
  Stencils s = build_stencils(nodes, search, engine, all, &searched);
  s.searched = std::move(searched);
  return s;
}

namespace {

// Everything a node carries besides its index, compared exactly.
bool same_node(const NodeSet& a, Index i, const NodeSet& b, Index j) {
  if (a.spacing(i) != b.spacing(j) || a.volume(i) != b.volume(j)) return false;
  for (int k = 0; k < a.dim(); ++k)
    if (a.coord(i, k) != b.coord(j, k) || a.axis_spacing(i, k) != b.axis_spacing(j, k))
      return false;
  const BoundaryTag &s = a.tag(i), &t = b.tag(j);
  return s.kind == t.kind && s.value == t.value && s.normal == t.normal && s.sides == t.sides;
}

}  // namespace

Stencils rebuild_stencils(const NodeSet& nodes, const NeighbourSearch& search,
                          const WeightEngine& engine, const NodeSet& old,
                          const Stencils& old_stencils, std::span<const Index> old_of_new,
                          std::vector<char>* kept) {
  const Index n = nodes.size();
  if (kept) kept->assign(static_cast<std::size_t>(n), 0);
  if (static_cast<Index>(old_of_new.size()) != n)
    throw RunError("rebuild_stencils: old_of_new has " + std::to_string(old_of_new.size()) +
                   " entries for " + std::to_string(n) + " nodes");
  // Rules that read the whole set (GSPH's tensor-grid form, anisotropic kernels) may change
  // every row: then every row is searched.
  if (old_stencils.size() != old.size() || old_stencils.version != old.version() ||
      old_stencils.searched.size() != static_cast<std::size_t>(old.size()) ||
      old_stencils.active_rows() != old.size() || old.dim() != nodes.dim() ||
      old.is_tensor_grid() != nodes.is_tensor_grid() ||
      old.has_anisotropic_spacing() != nodes.has_anisotropic_spacing())
    return build_stencils(nodes, search, engine);
  std::vector<Index> new_of_old(static_cast<std::size_t>(old.size()), -1);
  std::vector<char> same(static_cast<std::size_t>(n), 0);
  for (Index i = 0; i < n; ++i) {
    const Index j = old_of_new[i];
    if (j < 0) continue;
    if (j >= old.size() || new_of_old[j] >= 0)
      throw RunError("rebuild_stencils: old_of_new is not a one-to-one map into the old node set");
    new_of_old[j] = i;
    same[i] = same_node(nodes, i, old, j);
  }
  // The changed places: new or changed nodes, and old nodes that are gone or changed.
  NodeSet changed(nodes.dim());
  for (Index i = 0; i < n; ++i)
    if (!same[i]) changed.add(nodes.point(i), 1.0, 1.0);
  for (Index j = 0; j < old.size(); ++j)
    if (new_of_old[j] < 0 || !same[new_of_old[j]]) changed.add(old.point(j), 1.0, 1.0);
  const std::unique_ptr<NeighbourSearch> near_change =
      changed.size() ? std::make_unique<NeighbourSearch>(changed) : nullptr;
  // Keep row i (old row j) when nothing changed within the old row's reach.
  std::vector<char> keep(static_cast<std::size_t>(n), 0);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (!same[i]) continue;
    const RowSearch& how = old_stencils.searched[old_of_new[i]];
    if (how.tied) continue;
    if (near_change) {
      const std::vector<Index> c = near_change->nearest(nodes.point_data(i), 1);
      if (!c.empty() && (changed.point(c[0]) - nodes.point(i)).norm() <= how.reach) continue;
    }
    keep[i] = 1;
  }
  std::vector<Index> fresh;
  for (Index i = 0; i < n; ++i)
    if (!keep[i]) fresh.push_back(i);
  std::vector<RowSearch> fresh_searched;
  const Stencils computed = build_stencils(nodes, search, engine, fresh, &fresh_searched);
  // Assemble: kept rows from the old stencils (members renumbered, ascending), the others computed.
  std::vector<std::vector<Index>> rows(static_cast<std::size_t>(n));
  Stencils s;
  s.version = nodes.version();
  s.searched.resize(static_cast<std::size_t>(n));
  for (std::size_t r = 0; r < fresh.size(); ++r) {
    const auto st = computed.of(static_cast<Index>(r));
    rows[fresh[r]].assign(st.begin(), st.end());
    s.searched[fresh[r]] = fresh_searched[r];
  }
  bool complete = true;
#pragma omp parallel for schedule(static) reduction(&& : complete)
  for (Index i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    const Index j = old_of_new[i];
    std::vector<Index>& row = rows[i];
    for (Index m : old_stencils.of(j)) {
      complete = complete && new_of_old[m] >= 0;  // within the reach, so unchanged
      row.push_back(new_of_old[m]);
    }
    std::sort(row.begin(), row.end());
    s.searched[i] = old_stencils.searched[j];
  }
  if (!complete) throw RunError("rebuild_stencils: a kept row lost a member");
  s.offsets.resize(static_cast<std::size_t>(n) + 1, 0);
  for (Index i = 0; i < n; ++i) s.offsets[i + 1] = s.offsets[i] + static_cast<int>(rows[i].size());
  s.indices.resize(static_cast<std::size_t>(s.offsets[n]));
  for (Index i = 0; i < n; ++i)
    std::copy(rows[i].begin(), rows[i].end(), s.indices.begin() + s.offsets[i]);
  if (kept) *kept = std::move(keep);
  return s;
}

Stencils build_stencils(const NodeSet& nodes, const NeighbourSearch& search,
                        const WeightEngine& engine, std::span<const Index> which,
                        std::vector<RowSearch>* searched) {
  if (&search.nodes() != &nodes) throw RunError("build_stencils: search built on another node set");
  const Index n = static_cast<Index>(which.size());
  std::vector<std::vector<Index>> rows(n);
  if (searched) searched->assign(static_cast<std::size_t>(n), RowSearch{});
  Index bad_node = -1;
  Index bad_count = 0, bad_required = 0;
#pragma omp parallel for schedule(dynamic, 256)
  for (Index r = 0; r < n; ++r) {
    if (interrupt_signal() != 0) continue;  // a signal: the rows left are skipped, then it throws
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
  throw_if_interrupted("the stencil search", -1, 0.0);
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
  for (Index i = 0; i < n; ++i)
    std::copy(rows[i].begin(), rows[i].end(), s.indices.begin() + s.offsets[i]);
  return s;
}

}  // namespace meshfree
