// Moves nodal fields from an old node set to a new one with the project's own local RBF
// interpolation (core/operators/rbf_interpolation.hpp): nodes present in both keep their values
// exactly; new nodes get the interpolated value. Invariant: exact for polynomials up to the degree.
#pragma once

#include "core/operators/rbf_interpolation.hpp"

namespace meshfree {

Eigen::VectorXd transfer_field(const NodeSet& from, const Eigen::Ref<const Eigen::VectorXd>& u,
                               const NodeSet& to, int degree = 3);
// The same move as a matrix (to.size() x from.size()): for a node of `to` that is a node of
// `from`, a row with the one entry 1 there; for the others the interpolation's row. Each row
// depends on its own node only, so the rows of a subset of `to` are the subset's rows, and
// transfer_field(from, u, to) is transfer_matrix(from, to) * u.
SparseMatrix transfer_matrix(const NodeSet& from, const NodeSet& to, int degree = 3);

}  // namespace meshfree
