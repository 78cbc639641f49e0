#include "problems/cases/corner_stokes_flow.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/common/errors.hpp"

namespace meshfree {

CornerStokesFlow::CornerStokesFlow(const Eigen::Vector2d& corner, const Eigen::Vector2d& sliding,
                                   const Eigen::Vector2d& fixed, double speed)
    : corner_(corner), e0_(sliding.normalized()) {
  const Eigen::Vector2d f = fixed.normalized();
  // Local frame (xi along the sliding wall, eta toward the fixed one; it may be left-handed:
  // Stokes flow is invariant under the reflection).
  const double alpha = std::acos(std::clamp(e0_.dot(f), -1.0, 1.0));
  if (!(alpha > 1e-6 && alpha < M_PI - 1e-6))
    throw InputError("CornerStokesFlow: wedge angle must be in (0, pi)");
  e1_ = (f - e0_.dot(f) * e0_).normalized();
  // f(0) = 0 (B = 0), f'(0) = speed, f(alpha) = f'(alpha) = 0, u_r = f', u_theta = -f.
  const double s = std::sin(alpha), c = std::cos(alpha);
  Eigen::Matrix3d m;
  m << 1.0, 0.0, 1.0,           //
      s, alpha * s, alpha * c,  //
      c, s + alpha * c, c - alpha * s;
  const Eigen::Vector3d coef = m.fullPivLu().solve(Eigen::Vector3d(speed, 0.0, 0.0));
  a_ = coef[0];
  c_ = coef[1];
  d_ = coef[2];
}

CornerStokesFlow::Polar CornerStokesFlow::polar(const Eigen::Vector2d& x) const {
  const Eigen::Vector2d d = x - corner_;
  const double xi = d.dot(e0_), eta = d.dot(e1_);
  Polar p;
  p.r = std::hypot(xi, eta);
  p.theta = std::atan2(eta, xi);
  p.e_r = std::cos(p.theta) * e0_ + std::sin(p.theta) * e1_;
  p.e_theta = -std::sin(p.theta) * e0_ + std::cos(p.theta) * e1_;
  return p;
}

Eigen::Vector2d CornerStokesFlow::velocity(const Eigen::Vector2d& x) const {
  const Polar p = polar(x);
  const double t = p.theta, st = std::sin(t), ct = std::cos(t);
  const double f = a_ * st + c_ * t * st + d_ * t * ct;
  const double fp = a_ * ct + c_ * (st + t * ct) + d_ * (ct - t * st);
  return fp * p.e_r - f * p.e_theta;
}

Eigen::Matrix2d CornerStokesFlow::gradient(const Eigen::Vector2d& x) const {
  // The velocity depends on theta only; in the local frame du/dtheta = (f'' + f)(cos, sin)
  // with f'' + f = 2 (C cos - D sin), and grad theta = e_theta / r.
  const Polar p = polar(x);
  const double t = p.theta;
  const double g = 2.0 * (c_ * std::cos(t) - d_ * std::sin(t));
  const Eigen::Vector2d du_dtheta = g * (std::cos(t) * e0_ + std::sin(t) * e1_);
  return du_dtheta * (p.e_theta / p.r).transpose();
}

double CornerStokesFlow::pressure(const Eigen::Vector2d& x, double nu) const {
  // p and nu*omega are harmonic conjugates (p - i nu omega analytic); with omega =
  // -2 (C cos - D sin) / r this gives p = 2 nu (D cos + C sin) / r in a right-handed frame;
  // the reflection of a left-handed frame flips the sign of omega but not of p.
  const Polar p = polar(x);
  return 2.0 * nu * (d_ * std::cos(p.theta) + c_ * std::sin(p.theta)) / p.r;
}

}  // namespace meshfree
