#include "core/weights/derivative_ops.hpp"

#include <utility>

#include "core/common/errors.hpp"

namespace meshfree {

std::vector<std::array<int, 2>> second_derivative_pairs(int dim) {
  std::vector<std::array<int, 2>> pairs;
  for (int a = 0; a < dim; ++a) pairs.push_back({a, a});
  for (int a = 0; a < dim; ++a)
    for (int b = a + 1; b < dim; ++b) pairs.push_back({a, b});
  return pairs;
}

Op second_derivative(int a, int b) {
  if (a > b) std::swap(a, b);
  if (a == b) return static_cast<Op>(op_index(Op::Dxx) + a);
  if (a == 0) return b == 1 ? Op::Dxy : Op::Dxz;
  return Op::Dyz;
}

std::vector<Op> ops_for_dim(int dim) {
  std::vector<Op> ops;
  for (int a = 0; a < dim; ++a) ops.push_back(first_derivative(a));
  for (const auto& p : second_derivative_pairs(dim)) ops.push_back(second_derivative(p[0], p[1]));
  ops.push_back(Op::Laplacian);
  return ops;
}

namespace {
constexpr const char* kNames[kOpCount] = {"dx",  "dy",  "dz",  "dxx",       "dyy",  "dzz",
                                          "dxy", "dxz", "dyz", "laplacian", "value"};
}

std::string op_name(Op op) { return kNames[op_index(op)]; }

}  // namespace meshfree
