#include "adapt/graded_layouts.hpp"

#include <cmath>
#include <numbers>

#include "core/common/errors.hpp"
#include "core/nodes/node_generators.hpp"

namespace meshfree {

Grading grading_from_name(const std::string& name, const std::string& option) {
  if (name == "uniform") return Grading::Uniform;
  if (name == "chebyshev") return Grading::Chebyshev;
  throw InputError("invalid parameter " + option + " = " + name + ": must be uniform or chebyshev");
}

std::string grading_name(Grading g) { return g == Grading::Uniform ? "uniform" : "chebyshev"; }

std::vector<double> graded_axis(Grading g, int n, double lo, double hi) {
  std::vector<double> x = uniform_axis(lo, hi, n);
  if (g == Grading::Uniform) return x;
  const double pi = std::numbers::pi;
  for (int k = 0; k < n; ++k) {
    // k = i - 1 of eq 12; symmetric evaluation so that x(n-1-k) = 1 - x(k) holds exactly.
    const int j = std::min(k, n - 1 - k);
    const double unit =
        0.5 * (1.0 - std::sqrt(2.0) * std::cos(pi / 4.0 + j * pi / (2.0 * (n - 1))));
    const double s = (j == k) ? unit : 1.0 - unit;
    x[k] = lo + (hi - lo) * s;
  }
  x.front() = lo;
  x.back() = hi;
  if (n % 2 == 1) x[n / 2] = 0.5 * (lo + hi);
  return x;
}

NodeSet graded_grid(Grading g, int dim, int n, double lo, double hi) {
  require_param(dim >= 1 && dim <= 3, "dim", dim, "1, 2 or 3");
  return tensor_grid(std::vector<std::vector<double>>(dim, graded_axis(g, n, lo, hi)));
}

}  // namespace meshfree
