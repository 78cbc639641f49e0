#include "core/operators/fields.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"

namespace meshfree {

void apply_interleaved(const SparseMatrix& a, const double* xd, double* yd, int m) {
  // Small operators (1D, coarse 2D) stay on one thread: a parallel region per product costs
  // more than it saves there, and far more when test processes share the cores.
  const Index n = static_cast<Index>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* val = a.valuePtr();
  if (m == 1) {
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
    for (Index i = 0; i < n; ++i) {
      double s = 0.0;
      for (int k = outer[i]; k < outer[i + 1]; ++k) s += val[k] * xd[inner[k]];
      yd[i] = s;
    }
    return;
  }
  if (m == 3) {
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
    for (Index i = 0; i < n; ++i) {
      double s0 = 0.0, s1 = 0.0, s2 = 0.0;
      for (int k = outer[i]; k < outer[i + 1]; ++k) {
        const double* xr = xd + 3 * static_cast<std::size_t>(inner[k]);
        s0 += val[k] * xr[0];
        s1 += val[k] * xr[1];
        s2 += val[k] * xr[2];
      }
      yd[3 * static_cast<std::size_t>(i)] = s0;
      yd[3 * static_cast<std::size_t>(i) + 1] = s1;
      yd[3 * static_cast<std::size_t>(i) + 2] = s2;
    }
    return;
  }
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
  for (Index i = 0; i < n; ++i) {
    double* yr = yd + m * static_cast<std::size_t>(i);
    for (int c = 0; c < m; ++c) yr[c] = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) {
      const double* xr = xd + m * static_cast<std::size_t>(inner[k]);
      for (int c = 0; c < m; ++c) yr[c] += val[k] * xr[c];
    }
  }
}

void apply_component(const SparseMatrix& a, const double* xd, int m, int c, double* yd, bool add) {
  const Index n = static_cast<Index>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* val = a.valuePtr();
  const double* x = xd + c;
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
  for (Index i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      s += val[k] * x[m * static_cast<std::size_t>(inner[k])];
    yd[i] = add ? yd[i] + s : s;
  }
}

void apply(const SparseMatrix& a, const Fields& x, Fields& y) {
  apply_interleaved(a, x.data(), y.data(), static_cast<int>(x.cols()));
}

OperatorBundle::OperatorBundle(const std::vector<const SparseMatrix*>& ops) {
  if (ops.empty()) return;
  const SparseMatrix& first = *ops.front();
  rows_ = static_cast<Index>(first.rows());
  outer_.assign(first.outerIndexPtr(), first.outerIndexPtr() + first.outerSize() + 1);
  inner_.assign(first.innerIndexPtr(), first.innerIndexPtr() + first.nonZeros());
  for (const SparseMatrix* m : ops) {
    if (!m->isCompressed() || m->rows() != first.rows() || m->nonZeros() != first.nonZeros() ||
        !std::equal(inner_.begin(), inner_.end(), m->innerIndexPtr()) ||
        !std::equal(outer_.begin(), outer_.end(), m->outerIndexPtr()))
      throw RunError("OperatorBundle: the operators do not share one sparsity pattern");
    values_.emplace_back(m->valuePtr(), m->valuePtr() + m->nonZeros());
  }
}

double spectral_radius_estimate(const SparseMatrix& a, int iterations) {
  return spectral_radius_estimate([&](const Fields& x, Fields& y) { apply(a, x, y); },
                                  static_cast<Index>(a.rows()), iterations);
}

double spectral_radius_estimate(const std::function<void(const Fields&, Fields&)>& a, Index n,
                                int iterations) {
  if (n == 0) return 0.0;
  Fields x(n, 1), y(n, 1);
  for (Index i = 0; i < n; ++i)
    x(i, 0) = 1.0 + 0.5 * std::sin(1.7 * i + 0.3);  // not an eigenvector
  x /= x.norm();
  double best = 0.0;
  for (int it = 0; it < iterations; ++it) {
    throw_if_interrupted("the step limit's power iteration", -1, 0.0);
    a(x, y);
    const double norm = y.norm();
    if (norm == 0.0) return 0.0;
    // A complex pair makes single-step ratios oscillate below |lambda|: keep the largest seen
    // over the last half of the iterations.
    if (it >= iterations / 2) best = std::max(best, norm);
    x = y / norm;
  }
  return best;
}

SparseMatrix without_rows(const SparseMatrix& a, const std::vector<Index>& rows) {
  SparseMatrix out = a;
  for (Index r : rows)
    for (SparseMatrix::InnerIterator it(out, r); it; ++it) it.valueRef() = 0.0;
  return out;
}

SparseMatrix select_rows(const SparseMatrix& a, const std::vector<Index>& rows) {
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (SparseMatrix::InnerIterator it(a, rows[k]); it; ++it)
      t.emplace_back(Index(k), it.col(), it.value());
  SparseMatrix out(Index(rows.size()), a.cols());
  out.setFromTriplets(t.begin(), t.end());
  return out;
}

}  // namespace meshfree
