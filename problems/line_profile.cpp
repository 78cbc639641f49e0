#include "problems/line_profile.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/errors.hpp"

namespace meshfree {

std::vector<double> LineProfile::sample(const Eigen::Ref<const Eigen::VectorXd>& f) const {
  std::vector<double> out(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) out[k] = (1.0 - w[k]) * f[lo[k]] + w[k] * f[hi[k]];
  return out;
}

LineProfile grid_line_profile(const NodeSet& nodes, int axis, double value) {
  if (nodes.dim() != 2) throw InputError("grid_line_profile: needs a 2D node set");
  LineProfile p;
  p.axis = axis;
  p.value = value;
  p.along = 1 - axis;
  const double tol = 1e-9 * std::max(1.0, std::abs(value));
  // Grid lines: node indices keyed by the fixed coordinate, then by the coordinate along.
  std::map<double, std::map<double, Index>> lines;
  for (Index i = 0; i < nodes.size(); ++i)
    lines[nodes.coord(i, axis)][nodes.coord(i, p.along)] = i;
  auto upper = lines.lower_bound(value - tol);
  if (upper == lines.end() || (upper == lines.begin() && upper->first > value + tol))
    throw InputError("profile line outside the node set");
  auto lower = upper;
  double weight = 0.0;
  if (std::abs(upper->first - value) > tol) {
    lower = std::prev(upper);
    weight = (value - lower->first) / (upper->first - lower->first);
  }
  for (const auto& [s, i] : lower->second) {
    auto match = upper->second.find(s);
    if (match == upper->second.end()) throw InputError("grid_line_profile: node set is not a tensor grid");
    p.s.push_back(s);
    p.lo.push_back(i);
    p.hi.push_back(match->second);
    p.w.push_back(weight);
  }
  return p;
}

std::vector<Index> diagonal_nodes(const NodeSet& nodes) {
  std::vector<Index> out;
  for (Index i = 0; i < nodes.size(); ++i) {
    bool on = true;
    for (int a = 1; a < nodes.dim(); ++a)
      on = on && std::abs(nodes.coord(i, a) - nodes.coord(i, 0)) < 1e-12;
    if (on) out.push_back(i);
  }
  std::sort(out.begin(), out.end(), [&](Index a, Index b) { return nodes.coord(a, 0) < nodes.coord(b, 0); });
  return out;
}

}  // namespace meshfree
