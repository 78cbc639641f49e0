// Taylor's Stokes flow in a wedge with one wall sliding along itself (the "scraper" solution,
// stream function psi = r f(theta), f = A sin + C theta sin + D theta cos): the leading
// singular part of the lid-driven cavity at each lid corner, subtracted as in Botella & Peyret
// (1998) so that the solver carries only the smoother remainder. Invariant: the velocity is
// divergence-free and nu lap u = grad p exactly; it is U t on the sliding wall, 0 on the fixed.
#pragma once

#include <Eigen/Core>

namespace meshfree {

class CornerStokesFlow {
 public:
  // corner: the wedge's apex; sliding: unit vector along the sliding wall (away from the
  // apex); fixed: unit vector along the fixed wall; the wall moves with velocity speed*sliding.
  // The wedge angle is the angle between the two directions (in (0, pi)).
  CornerStokesFlow(const Eigen::Vector2d& corner, const Eigen::Vector2d& sliding,
                   const Eigen::Vector2d& fixed, double speed);

  Eigen::Vector2d velocity(const Eigen::Vector2d& x) const;
  // rows: components (u, v); columns: d/dx, d/dy.
  Eigen::Matrix2d gradient(const Eigen::Vector2d& x) const;
  // The kinematic pressure p / rho of the Stokes balance nu lap u = grad p (zero far away).
  double pressure(const Eigen::Vector2d& x, double nu) const;

 private:
  struct Polar {
    double r, theta;
    Eigen::Vector2d e_r, e_theta;  // physical unit vectors
  };
  Polar polar(const Eigen::Vector2d& x) const;
  Eigen::Vector2d corner_, e0_, e1_;  // apex; orthonormal local frame (e1_ toward the fixed wall)
  double a_ = 0.0, c_ = 0.0, d_ = 0.0;
};

}  // namespace meshfree
