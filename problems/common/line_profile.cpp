#include "problems/common/line_profile.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/common/errors.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/operators/rbf_interpolation.hpp"

namespace meshfree {

std::vector<double> LineProfile::sample(const Eigen::Ref<const Eigen::VectorXd>& f) const {
  if (interpolation.rows() > 0) {
    const Eigen::VectorXd v = interpolation * f;
    return {v.data(), v.data() + v.size()};
  }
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
  for (Index i = 0; i < nodes.size(); ++i) lines[nodes.coord(i, axis)][nodes.coord(i, p.along)] = i;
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
    if (match == upper->second.end())
      throw InputError("grid_line_profile: node set is not a tensor grid");
    p.s.push_back(s);
    p.lo.push_back(i);
    p.hi.push_back(match->second);
    p.w.push_back(weight);
  }
  return p;
}

LineProfile scattered_line_profile(const NodeSet& nodes, int axis, double value, int count,
                                   double lo, double hi) {
  if (nodes.dim() != 2) throw InputError("scattered_line_profile: needs a 2D node set");
  require_param(count >= 2, "profile points", count, ">= 2");
  LineProfile p;
  p.axis = axis;
  p.value = value;
  p.along = 1 - axis;
  Eigen::MatrixXd pts(2, count);
  for (int k = 0; k < count; ++k) {
    const double s = lo + (hi - lo) * k / (count - 1);
    p.s.push_back(s);
    pts(axis, k) = value;
    pts(p.along, k) = s;
  }
  p.interpolation = rbf_interpolation_matrix(nodes, pts, 3);
  return p;
}

std::vector<double> interpolate_profile(const std::vector<double>& s, const std::vector<double>& f,
                                        const std::vector<double>& q) {
  if (s.size() != f.size() || s.size() < 2)
    throw InputError("interpolate_profile: needs matching samples (>= 2)");
  NodeSet line = tensor_grid({s});
  Eigen::MatrixXd pts(1, static_cast<Eigen::Index>(q.size()));
  for (std::size_t k = 0; k < q.size(); ++k) pts(0, static_cast<Eigen::Index>(k)) = q[k];
  const Eigen::VectorXd fv =
      Eigen::Map<const Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
  const Eigen::VectorXd r = rbf_interpolation_matrix(line, pts, 3) * fv;
  return {r.data(), r.data() + r.size()};
}

namespace {

std::size_t best_sample(const std::vector<double>& f, bool maximum) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < f.size(); ++i)
    if (maximum ? f[i] > f[k] : f[i] < f[k]) k = i;
  return k;
}

}  // namespace

ProfileExtremum profile_extremum(const std::vector<double>& s, const std::vector<double>& f,
                                 bool maximum) {
  const std::size_t k = best_sample(f, maximum);
  if (k == 0 || k + 1 == f.size()) return {s[k], f[k]};
  constexpr int fine = 200;
  std::vector<double> q(fine + 1);
  for (int j = 0; j <= fine; ++j) q[j] = s[k - 1] + (s[k + 1] - s[k - 1]) * j / fine;
  const std::vector<double> g = interpolate_profile(s, f, q);
  const std::size_t m = best_sample(g, maximum);
  if (m == 0 || m == static_cast<std::size_t>(fine)) return {q[m], g[m]};
  // Parabola through three equally spaced fine samples.
  const double h = q[1] - q[0];
  const double d = 0.5 * (g[m + 1] - g[m - 1]) / h,
               c = 0.5 * (g[m + 1] - 2.0 * g[m] + g[m - 1]) / (h * h);
  if (c == 0.0) return {q[m], g[m]};
  const double ds = std::clamp(-d / (2.0 * c), -h, h);
  return {q[m] + ds, g[m] + d * ds + c * ds * ds};
}

}  // namespace meshfree
