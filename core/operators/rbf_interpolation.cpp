#include "core/operators/rbf_interpolation.hpp"

#include <Eigen/LU>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/weights/rbf_fd_weights.hpp"

namespace meshfree {

SparseMatrix rbf_interpolation_matrix(const NodeSet& from,
                                      const Eigen::Ref<const Eigen::MatrixXd>& points, int degree) {
  const int d = from.dim();
  if (points.rows() != d)
    throw InputError("rbf_interpolation_matrix: points have the wrong dimension");
  const auto mono = monomial_exponents(d, degree);
  const Eigen::Index np = static_cast<Eigen::Index>(mono.size());
  const Index k = std::min<Index>(from.size(), static_cast<Index>(2 * np + 1));
  if (k <= np)
    throw InputError("rbf_interpolation_matrix: too few nodes for the polynomial degree");
  const NeighbourSearch search(from);
  const Index m = static_cast<Index>(points.cols());
  std::vector<std::vector<Eigen::Triplet<double>>> rows(m);
  Index bad = -1;
#pragma omp parallel for schedule(dynamic, 64)
  for (Index p = 0; p < m; ++p) {
    const Eigen::VectorXd x = points.col(p);
    // 2 np + 1 nearest nodes; where they are not unisolvent for the polynomials (a corner of a
    // coarse lattice in 3D leaves three planes of nodes for a cubic), 4 np, then 8 np.
    bool solved = false;
    for (Index k_try = k; !solved; k_try = std::min<Index>(from.size(), 2 * k_try)) {
      const std::vector<Index> st = search.nearest(x.data(), k_try);
      const Eigen::Index n = static_cast<Eigen::Index>(st.size());
      double s = 0.0;  // scale: distance to the farthest stencil node
      for (Index j : st) s = std::max(s, (from.point(j) - x).norm());
      if (s == 0.0) s = 1.0;
      Eigen::MatrixXd y(d, n);
      for (Eigen::Index j = 0; j < n; ++j) y.col(j) = (from.point(st[j]) - x) / s;
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + np, n + np);
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + np);
      for (Eigen::Index a = 0; a < n; ++a) {
        for (Eigen::Index b = a + 1; b < n; ++b)
          M(a, b) = M(b, a) = std::pow((y.col(a) - y.col(b)).norm(), 3);
        for (Eigen::Index l = 0; l < np; ++l) {
          double v = 1.0;
          for (int c = 0; c < d; ++c) v *= std::pow(y(c, a), mono[l][c]);
          M(a, n + l) = M(n + l, a) = v;
        }
        rhs[a] = std::pow(y.col(a).norm(), 3);
      }
      rhs[n] = 1.0;  // the constant monomial at the point (all others vanish at the origin)
      Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
      if (lu.rcond() > 1e-15) {
        const Eigen::VectorXd w = lu.solve(rhs);
        for (Eigen::Index j = 0; j < n; ++j) rows[p].emplace_back(p, st[j], w[j]);
        solved = true;
      } else if (k_try >= from.size() || k_try >= 8 * np) {
#pragma omp critical(interp_error)
        bad = p;
        break;
      }
    }
  }
  if (bad >= 0)
    throw RunError("rbf interpolation: singular local system at target point " +
                   std::to_string(bad));
  std::vector<Eigen::Triplet<double>> all;
  for (auto& r : rows) all.insert(all.end(), r.begin(), r.end());
  SparseMatrix out(m, from.size());
  out.setFromTriplets(all.begin(), all.end());
  return out;
}

}  // namespace meshfree
