// Fields: m nodal fields on N nodes stored N x m row-major (a node's components contiguous), and
// the sparse-operator products on them used in time-step loops. Invariant: apply() allocates
// nothing; the output must already have the input's shape.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "core/operators.hpp"

namespace meshfree {

using Fields = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Y = A X for every column of X at once (OpenMP over rows): one pass over A's indices serves
// all m fields.
void apply(const SparseMatrix& a, const Fields& x, Fields& y);

// Largest |eigenvalue| of a by power iteration (deterministic start vector); used for the
// explicit time-step limits. Returns 0 for a zero matrix.
double spectral_radius_estimate(const SparseMatrix& a, int iterations = 80);
// The same for a linear map y = A(x) on single fields of n nodes (e.g. a Laplacian composed
// with the elimination of boundary values).
double spectral_radius_estimate(const std::function<void(const Fields&, Fields&)>& a, Index n,
                                int iterations = 80);

// A copy of a with the rows of the listed nodes set to zero (for operators that must not act
// on boundary nodes, whose values are imposed).
SparseMatrix without_rows(const SparseMatrix& a, const std::vector<Index>& rows);

}  // namespace meshfree
