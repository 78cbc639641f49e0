// Fields: m nodal fields on N nodes stored N x m row-major (a node's components contiguous), and
// the sparse-operator products on them used in time-step loops. Invariant: apply() allocates
// nothing; the output must already have the input's shape.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "core/operators/operators.hpp"

namespace meshfree {

using Fields = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Row count from which the per-step loops run in parallel.
constexpr Index kParallelRows = 8192;

// Y = A X for every column of X at once (OpenMP over rows): one pass over A's indices serves
// all m fields.
void apply(const SparseMatrix& a, const Fields& x, Fields& y);
// The same on raw arrays of m interleaved fields (x and y hold a.cols() m and a.rows() m values).
void apply_interleaved(const SparseMatrix& a, const double* x, double* y, int m);
// y = A x_c for the one component c of m interleaved fields x (y holds a.rows() values), or
// y += A x_c with add: a divergence is Dx u then Dy v added, without the products it discards.
void apply_component(const SparseMatrix& a, const double* x, int m, int c, double* y, bool add);

// Operators that share one sparsity pattern (all operators built from the same stencils do):
// one index array, one value array per operator, so a single pass over the indices applies all
// of them. Built from matrices whose patterns are identical (checked).
class OperatorBundle {
 public:
  explicit OperatorBundle(const std::vector<const SparseMatrix*>& ops);
  std::size_t size() const { return values_.size(); }
  Index rows() const { return rows_; }
  const int* outer() const { return outer_.data(); }
  const int* inner() const { return inner_.data(); }
  const double* values(std::size_t k) const { return values_[k].data(); }

 private:
  Index rows_ = 0;
  std::vector<int> outer_, inner_;
  std::vector<std::vector<double>> values_;
};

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
// The listed rows of a, in order, as a rows.size() x a.cols() matrix.
SparseMatrix select_rows(const SparseMatrix& a, const std::vector<Index>& rows);

}  // namespace meshfree
