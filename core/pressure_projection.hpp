// The discrete pressure projection of SPEC §5: A = D.P.G (divergence of the gradient, the
// velocity corrected at non-wall nodes only), closed with zero-normal-derivative rows at the
// wall nodes and one pinned node, factorised once with a sparse LU while the nodes do not
// change. With phi = A^-1 (D.u*/dt), u = u* - dt P G phi is divergence-free at every non-wall
// node to solver accuracy; the paper's iteration (Dp = -gamma D.u, u -= dt G Dp) converges to
// the same phi, and is kept as the selectable alternative.
#pragma once

#include <Eigen/SparseLU>
#include <vector>

#include "core/fields.hpp"

namespace meshfree {

class PressureProjection {
 public:
  // walls: nodes whose velocity is prescribed (their rows become n.grad phi = 0, with the
  // tag's outward normal); pin: the node whose phi is fixed at zero.
  PressureProjection(const NodeSet& nodes, const Operators& ops, const std::vector<Index>& walls, Index pin);

  // Projects the N x 2 velocity in place (non-wall nodes) and returns the pressure increment
  // phi (to be added to p / rho, i.e. p += rho * phi). wall_normal_gradient, when given (size
  // N, read at wall nodes), is the n.grad phi each wall row imposes; otherwise zero.
  const Eigen::VectorXd& project(Fields& velocity, double dt, const Eigen::VectorXd* wall_normal_gradient = nullptr);
  // The paper's iteration on the same operators: repeats dp = -gamma div at the non-wall
  // nodes, wall values of dp from the direct solve's wall rows (n.grad dp = the given normal
  // gradient, or 0), u -= dt G dp, until max |div| < tol; so its fixed point is the direct
  // solve's. Returns the iterations used; throws RunError if max_iterations is reached.
  int iterate(Fields& velocity, Eigen::VectorXd& p_over_rho, double dt, double gamma, double tol,
              int max_iterations, const Eigen::VectorXd* wall_normal_gradient = nullptr);
  double max_divergence(const Fields& velocity) const;  // over non-wall nodes

 private:
  void divergence(const Fields& velocity);
  void correct_velocity(Fields& velocity, double dt);  // v -= dt G phi at non-wall nodes
  // phi at the wall nodes from their rows n.G phi = target, given the interior phi.
  void wall_values(const Eigen::VectorXd* wall_normal_gradient);
  const Operators& ops_;
  std::vector<char> wall_;
  Index pin_;
  std::vector<Index> walls_;
  SparseMatrix wall_rows_;  // n.G at the wall nodes, interior columns (walls_.size() x N)
  Eigen::SparseLU<Eigen::SparseMatrix<double>> wall_lu_;  // their wall-wall block
  Eigen::VectorXd wall_rhs_, wall_phi_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;
  Eigen::VectorXd div_, phi_, gx_, gy_;
};

}  // namespace meshfree
