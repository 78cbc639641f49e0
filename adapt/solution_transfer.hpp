// Moves nodal fields from an old node set to a new one with the project's own local RBF
// interpolation (core/rbf_interpolation.hpp): nodes present in both keep their values exactly;
// new nodes get the interpolated value. Invariant: exact for polynomials up to the degree.
#pragma once

#include "core/rbf_interpolation.hpp"

namespace meshfree {

Eigen::VectorXd transfer_field(const NodeSet& from, const Eigen::Ref<const Eigen::VectorXd>& u,
                               const NodeSet& to, int degree = 3);

}  // namespace meshfree
