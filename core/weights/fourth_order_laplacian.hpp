// The fourth-order correction of GSPH's positive Laplacian (`--gsph-laplacian
// quartic`): on a point-symmetric stencil (every offset r with its -r, as in the uniform parts of
// an adapted lattice) the row w of core/weights/positive_laplacian.hpp, exact on quadratics, is
// changed by the least delta (Euclidean norm) that keeps its first and second moments and cancels
// its third and fourth, sum (w + delta)_j r_j^a r_j^b r_j^c (r_j^d) = 0: the row is then exact on
// quartics and, by symmetry, on quintics, so its error is O(h^4) where the positive row's is
// O(h^2) (a positive Laplacian cannot be exact on quartics). Its weights are no longer all
// positive. On stencils that are not point-symmetric the positive row is kept: the same least
// squares correction there moved the Dirichlet heat operator's spectrum far into the right half
// plane on scattered nodes (docs/methods.md).
#pragma once

#include <Eigen/Core>

namespace meshfree {

// True when every column of offsets (dim x n, scaled by a length) has its negative among the
// columns, to tol.
bool point_symmetric(const Eigen::Ref<const Eigen::MatrixXd>& offsets, double tol = 1e-9);

// w + delta as above, for weights w on f_j - f_i at the offsets (dim x n, scaled by h; the node
// itself excluded). Where the third and fourth moments cannot all be cancelled, the least
// squares of them (then the least norm of delta).
Eigen::VectorXd fourth_order_laplacian_weights(const Eigen::Ref<const Eigen::MatrixXd>& offsets,
                                               const Eigen::Ref<const Eigen::VectorXd>& w);

}  // namespace meshfree
