#include "core/weights/fourth_order_laplacian.hpp"

#include <Eigen/QR>
#include <functional>
#include <vector>

namespace meshfree {

bool point_symmetric(const Eigen::Ref<const Eigen::MatrixXd>& offsets, double tol) {
  const Eigen::Index n = offsets.cols();
  for (Eigen::Index a = 0; a < n; ++a) {
    bool found = false;
    for (Eigen::Index b = 0; b < n && !found; ++b)
      found = (offsets.col(a) + offsets.col(b)).lpNorm<Eigen::Infinity>() <= tol;
    if (!found) return false;
  }
  return true;
}

namespace {

// The rows prod_k r^(a_k) over the offsets for every index tuple a_1 <= ... <= a_degree.
void append_monomials(const Eigen::Ref<const Eigen::MatrixXd>& offsets, int degree,
                      std::vector<Eigen::RowVectorXd>& rows) {
  const int d = static_cast<int>(offsets.rows());
  const std::function<void(int, int, const Eigen::RowVectorXd&)> grow =
      [&](int depth, int from, const Eigen::RowVectorXd& row) {
        if (depth == degree) {
          rows.push_back(row);
          return;
        }
        for (int a = from; a < d; ++a) grow(depth + 1, a, row.cwiseProduct(offsets.row(a)));
      };
  grow(0, 0, Eigen::RowVectorXd::Ones(offsets.cols()));
}

Eigen::MatrixXd stack(const std::vector<Eigen::RowVectorXd>& rows, Eigen::Index cols) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), cols);
  for (std::size_t r = 0; r < rows.size(); ++r) m.row(static_cast<Eigen::Index>(r)) = rows[r];
  return m;
}

}  // namespace

Eigen::VectorXd fourth_order_laplacian_weights(const Eigen::Ref<const Eigen::MatrixXd>& offsets,
                                               const Eigen::Ref<const Eigen::VectorXd>& w) {
  const Eigen::Index n = offsets.cols();
  std::vector<Eigen::RowVectorXd> kept, cancelled;
  append_monomials(offsets, 1, kept);
  append_monomials(offsets, 2, kept);
  append_monomials(offsets, 3, cancelled);
  append_monomials(offsets, 4, cancelled);
  const Eigen::MatrixXd A = stack(kept, n), B = stack(cancelled, n);
  // delta = N y, N an orthonormal basis of the null space of A (the kept moments); y the
  // minimum-norm least-squares solution of (B N) y = -B w.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A.transpose());
  const Eigen::Index rank = qr.rank();
  if (rank >= n) return w;
  const Eigen::MatrixXd Q = qr.householderQ();
  const Eigen::MatrixXd N = Q.rightCols(n - rank);
  const Eigen::VectorXd y =
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(B * N).solve(-(B * w));
  return w + N * y;
}

}  // namespace meshfree
