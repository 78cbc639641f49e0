// Taylor's corner Stokes flow (problems/cases/corner_stokes_flow.hpp), checked by finite
// differences: divergence-free, nu lap u = grad p, the analytic gradient, and the wall values (the
// sliding wall moves with the given speed, the fixed wall is at rest) for right-angled and other
// wedges.
#include <catch2/catch.hpp>
#include <cmath>

#include "problems/cases/corner_stokes_flow.hpp"

using namespace meshfree;

namespace {

Eigen::Matrix2d fd_gradient(const CornerStokesFlow& f, const Eigen::Vector2d& x, double h) {
  Eigen::Matrix2d g;
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    e[j] = h;
    g.col(j) = (f.velocity(x + e) - f.velocity(x - e)) / (2.0 * h);
  }
  return g;
}

}  // namespace

TEST_CASE("corner Stokes flow solves the Stokes equations with the wall data",
          "[problems][cavity][quick]") {
  const double nu = 0.01, speed = 1.5;
  struct Wedge {
    Eigen::Vector2d apex, sliding, fixed;
  };
  const Wedge wedges[] = {{{0.0, 1.0}, {1.0, 0.0}, {0.0, -1.0}},   // the cavity's left lid corner
                          {{1.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}},  // its right lid corner
                          {{0.2, -0.3}, {0.6, 0.8}, {-0.8, 0.6}},  // rotated, right-handed
                          {{0.0, 0.0}, {1.0, 0.0}, {std::cos(2.0), std::sin(2.0)}}};  // 2 rad wedge
  for (const Wedge& w : wedges) {
    const CornerStokesFlow f(w.apex, w.sliding, w.fixed, speed);
    const Eigen::Vector2d s = w.sliding.normalized(), fx = w.fixed.normalized();
    for (double r : {0.05, 0.3, 1.0}) {
      CHECK((f.velocity(w.apex + r * s) - speed * s).norm() < 1e-12);
      CHECK(f.velocity(w.apex + r * fx).norm() < 1e-12);
    }
    // Interior points of the wedge: bisector and off-bisector directions.
    const Eigen::Vector2d b = (s + fx).normalized(), q = (3.0 * s + fx).normalized();
    for (const Eigen::Vector2d& x :
         {Eigen::Vector2d(w.apex + 0.2 * b), Eigen::Vector2d(w.apex + 0.7 * q)}) {
      const double h = 1e-4;
      const Eigen::Matrix2d g = f.gradient(x), gfd = fd_gradient(f, x, h);
      CHECK((g - gfd).norm() < 1e-6 * std::max(1.0, g.norm()));
      CHECK(std::abs(g.trace()) < 1e-10 * g.norm());
      // nu lap u - grad p = 0 by second differences.
      const double hh = 1e-3;
      Eigen::Vector2d lap = -4.0 * f.velocity(x), gp;
      for (int j = 0; j < 2; ++j) {
        Eigen::Vector2d e = Eigen::Vector2d::Zero();
        e[j] = hh;
        lap += f.velocity(x + e) + f.velocity(x - e);
        gp[j] = (f.pressure(x + e, nu) - f.pressure(x - e, nu)) / (2.0 * hh);
      }
      lap /= hh * hh;
      INFO("nu lap u " << (nu * lap).transpose() << ", grad p " << gp.transpose());
      CHECK((nu * lap - gp).norm() < 1e-4 * gp.norm());
      CHECK(gp.norm() > 1e-3);  // the check above is not vacuous
    }
  }
}

TEST_CASE("corner Stokes flow rejects a degenerate wedge", "[problems][cavity][quick]") {
  CHECK_THROWS(CornerStokesFlow({0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}, 1.0));
  CHECK_THROWS(CornerStokesFlow({0.0, 0.0}, {1.0, 0.0}, {-1.0, 0.0}, 1.0));
}
