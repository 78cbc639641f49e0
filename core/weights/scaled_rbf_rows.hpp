// The last step of the two RBF engines (multiquadric_rbf, rbf_fd_weights): the solution of a
// local system in scaled coordinates (x / s) becomes the operator rows, each derivative of
// order k divided by s^k; the value row is the node itself (RBFs interpolate).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <span>

#include "core/weights/derivative_ops.hpp"
#include "core/weights/weight_engine.hpp"

namespace meshfree {

// w: (n + extra) x kOpCount, column op_index(op) the weights of op in scaled coordinates.
inline void store_scaled_rbf_rows(const Eigen::Ref<const Eigen::MatrixXd>& w, Eigen::Index n,
                                  int dim, double s, Index i, std::span<const Index> stencil,
                                  Eigen::Ref<Eigen::MatrixXd> out) {
  for (Op op : ops_for_dim(dim)) {
    const int order = op_index(op) <= op_index(Op::Dz) ? 1 : 2;
    out.row(op_index(op)) = w.col(op_index(op)).head(n).transpose() / std::pow(s, order);
  }
  for (Eigen::Index j = 0; j < n; ++j)
    if (stencil[j] == i) out(op_index(Op::Value), j) = 1.0;
}

}  // namespace meshfree
