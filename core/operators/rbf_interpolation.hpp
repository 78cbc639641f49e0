// Local RBF interpolation from a node set to arbitrary points: polyharmonic spline r^3 plus
// polynomials of degree m on the nearest nodes of each point (the RBF-FD construction of SPEC §4
// applied to the value functional). Used to move a solution onto new nodes after adaptation.
// Invariant: exact for every polynomial of degree <= m.
#pragma once

#include <Eigen/Core>

#include "core/operators/operators.hpp"

namespace meshfree {

// Rows: target points (columns of points, dim x M); columns: nodes of from.
SparseMatrix rbf_interpolation_matrix(const NodeSet& from,
                                      const Eigen::Ref<const Eigen::MatrixXd>& points,
                                      int degree = 3);

}  // namespace meshfree
