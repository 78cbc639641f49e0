#include "problems/common/shedding.hpp"

#include <algorithm>
#include <cmath>

namespace meshfree {

namespace {

// The largest value of sign * y over [a, b), each interior maximum refined by its parabola.
double refined_max(const std::vector<double>& y, std::size_t a, std::size_t b, double sign = 1.0) {
  double best = -INFINITY;
  for (std::size_t k = a; k < b; ++k) best = std::max(best, sign * y[k]);
  for (std::size_t k = a + 1; k + 1 < b; ++k) {
    const double l = sign * y[k - 1], c = sign * y[k], r = sign * y[k + 1];
    if (c < l || c < r) continue;
    const double curvature = l - 2.0 * c + r;
    if (curvature >= 0.0) continue;
    // The parabola's vertex: c - (r - l)^2 / (8 curvature) (equal sample spacing).
    best = std::max(best, c - (r - l) * (r - l) / (8.0 * curvature));
  }
  return best;
}

}  // namespace

SheddingFigures shedding_figures(const std::vector<double>& t, const std::vector<double>& drag,
                                 const std::vector<double>& lift, double from, double speed,
                                 double length, double settle_tol) {
  SheddingFigures s;
  const std::size_t n = t.size();
  std::size_t a = 0;
  while (a < n && t[a] < from) ++a;
  if (n < a + 3) return s;
  double mean = 0.0;
  for (std::size_t k = a; k < n; ++k) {
    mean += lift[k];
    s.drag_mean += drag[k];
  }
  mean /= double(n - a);
  s.drag_mean /= double(n - a);
  s.drag_max = refined_max(drag, a, n);
  s.lift_max = refined_max(lift, a, n);
  s.lift_min = -refined_max(lift, a, n, -1.0);
  // No oscillation: the lift's swing within rounding of the forces (a steady flow).
  const auto [lo, hi] = std::minmax_element(lift.begin() + std::ptrdiff_t(a), lift.end());
  const double size = std::max({std::abs(*lo), std::abs(*hi), std::abs(s.drag_mean)});
  if (*hi - *lo <= 1e-8 * size) return s;
  std::vector<double> up;       // upward crossings of the mean
  std::vector<std::size_t> at;  // the sample after each
  for (std::size_t k = a + 1; k < n; ++k)
    if (lift[k - 1] < mean && lift[k] >= mean) {
      up.push_back(t[k - 1] + (t[k] - t[k - 1]) * (mean - lift[k - 1]) / (lift[k] - lift[k - 1]));
      at.push_back(k);
    }
  if (up.size() < 2) return s;
  s.periods = int(up.size()) - 1;
  s.period = (up.back() - up.front()) / double(s.periods);
  if (speed > 0.0 && length > 0.0) s.strouhal = length / (speed * s.period);
  auto amplitude = [&](std::size_t p) {  // peak to peak over full period p
    const auto [mn, mx] = std::minmax_element(lift.begin() + std::ptrdiff_t(at[p] - 1),
                                              lift.begin() + std::ptrdiff_t(at[p + 1]));
    return *mx - *mn;
  };
  const double first = amplitude(0), last = amplitude(up.size() - 2);
  s.amplitude_drift = last > 0.0 ? std::abs(last - first) / last : INFINITY;
  s.settled = s.periods >= 3 && s.amplitude_drift <= settle_tol;
  return s;
}

}  // namespace meshfree
