#include "adapt/dyadic_line.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/nodes/node_generators.hpp"

namespace meshfree {

void AdaptParams::validate() const {
  require_param(threshold > 0.0, "--threshold", threshold, "> 0");
  require_param(coarsen_fraction > 0.0 && coarsen_fraction < 1.0, "--coarsen-fraction",
                coarsen_fraction, "in (0, 1)");
  require_param(max_levels >= 0 && max_levels <= 20, "--max-levels", max_levels,
                "an integer in [0, 20]");
}

DyadicLine::DyadicLine(double a, double b, int initial_nodes, int max_levels)
    : a_(a), max_levels_(max_levels) {
  require_param(initial_nodes >= 3 && initial_nodes <= 100000, "--n0", initial_nodes,
                "an integer in [3, 100000]");
  require_param(max_levels >= 0 && max_levels <= 20, "--max-levels", max_levels,
                "an integer in [0, 20]");
  require_param(b > a, "domain upper bound", b, "> lower bound");
  coarse_ = 1LL << max_levels;
  unit_ = (b - a) / (static_cast<double>(initial_nodes - 1) * coarse_);
  for (int i = 0; i < initial_nodes; ++i) k_.push_back(i * coarse_);
}

std::vector<double> DyadicLine::positions() const {
  std::vector<double> x(k_.size());
  for (std::size_t i = 0; i < k_.size(); ++i) x[i] = a_ + unit_ * static_cast<double>(k_[i]);
  return x;
}

int DyadicLine::level(Index i) const {
  const long long len = k_[i + 1] - k_[i];
  int l = 0;
  while ((coarse_ >> l) > len) ++l;
  return l;
}

void DyadicLine::set_lattice(std::vector<long long> k) {
  const std::vector<long long> before = std::move(k_);
  k_ = std::move(k);
  bool ok = k_.size() >= 2 && k_.front() == before.front() && k_.back() == before.back();
  for (std::size_t i = 1; ok && i < k_.size(); ++i)
    ok = k_[i] > k_[i - 1] && k_[i] - k_[i - 1] <= coarse_;
  if (!ok || !graded()) {
    k_ = before;
    throw InputError(
        "invalid parameter --restart: the checkpoint's nodes are not a layout of this line (--n0, "
        "--max-levels)");
  }
}

bool DyadicLine::graded() const {
  for (std::size_t i = 1; i + 1 < k_.size(); ++i) {
    const long long l = k_[i] - k_[i - 1], r = k_[i + 1] - k_[i];
    if (l > 2 * r || r > 2 * l) return false;
  }
  return true;
}

DyadicLine::Change DyadicLine::adapt(const Eigen::Ref<const Eigen::VectorXd>& ind,
                                     const AdaptParams& p) {
  p.validate();
  if (ind.size() != size()) throw RunError("DyadicLine::adapt: indicator has the wrong size");
  Change change;
  const double low = p.threshold * p.coarsen_fraction;
  const int max_level = std::min(p.max_levels, max_levels_);
  // 1. Coarsen: a node is a removable midpoint when its two intervals are equal, it lies at an
  // odd multiple of their length (so the merged interval is on the coarser dyadic grid), the
  // merged interval stays no coarser than the initial one, and it and its neighbours are smooth.
  std::vector<char> remove(k_.size(), 0);
  for (std::size_t i = 1; i + 1 < k_.size(); ++i) {
    const long long l = k_[i] - k_[i - 1], r = k_[i + 1] - k_[i];
    if (l != r || 2 * l > coarse_ || ((k_[i] / l) % 2) == 0) continue;
    // Keep the 2:1 grading: the merged interval (2l) must not exceed twice its neighbours.
    const long long outer_l = i >= 2 ? k_[i - 1] - k_[i - 2] : l;
    const long long outer_r = i + 2 < k_.size() ? k_[i + 2] - k_[i + 1] : r;
    if (outer_l < l || outer_r < r) continue;
    if (ind[i] < low && ind[i - 1] < low && ind[i + 1] < low && !remove[i - 1]) remove[i] = 1;
  }
  // 2. Refine: intervals with an end above the threshold, down to the finest level.
  std::vector<long long> next;
  next.reserve(2 * k_.size());
  for (std::size_t i = 0; i < k_.size(); ++i) {
    if (remove[i]) {
      ++change.removed;
      continue;
    }
    next.push_back(k_[i]);
    if (i + 1 == k_.size()) break;
    const long long len = k_[i + 1] - k_[i];
    if (std::max(ind[i], ind[i + 1]) > p.threshold && level(static_cast<Index>(i)) < max_level &&
        len >= 2) {
      next.push_back(k_[i] + len / 2);
      ++change.inserted;
    }
  }
  k_ = std::move(next);
  // 3. Grading: split any interval more than twice as long as a neighbour.
  while (!graded()) {
    std::vector<long long> g;
    for (std::size_t i = 0; i < k_.size(); ++i) {
      g.push_back(k_[i]);
      if (i + 1 == k_.size()) break;
      const long long len = k_[i + 1] - k_[i];
      const long long left = i > 0 ? k_[i] - k_[i - 1] : len;
      const long long right = i + 2 < k_.size() ? k_[i + 2] - k_[i + 1] : len;
      if (len > 2 * std::min(left, right) && len >= 2) {
        g.push_back(k_[i] + len / 2);
        ++change.inserted;
      }
    }
    k_ = std::move(g);
  }
  return change;
}

NodeSet line_node_set(const DyadicLine& line) { return tensor_grid({line.positions()}); }

}  // namespace meshfree
