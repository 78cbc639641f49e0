// The Poisson problem lap u = f with u = exact on the boundary, solved with RBF-FD (its
// defaults) on a node set, for the node-generation tests: the largest nodal error.
#pragma once

#include <Eigen/SparseLU>
#include <functional>

#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"

namespace meshfree::test {

inline double poisson_max_error(const NodeSet& nodes,
                                const std::function<double(const Eigen::VectorXd&)>& exact,
                                const std::function<double(const Eigen::VectorXd&)>& laplacian) {
  MethodParams method;
  method.method = "rbf-fd";
  auto engine = make_engine(method, nodes.dim());
  const Op ops[] = {Op::Laplacian};
  SparseMatrix a = build_operators(nodes, *engine, ops)[Op::Laplacian];
  Eigen::VectorXd f(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i) {
    if (nodes.is_boundary(i)) {
      for (SparseMatrix::InnerIterator it(a, i); it; ++it) it.valueRef() = it.col() == i;
      f[i] = exact(nodes.point(i));
    } else {
      f[i] = laplacian(nodes.point(i));
    }
  }
  const Eigen::SparseMatrix<double> ac = a;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(ac);
  if (lu.info() != Eigen::Success) return INFINITY;
  const Eigen::VectorXd u = lu.solve(f);
  double err = 0.0;
  for (Index i = 0; i < nodes.size(); ++i)
    err = std::max(err, std::abs(u[i] - exact(nodes.point(i))));
  return err;
}

}  // namespace meshfree::test
