// GSPH's fourth-order Laplacian (--gsph-laplacian quartic,
// core/weights/fourth_order_laplacian.hpp): at nodes whose stencil is point-symmetric the positive
// Laplacian's row corrected to be exact on quartics (2D and 3D grids, W3, W4, W5), converging at
// order 4 where the positive row converges at order 2; elsewhere the positive row itself, bit for
// bit.
#include <catch2/catch.hpp>
#include <cmath>

#include "adapt/spacing_layout.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "core/weights/fourth_order_laplacian.hpp"
#include "core/weights/stencils.hpp"
#include "support/gsph_method.hpp"
#include "support/symmetric_stencil.hpp"

using namespace meshfree;

namespace {

using test::symmetric_stencil;
constexpr auto& kKernels = test::kGsphKernels;
MethodParams gsph(KernelType k, GsphLaplacian lap) { return test::gsph_method(k, lap); }

// A quartic with every monomial of degrees 0-4 in x, y (and z), and its Laplacian.
double quartic(const Eigen::Vector3d& p) {
  const double x = p[0], y = p[1], z = p[2];
  return 0.3 + x - 0.4 * y + 0.5 * x * x - 0.8 * x * y + 0.2 * y * y + 0.7 * x * x * x -
         0.6 * x * x * y + 0.9 * x * y * y - 0.3 * y * y * y + 1.1 * x * x * x * x -
         0.7 * x * x * x * y + 0.8 * x * x * y * y - 0.5 * x * y * y * y + 0.6 * y * y * y * y +
         0.4 * z * z * z * z - 0.9 * x * x * z * z + 0.5 * x * y * z * z;
}
double quartic_laplacian(const Eigen::Vector3d& p, int dim) {
  const double x = p[0], y = p[1], z = p[2];
  const double xx =
      1.0 + 4.2 * x - 1.2 * y + 13.2 * x * x - 4.2 * x * y + 1.6 * y * y - 1.8 * z * z;
  const double yy = 0.4 + 1.8 * x - 1.8 * y + 1.6 * x * x - 3.0 * x * y + 7.2 * y * y;
  const double zz = 4.8 * z * z - 1.8 * x * x + 1.0 * x * y;  // d2/dz2, in 3D only
  return xx + yy + (dim == 3 ? zz : 0.0);
}

Eigen::Vector3d position(const NodeSet& n, Index i) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int a = 0; a < n.dim(); ++a) p[a] = n.coord(i, a);
  return p;
}

}  // namespace

TEST_CASE("point_symmetric tells symmetric stencils from the others",
          "[core][gsph-quartic][quick]") {
  Eigen::MatrixXd cross(2, 5);
  cross << 0, 1, -1, 0, 0, 0, 0, 0, 1, -1;
  CHECK(point_symmetric(cross));
  cross(0, 1) = 1.0 + 1e-6;
  CHECK_FALSE(point_symmetric(cross));
}

TEST_CASE("the quartic GSPH Laplacian is exact on quartics at symmetric interior nodes",
          "[core][gsph-quartic]") {
  for (int dim : {2, 3}) {
    const NodeSet nodes = uniform_grid(dim, dim == 2 ? 15 : 9);
    Eigen::VectorXd f(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) f[i] = quartic(position(nodes, i));
    for (KernelType k : kKernels) {
      auto engine = make_engine(gsph(k, GsphLaplacian::Quartic), dim);
      Stencils st;
      const Operators D = build_operators(nodes, *engine, {}, nullptr, &st);
      auto positive = make_engine(gsph(k, GsphLaplacian::Positive), dim);
      const Eigen::VectorXd lap = D[Op::Laplacian] * f;
      const Eigen::VectorXd lap_positive = build_operators(nodes, *positive)[Op::Laplacian] * f;
      double worst = 0.0, worst_positive = 0.0;
      Index symmetric = 0;
      for (Index i = 0; i < nodes.size(); ++i) {
        if (nodes.is_boundary(i) || !symmetric_stencil(nodes, st, i)) continue;
        ++symmetric;
        const double exact = quartic_laplacian(position(nodes, i), dim);
        worst = std::max(worst, std::abs(lap[i] - exact));
        worst_positive = std::max(worst_positive, std::abs(lap_positive[i] - exact));
      }
      INFO(dim << "D " << Kernel(k).name() << ": " << symmetric
               << " symmetric interior nodes, quartic " << worst << ", positive "
               << worst_positive);
      CHECK(symmetric >= (dim == 2 ? 81 : 27));
      CHECK(worst < 1e-7);
      CHECK(worst_positive > 1e-3);  // the positive row is not (the check can fail)
    }
  }
}

TEST_CASE("the quartic GSPH Laplacian converges at order 4 on a uniform grid",
          "[core][gsph-quartic][quick]") {
  // Measured (W3, sin(2x + 1) cos(3y - 0.5), nodes at least 0.25 from the walls, 21^2 -> 41^2):
  // quartic order 4.0, positive 2.0.
  auto error = [](int n, GsphLaplacian lap) {
    const NodeSet nodes = uniform_grid(2, n);
    Eigen::VectorXd f(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i)
      f[i] = std::sin(2.0 * nodes.coord(i, 0) + 1.0) * std::cos(3.0 * nodes.coord(i, 1) - 0.5);
    auto engine = make_engine(gsph(KernelType::W3, lap), 2);
    const Eigen::VectorXd l = build_operators(nodes, *engine)[Op::Laplacian] * f;
    double e = 0.0;
    for (Index i = 0; i < nodes.size(); ++i) {
      const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
      if (std::min({x, y, 1.0 - x, 1.0 - y}) < 0.25) continue;
      e = std::max(e, std::abs(l[i] + 13.0 * f[i]));
    }
    return e;
  };
  const double q = std::log2(error(21, GsphLaplacian::Quartic) / error(41, GsphLaplacian::Quartic));
  const double p =
      std::log2(error(21, GsphLaplacian::Positive) / error(41, GsphLaplacian::Positive));
  INFO("order: quartic " << q << ", positive " << p);
  CHECK(q > 3.7);
  CHECK(p < 2.3);
}

TEST_CASE("on stencils that are not point-symmetric the quartic Laplacian is the positive one",
          "[core][gsph-quartic][quick]") {
  const NodeSet nodes = spacing_function_layout([](double x, double y) {
    return 0.06 * (1.0 + 0.4 * std::sin(2.0 * M_PI * (x + 0.3)) * std::sin(2.0 * M_PI * (y + 0.8)));
  });
  for (KernelType k : kKernels) {
    auto q = make_engine(gsph(k, GsphLaplacian::Quartic), 2);
    auto p = make_engine(gsph(k, GsphLaplacian::Positive), 2);
    Stencils st;
    const Operators Dq = build_operators(nodes, *q, {}, nullptr, &st);
    const Operators Dp = build_operators(nodes, *p);
    Index symmetric = 0;
    for (Index i = 0; i < nodes.size(); ++i)
      symmetric += !nodes.is_boundary(i) && symmetric_stencil(nodes, st, i);
    INFO(Kernel(k).name() << ": " << symmetric << " symmetric interior stencils of "
                          << nodes.size());
    CHECK(symmetric == 0);
    CHECK((Dq[Op::Laplacian] - Dp[Op::Laplacian]).norm() == 0.0);
    CHECK((Dq[Op::Dx] - Dp[Op::Dx]).norm() == 0.0);
  }
}
