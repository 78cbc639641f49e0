#include "core/weights/positive_laplacian.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace meshfree {

std::optional<Eigen::VectorXd> positive_laplacian_weights(const Eigen::MatrixXd& offsets,
                                                          const Eigen::VectorXd& prior) {
  const int d = static_cast<int>(offsets.rows());
  const Eigen::Index n = offsets.cols();
  const int p = d * (d + 1) / 2;
  const int m = d + p;
  if (n < m || prior.size() != n) return std::nullopt;
  // Features phi_j = (r_j, r_a r_b for a <= b) and their targets c = (0, 2 delta_ab).
  Eigen::MatrixXd phi(m, n);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(m);
  for (int a = 0; a < d; ++a) phi.row(a) = offsets.row(a);
  int l = d;
  for (int a = 0; a < d; ++a)
    for (int b = a; b < d; ++b, ++l) {
      phi.row(l) = offsets.row(a).cwiseProduct(offsets.row(b));
      if (a == b) c[l] = 2.0;
    }
  // The prior scaled so that its trace sum psi_j |r_j|^2 is the target's, 2d: on a symmetric
  // stencil it is then already the solution.
  double trace = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) trace += prior[j] * offsets.col(j).squaredNorm();
  if (!(trace > 0.0)) return std::nullopt;
  const Eigen::VectorXd psi = prior * (2.0 * d / trace);
  // Convex dual: minimise F(theta) = sum psi_j exp(theta.phi_j) - theta.c by damped Newton.
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(m), w(n), g(m);
  auto objective = [&](const Eigen::VectorXd& t, Eigen::VectorXd& weights) {
    weights = (psi.array() * (phi.transpose() * t).array().exp()).matrix();
    return weights.sum() - t.dot(c);
  };
  double f = objective(theta, w);
  const double tol = 1e-12 * 2.0 * d;
  for (int it = 0; it < 200;
       ++it) {  // quadratic convergence takes < 10, the linear edge case < 100
    g = phi * w - c;
    if (g.lpNorm<Eigen::Infinity>() < tol) return w;
    const Eigen::MatrixXd hess = phi * w.asDiagonal() * phi.transpose();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(hess);
    // Where the target sits on the edge of what positive weights reach, some weights tend to
    // zero, theta to infinity and the Hessian to singular: Newton converges only linearly
    // there, and the weights are taken once the moments hold to 1e-9.
    const bool near = g.lpNorm<Eigen::Infinity>() < 1e-9 * 2.0 * d;
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-14))
      return near ? std::optional(w) : std::nullopt;
    const Eigen::VectorXd step = ldlt.solve(-g);
    const double slope = g.dot(step);
    if (!(slope < 0.0)) return near ? std::optional(w) : std::nullopt;
    // Armijo backtracking, except where the predicted decrease is below the rounding of F
    // (there the full Newton step is taken: the iteration is in its quadratic phase).
    const bool resolved = -slope > 1e-13 * (1.0 + std::abs(f));
    double s = 1.0, f_new = 0.0;
    Eigen::VectorXd trial, w_new;
    for (int back = 0; back < 60; ++back, s *= 0.5) {
      trial = theta + s * step;
      f_new = objective(trial, w_new);
      if (std::isfinite(f_new) && (!resolved || f_new <= f + 1e-4 * s * slope)) break;
    }
    if (!(std::isfinite(f_new) && (!resolved || f_new <= f + 1e-4 * s * slope)))
      return near ? std::optional(w) : std::nullopt;
    theta = trial;
    w = w_new;
    f = f_new;
  }
  // The dual has no minimiser: the moments are not reachable with w >= 0.
  return g.lpNorm<Eigen::Infinity>() < 1e-9 * 2.0 * d ? std::optional(w) : std::nullopt;
}

}  // namespace meshfree
