// The smooth, non-polynomial test field of the scattered-node convergence tests,
// f = sin(2x + 0.5) cos(1.5y - 0.3), with its exact x-derivative and Laplacian.
#pragma once

#include <cmath>

namespace meshfree::test {

inline double smooth_field(double x, double y) {
  return std::sin(2.0 * x + 0.5) * std::cos(1.5 * y - 0.3);
}
inline double smooth_field_dx(double x, double y) {
  return 2.0 * std::cos(2.0 * x + 0.5) * std::cos(1.5 * y - 0.3);
}
inline double smooth_field_laplacian(double x, double y) {
  return -(4.0 + 2.25) * smooth_field(x, y);
}

}  // namespace meshfree::test
