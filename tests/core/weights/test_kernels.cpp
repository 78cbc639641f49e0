// Kernels W3, W4, W5 in 1D/2D/3D (SPEC §2): normalisation, zero first moment, the gradient's
// first moment (-1 per axis, which a symmetric check alone misses), and W', W'', dW/dh against
// finite differences.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/weights/kernels.hpp"

using namespace meshfree;

namespace {

// Composite Simpson rule on [a, b] with m (even) intervals.
template <class F>
double simpson(F f, double a, double b, int m) {
  const double h = (b - a) / m;
  double s = f(a) + f(b);
  for (int k = 1; k < m; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
  return s * h / 3.0;
}

}  // namespace

TEMPLATE_TEST_CASE("kernel integrates to one in 1D 2D and 3D", "[core][kernels]", KernelW3,
                   KernelW4, KernelW5) {
  const double h = 0.37;
  const double R = TestType::support * h;
  // Piecewise polynomials with breaks at integer q: integrate each piece exactly with Simpson.
  const int pieces = static_cast<int>(TestType::support);
  double i1 = 0, i2 = 0, i3 = 0;
  for (int p = 0; p < pieces; ++p) {
    const double a = p * h, b = (p + 1) * h;
    i1 += 2.0 * simpson([&](double r) { return TestType::w(r, h, 1); }, a, b, 1000);
    i2 += simpson([&](double r) { return 2.0 * M_PI * r * TestType::w(r, h, 2); }, a, b, 1000);
    i3 += simpson([&](double r) { return 4.0 * M_PI * r * r * TestType::w(r, h, 3); }, a, b, 1000);
  }
  CHECK(i1 == Approx(1.0).epsilon(1e-11));
  CHECK(i2 == Approx(1.0).epsilon(1e-11));
  CHECK(i3 == Approx(1.0).epsilon(1e-11));
  CHECK(TestType::w(R * 1.0001, h, 2) == 0.0);
}

TEMPLATE_TEST_CASE("kernel moments on a Cartesian lattice in 2D", "[core][kernels]", KernelW3,
                   KernelW4, KernelW5) {
  // A fine lattice offset from the origin, so nothing cancels by construction of the points.
  const double h = 0.5, R = TestType::support * h, step = R / 200.0;
  const double cx = 0.3 * step, cy = -0.2 * step;
  double m0 = 0, mx = 0, my = 0, gxx = 0, gyy = 0, gxy = 0;
  for (int a = -260; a <= 260; ++a)
    for (int b = -260; b <= 260; ++b) {
      const double x = a * step + cx, y = b * step + cy, r = std::hypot(x, y);
      if (r >= R || r == 0.0) continue;
      const double w = TestType::w(r, h, 2) * step * step;
      const double dw = TestType::dw_dr(r, h, 2) * step * step;
      m0 += w;
      mx += x * w;
      my += y * w;
      // integral of x d/dx W = -1 (by parts), of x d/dy W = 0
      gxx += x * dw * x / r;
      gyy += y * dw * y / r;
      gxy += x * dw * y / r;
    }
  CHECK(m0 == Approx(1.0).epsilon(1e-4));
  CHECK(std::abs(mx) < 1e-5 * h);
  CHECK(std::abs(my) < 1e-5 * h);
  CHECK(gxx == Approx(-1.0).epsilon(1e-4));
  CHECK(gyy == Approx(-1.0).epsilon(1e-4));
  CHECK(std::abs(gxy) < 1e-5);
}

TEMPLATE_TEST_CASE("kernel derivatives match finite differences", "[core][kernels]", KernelW3,
                   KernelW4, KernelW5) {
  const double h = 0.8, eps = 1e-6;
  for (int dim = 1; dim <= 3; ++dim) {
    for (double q = 0.05; q < TestType::support; q += 0.0731) {
      const double r = q * h;
      const double fd1 = (TestType::w(r + eps, h, dim) - TestType::w(r - eps, h, dim)) / (2 * eps);
      const double fd2 =
          (TestType::dw_dr(r + eps, h, dim) - TestType::dw_dr(r - eps, h, dim)) / (2 * eps);
      const double fd3 =
          (TestType::d2w_dr2(r + eps, h, dim) - TestType::d2w_dr2(r - eps, h, dim)) / (2 * eps);
      const double fdh = (TestType::w(r, h + eps, dim) - TestType::w(r, h - eps, dim)) / (2 * eps);
      const double scale = TestType::alpha(h, dim);
      INFO("dim " << dim << " q " << q);
      CHECK(TestType::dw_dr(r, h, dim) == Approx(fd1).margin(1e-7 * scale));
      CHECK(TestType::d2w_dr2(r, h, dim) == Approx(fd2).margin(1e-6 * scale));
      CHECK(TestType::d3w_dr3(r, h, dim) == Approx(fd3).margin(1e-5 * scale));
      CHECK(TestType::dw_dh(r, h, dim) == Approx(fdh).margin(1e-7 * scale));
    }
  }
}

TEST_CASE("runtime kernel dispatch matches the value types", "[core][kernels][quick]") {
  for (const char* name : {"W3", "W4", "W5"}) {
    const Kernel k = Kernel::from_name(name);
    CHECK(k.name() == name);
    const double r = 0.7, h = 0.45;
    if (k.type() == KernelType::W3) CHECK(k.dw_dh(r, h, 2) == KernelW3::dw_dh(r, h, 2));
    if (k.type() == KernelType::W4) CHECK(k.d2w_dr2(r, h, 3) == KernelW4::d2w_dr2(r, h, 3));
    if (k.type() == KernelType::W5) CHECK(k.d3w_dr3(r, h, 2) == KernelW5::d3w_dr3(r, h, 2));
    if (k.type() == KernelType::W5) CHECK(k.w(r, h, 1) == KernelW5::w(r, h, 1));
  }
  CHECK(Kernel::from_name("W5").support() == 3.0);
  CHECK_THROWS_WITH(Kernel::from_name("W6"), Catch::Contains("--kernel = W6"));
}
