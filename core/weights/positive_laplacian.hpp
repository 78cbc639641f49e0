// The positive kernel Laplacian of GSPH on irregular nodes: the renormalised
// Brookshaw pair sum, weights psi_j = -2 W'(r_j)/r_j V_j > 0 on f_j - f_i, tilted by the
// smallest change in the Kullback-Leibler sense, w_j = psi_j exp(lambda.r_j + r_j^T L r_j / 2),
// so that the sum is exact on quadratics: sum w_j r_j = 0, sum w_j r_j r_j^T = 2 I. Every
// off-diagonal weight stays positive and the row sums to zero, so a Laplacian with Dirichlet
// rows has its spectrum in the closed left half plane (Gershgorin) on any node set, and it keeps
// consistency order 1 there (2 on symmetric stencils). On a symmetric uniform stencil the tilt
// is zero: the result is the renormalised Brookshaw Laplacian.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace meshfree {

// offsets: dim x n, r_j = x_j - x_i scaled by a length h (the node itself excluded);
// prior: n positive weights psi_j. Returns the weights w_j (of f_j - f_i, in units of 1/h^2),
// or nullopt when no positive weights on these offsets are exact on quadratics (the node lies
// on or outside the hull of its stencil in some direction).
std::optional<Eigen::VectorXd> positive_laplacian_weights(const Eigen::MatrixXd& offsets,
                                                          const Eigen::VectorXd& prior);

}  // namespace meshfree
