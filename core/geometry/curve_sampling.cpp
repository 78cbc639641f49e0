#include "core/geometry/curve_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/errors.hpp"

namespace meshfree {

namespace {

// The finest quadrature of ds / h: beyond it h varies faster than any spacing a run can use.
constexpr int kMaxQuadrature = 1 << 22;

}  // namespace

std::vector<double> arc_length_parameters(const std::function<Eigen::Vector3d(double)>& curve,
                                          const SpacingField& h, int min_intervals) {
  // A first pass finds the smallest h and the length, which set the quadrature: at least
  // 16 steps per smallest spacing.
  int k = 256;
  double length = 0.0, h_min = INFINITY;
  Eigen::Vector3d prev = curve(0.0);
  for (int j = 1; j <= k; ++j) {
    const Eigen::Vector3d x = curve(double(j) / k);
    length += (x - prev).norm();
    h_min = std::min(h_min, h(0.5 * (x + prev)));
    prev = x;
  }
  if (!(h_min > 0.0) || !std::isfinite(h_min))
    throw InputError("the spacing along a boundary is " + std::to_string(h_min) +
                     ": it must be positive and finite");
  k = static_cast<int>(std::clamp(16.0 * length / h_min, 256.0, double(kMaxQuadrature)));
  std::vector<double> t(static_cast<std::size_t>(k) + 1), integral(t.size(), 0.0);
  prev = curve(0.0);
  for (int j = 1; j <= k; ++j) {
    t[j] = double(j) / k;
    const Eigen::Vector3d x = curve(t[j]);
    integral[j] = integral[j - 1] + (x - prev).norm() / h(0.5 * (x + prev));
    prev = x;
  }
  const int m = std::max(min_intervals, static_cast<int>(std::lround(integral.back())));
  std::vector<double> out(static_cast<std::size_t>(m) + 1);
  out[0] = 0.0;
  out[m] = 1.0;
  std::size_t j = 1;
  for (int i = 1; i < m; ++i) {
    const double target = integral.back() * i / m;
    while (integral[j] < target) ++j;
    const double f = (target - integral[j - 1]) / (integral[j] - integral[j - 1]);
    out[i] = t[j - 1] + f * (t[j] - t[j - 1]);
  }
  return out;
}

}  // namespace meshfree
