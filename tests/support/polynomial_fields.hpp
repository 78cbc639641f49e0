// Test support: random polynomial fields of degree <= 3 in 1D/2D/3D with their exact first and
// second derivatives, and a helper that checks an operator against them.
#pragma once

#include <Eigen/Core>
#include <array>
#include <random>
#include <vector>

#include "core/nodes/node_set.hpp"
#include "core/weights/derivative_ops.hpp"
#include "core/weights/rbf_fd_weights.hpp"

namespace meshfree::test {

// f(x) = sum_l c_l x^alpha_l over all monomials of total degree <= degree.
struct PolynomialField {
  int dim, degree;
  std::vector<std::array<int, 3>> exps;
  std::vector<double> coef;

  PolynomialField(int dim_, int degree_, std::uint64_t seed) : dim(dim_), degree(degree_) {
    exps = monomial_exponents(dim, degree);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t l = 0; l < exps.size(); ++l) coef.push_back(u(rng));
  }
  // d^(da+db+dc) f / dx^da dy^db dz^dc at x
  double derivative(const double* x, std::array<int, 3> d) const {
    double s = 0.0;
    for (std::size_t l = 0; l < exps.size(); ++l) {
      double term = coef[l];
      for (int a = 0; a < dim; ++a) {
        const int e = exps[l][a];
        if (e < d[a]) {
          term = 0.0;
          break;
        }
        for (int k = 0; k < d[a]; ++k) term *= (e - k);
        term *= std::pow(x[a], e - d[a]);
      }
      s += term;
    }
    return s;
  }
  double value(const double* x) const { return derivative(x, {0, 0, 0}); }
  double of(Op op, const double* x) const {
    const int k = op_index(op);
    if (k <= op_index(Op::Dz)) {
      std::array<int, 3> d{0, 0, 0};
      d[k] = 1;
      return derivative(x, d);
    }
    if (op == Op::Laplacian) {
      double s = 0.0;
      for (int a = 0; a < dim; ++a) {
        std::array<int, 3> d{0, 0, 0};
        d[a] = 2;
        s += derivative(x, d);
      }
      return s;
    }
    for (int a = 0; a < dim; ++a)
      for (int b = a; b < dim; ++b)
        if (second_derivative(a, b) == op) {
          std::array<int, 3> d{0, 0, 0};
          ++d[a];
          ++d[b];
          return derivative(x, d);
        }
    return 0.0;
  }
  Eigen::VectorXd sample(const NodeSet& nodes) const {
    Eigen::VectorXd f(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) f[i] = value(nodes.point_data(i));
    return f;
  }
  Eigen::VectorXd exact(const NodeSet& nodes, Op op) const {
    Eigen::VectorXd f(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) f[i] = of(op, nodes.point_data(i));
    return f;
  }
};

}  // namespace meshfree::test
