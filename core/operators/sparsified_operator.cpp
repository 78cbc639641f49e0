#include "core/operators/sparsified_operator.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/common/errors.hpp"

namespace meshfree {

SparseMatrix sparsified_operator(const SparseMatrix& a, int keep, int components) {
  if (keep < 1 || components < 1)
    throw RunError("sparsified_operator: keep (" + std::to_string(keep) + ") and components (" +
                   std::to_string(components) + ") must be at least 1");
  if (a.cols() < a.rows())
    throw RunError(
        "sparsified_operator: the matrix must be square, or a process's rows with its halo's "
        "columns after them");
  const Index n = a.rows();
  std::vector<Eigen::Triplet<double, int>> entries;
  const long long per_row = std::min<long long>(keep, a.cols()) + 1;
  entries.reserve(
      static_cast<std::size_t>(std::min<long long>(a.nonZeros(), per_row * n) * components));
  struct Entry {
    double magnitude, value;
    Index col;
  };
  std::vector<Entry> off;  // the off-diagonal entries of one row
  for (Index i = 0; i < n; ++i) {
    off.clear();
    double diagonal = 0.0, dropped = 0.0;
    for (SparseMatrix::InnerIterator it(a, i); it; ++it) {
      if (it.col() == i)
        diagonal += it.value();
      else
        off.push_back({std::abs(it.value()), it.value(), static_cast<Index>(it.col())});
    }
    const std::size_t kept = std::min<std::size_t>(off.size(), static_cast<std::size_t>(keep));
    // Largest first; ties by column, so that the pattern does not depend on the sort's whims.
    std::partial_sort(
        off.begin(), off.begin() + kept, off.end(), [](const Entry& x, const Entry& y) {
          return x.magnitude > y.magnitude || (x.magnitude == y.magnitude && x.col < y.col);
        });
    double kept_sum = 0.0;
    for (std::size_t k = 0; k < kept; ++k) kept_sum += off[k].magnitude;
    for (std::size_t k = kept; k < off.size(); ++k) dropped += off[k].value;
    // Lumping is kept only where the row stays diagonally dominant: on rows whose weights take
    // both signs (GSPH's Taylor Laplacian, one-sided boundary rows) it can nearly cancel the
    // diagonal, and ILU(0) of such a copy preconditions nothing (measured: GMRES stalls on the
    // Poiseuille GSPH-W4 viscous system at 10 times the explicit step). Those rows only drop.
    if (std::abs(diagonal + dropped) < kept_sum) dropped = 0.0;
    for (int c = 0; c < components; ++c) {
      const Index row = i * components + c;
      entries.emplace_back(row, row, diagonal + dropped);
      for (std::size_t k = 0; k < kept; ++k)
        entries.emplace_back(row, off[k].col * components + c, off[k].value);
    }
  }
  SparseMatrix p(n * components, static_cast<Index>(a.cols()) * components);
  p.setFromTriplets(entries.begin(), entries.end());
  p.makeCompressed();
  return p;
}

}  // namespace meshfree
