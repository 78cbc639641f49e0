// A cheap low-order stand-in for a sparse operator, for preconditioning
// (core/solvers/linear_solver): each row keeps its diagonal and its `keep` largest off-diagonal
// entries by magnitude; the dropped entries are lumped into the diagonal, so that row sums (a
// Laplacian's zero row sum, the identity's unit one) are kept and P acts on smooth fields as A
// does, unless lumping leaves the row without diagonal dominance (then they are only dropped). On a
// uniform grid the RBF-FD Laplacian (60-120 weights a row in 3D) becomes about the 2d+1-point one.
// The result is expanded to `components` interleaved fields, kron(P, I_c), the layout of our
// row-major Fields, so that one factorisation preconditions all components of a stage at once.
#pragma once

#include "core/operators/operators.hpp"

namespace meshfree {

// keep >= 1; components >= 1. Rows with at most keep off-diagonal entries are kept whole.
SparseMatrix sparsified_operator(const SparseMatrix& a, int keep, int components);

}  // namespace meshfree
