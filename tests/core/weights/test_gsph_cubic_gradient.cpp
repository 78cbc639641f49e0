// GSPH's order-3 gradient (GsphParams::order = 3, --gsph-order 3): the joint Taylor
// system with the cubic terms and the third kernel derivatives as test functions. It is exact on
// cubics at interior nodes (uniform 2D and 3D grids, scattered 2D layouts, there except where its
// rows exceed the gradient bound and keep order 2), where the paper's order-2 gradient is not; it
// converges at order >= 2.2 on refined scattered nodes, well below order 2's errors; and the
// Hessian and Laplacian rows stay those of order 2.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>

#include "adapt/spacing_layout.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "support/gsph_method.hpp"
#include "support/smooth_field.hpp"

using namespace meshfree;

namespace {

constexpr auto& kKernels = test::kGsphKernels;
MethodParams gsph(KernelType k, int order) {
  return test::gsph_method(k, GsphLaplacian::Auto, order);
}

NodeSet scattered(double h0) {
  return spacing_function_layout([=](double x, double y) {
    return h0 * (1.0 + 0.4 * std::sin(2.0 * M_PI * (x + 0.17)) * std::sin(2.0 * M_PI * (y + 0.61)));
  });
}

double cubic(const NodeSet& n, Index i) {
  const double x = n.coord(i, 0), y = n.coord(i, 1), z = n.dim() > 2 ? n.coord(i, 2) : 0.0;
  return 0.2 + x - 0.5 * y + 0.7 * x * x * x - 1.1 * x * x * y + 0.6 * x * y * y - 0.9 * y * y * y +
         0.8 * x * y * z - 0.4 * z * z * z + 0.3 * x * x;
}
double cubic_dx(const NodeSet& n, Index i) {
  const double x = n.coord(i, 0), y = n.coord(i, 1), z = n.dim() > 2 ? n.coord(i, 2) : 0.0;
  return 1.0 + 2.1 * x * x - 2.2 * x * y + 0.6 * y * y + 0.8 * y * z + 0.6 * x;
}
double cubic_dy(const NodeSet& n, Index i) {
  const double x = n.coord(i, 0), y = n.coord(i, 1), z = n.dim() > 2 ? n.coord(i, 2) : 0.0;
  return -0.5 - 1.1 * x * x + 1.2 * x * y - 2.7 * y * y + 0.8 * x * z;
}

// Largest |D f - f'| for the cubic above, d/dx and d/dy, over the interior nodes whose stencils
// hold at least 3 more nodes than the cubic system's unknowns (9 in 2D, 19 in 3D) and whose rows
// are not order 2's: a node keeps order 2 where its cubic system is singular (on the scattered
// layout below: one node of 186, 9 neighbours near a corner, W4) and, on scattered nodes, where
// the cubic rows exceed the gradient bound of core/weights/gsph_weights.cpp. fraction: the share of
// interior nodes within 1e-8; kept: the share whose d/dx and d/dy rows are order 2's (given
// order2, the order-2 operators on the same nodes).
struct CubicError {
  double max = 0.0, max_all = 0.0, fraction = 0.0, kept = 0.0;
};
bool same_row(const SparseMatrix& a, const SparseMatrix& b, Index i) {
  return (a.row(i) - b.row(i)).norm() <= 1e-12 * a.row(i).norm();
}
struct Build {
  Operators ops;
  Stencils stencils;
};
Build build(const NodeSet& nodes, const MethodParams& p) {
  auto engine = make_engine(p, nodes.dim());
  Build b;
  b.ops = build_operators(nodes, *engine, {}, nullptr, &b.stencils);
  return b;
}
CubicError cubic_gradient_error(const NodeSet& nodes, const Build& b,
                                const Operators* order2 = nullptr) {
  const Operators& D = b.ops;
  const Stencils& stencils = b.stencils;
  Eigen::VectorXd f(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i) f[i] = cubic(nodes, i);
  const Eigen::VectorXd fx = D[Op::Dx] * f, fy = D[Op::Dy] * f;
  const std::size_t unknowns = nodes.dim() == 2 ? 9 : 19;
  CubicError e;
  int interior = 0, exact = 0, kept = 0;
  for (Index i = 0; i < nodes.size(); ++i) {
    if (nodes.is_boundary(i)) continue;
    const double ei =
        std::max(std::abs(fx[i] - cubic_dx(nodes, i)), std::abs(fy[i] - cubic_dy(nodes, i)));
    ++interior;
    exact += ei < 1e-8;
    e.max_all = std::max(e.max_all, ei);
    const bool order_two = order2 && same_row(D[Op::Dx], (*order2)[Op::Dx], i) &&
                           same_row(D[Op::Dy], (*order2)[Op::Dy], i);
    kept += order_two;
    if (stencils.of(i).size() >= unknowns + 3 && !order_two) e.max = std::max(e.max, ei);
  }
  e.fraction = static_cast<double>(exact) / interior;
  e.kept = static_cast<double>(kept) / interior;
  return e;
}

}  // namespace

TEST_CASE("GSPH order-3 gradient is exact on cubics at interior nodes, order 2 is not",
          "[core][gsph-order][quick]") {
  const NodeSet grid2 = uniform_grid(2, 13), grid3 = uniform_grid(3, 7), layout = scattered(0.08);
  REQUIRE_FALSE(layout.is_tensor_grid());
  for (KernelType k : kKernels) {
    INFO(Kernel(k).name());
    for (const NodeSet* nodes : {&grid2, &grid3, &layout}) {
      INFO(nodes->dim() << "D, " << nodes->size() << " nodes"
                        << (nodes->is_tensor_grid() ? "" : ", scattered"));
      const Build b2 = build(*nodes, gsph(k, 2));
      const CubicError e3 = cubic_gradient_error(*nodes, build(*nodes, gsph(k, 3)), &b2.ops),
                       e2 = cubic_gradient_error(*nodes, b2);
      INFO("order 3: exact at " << e3.fraction << ", order-2 rows at " << e3.kept
                                << " of the interior nodes");
      CHECK(e3.max < 1e-8);
      CHECK(e3.fraction >= (nodes->is_tensor_grid() ? 0.99 : 0.95));
      CHECK(e3.fraction + e3.kept >= 0.99);
      CHECK(e2.max_all > 1e-3);
      CHECK(e2.fraction < 0.5);
    }
  }
}

TEST_CASE("GSPH order 3 leaves the Hessian and Laplacian rows of order 2",
          "[core][gsph-order][quick]") {
  const NodeSet nodes = scattered(0.08);
  for (KernelType k : kKernels) {
    auto e2 = make_engine(gsph(k, 2), 2), e3 = make_engine(gsph(k, 3), 2);
    const Operators a = build_operators(nodes, *e2), b = build_operators(nodes, *e3);
    INFO(Kernel(k).name());
    for (Op op : {Op::Dxx, Op::Dxy, Op::Laplacian})
      CHECK((a[op] - b[op]).norm() <= 1e-12 * a[op].norm());
    CHECK((a[Op::Dx] - b[Op::Dx]).norm() > 1e-3 * a[Op::Dx].norm());
  }
}

TEST_CASE("GSPH order-3 d/dx converges at order >= 2.2 on scattered nodes, below order 2's errors",
          "[core][gsph-order]") {
  // Orders over h0 = 0.1, 0.05, 0.025, interior nodes. Measured RMS / max-norm orders, order 3:
  // W3 2.63 / 1.65, W4 2.31 / 1.33, W5 3.19 / 1.83; order 2: W3 1.95 / 1.85, W4 1.98 / 1.49,
  // W5 1.94 / 1.83. The max norm is set by the 1.5-4.5 % of nodes whose cubic rows exceed the
  // gradient bound and keep order 2 (core/weights/gsph_weights.cpp; before the bound: W3 3.11
  // / 2.10, W4 2.98 / 1.96, W5 3.78 / 3.21). Order 3's errors against order 2's, RMS: at most 0.20
  // (W3), 0.18 (W4), 0.085 (W5) of them; max: at most 0.49, 0.55 and 0.11.
  const auto f = test::smooth_field;
  const auto fx = test::smooth_field_dx;
  const double h0[] = {0.1, 0.05, 0.025};
  for (KernelType k : kKernels) {
    std::array<Eigen::Array<double, 3, 2>, 2> err;  // order 2, order 3: RMS and max per level
    for (int order : {2, 3}) {
      for (int level = 0; level < 3; ++level) {
        const NodeSet nodes = scattered(h0[level]);
        auto engine = make_engine(gsph(k, order), 2);
        const Operators D = build_operators(nodes, *engine);
        Eigen::VectorXd u(nodes.size());
        for (Index i = 0; i < nodes.size(); ++i) u[i] = f(nodes.coord(i, 0), nodes.coord(i, 1));
        const Eigen::VectorXd ux = D[Op::Dx] * u;
        double s = 0.0, m = 0.0;
        int count = 0;
        for (Index i = 0; i < nodes.size(); ++i) {
          if (nodes.is_boundary(i)) continue;
          const double e = std::abs(ux[i] - fx(nodes.coord(i, 0), nodes.coord(i, 1)));
          s += e * e;
          m = std::max(m, e);
          ++count;
        }
        err[order - 2].row(level) << std::sqrt(s / count), m;
      }
    }
    const Eigen::Array2d order = (err[1].row(0) / err[1].row(2)).log() / std::log(h0[0] / h0[2]);
    INFO(Kernel(k).name() << ": order 3's orders RMS " << order[0] << ", max " << order[1]
                          << "; errors\n"
                          << err[1].transpose() << "\norder 2's\n"
                          << err[0].transpose());
    CHECK(order[0] >= 2.2);
    CHECK((err[1].col(0) <= 0.25 * err[0].col(0)).all());
    CHECK((err[1].col(1) <= 0.7 * err[0].col(1)).all());
  }
}

TEST_CASE("the GSPH order (--gsph-order) is 2 or 3, and 3 only with the joint form",
          "[core][gsph-order][quick]") {
  GsphParams p;
  p.order = 4;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("--gsph-order = 4"));
  p.order = 3;
  p.form = GsphForm::Sequential;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("--gsph-form joint"));
  p.form = GsphForm::Joint;
  CHECK_NOTHROW(p.validate());
}
