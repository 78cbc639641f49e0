#include "problems/common/error_norms.hpp"

#include <algorithm>
#include <cmath>

namespace meshfree {

ErrorNorms error_norms(const NodeSet& nodes, const Eigen::Ref<const Eigen::VectorXd>& approx,
                       const Eigen::Ref<const Eigen::VectorXd>& exact) {
  ErrorNorms e;
  double s_all = 0.0, s_in = 0.0, s_bd = 0.0, l1 = 0.0;
  Index n_in = 0, n_bd = 0;
  for (Index i = 0; i < nodes.size(); ++i) {
    const double d = std::abs(approx[i] - exact[i]);
    e.max_all = std::max(e.max_all, d);
    s_all += d * d;
    l1 += d;
    if (nodes.is_boundary(i)) {
      e.max_boundary = std::max(e.max_boundary, d);
      s_bd += d * d;
      ++n_bd;
    } else {
      e.max_interior = std::max(e.max_interior, d);
      s_in += d * d;
      ++n_in;
    }
  }
  const Index n = nodes.size();
  if (n) {
    e.rms_all = std::sqrt(s_all / n);
    e.mean_abs_all = l1 / n;
  }
  if (n_in) e.rms_interior = std::sqrt(s_in / n_in);
  if (n_bd) e.rms_boundary = std::sqrt(s_bd / n_bd);
  return e;
}

double observed_order(const std::vector<double>& h, const std::vector<double>& error) {
  const std::size_t n = std::min(h.size(), error.size());
  if (n < 2) return 0.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = std::log(h[k]), y = std::log(std::max(error[k], 1e-300));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace meshfree
