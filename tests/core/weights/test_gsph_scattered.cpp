// GSPH on scattered and CGAL-adapted nodes: the default Laplacian there (the positive
// kernel Laplacian, core/weights/positive_laplacian.hpp) keeps the Dirichlet heat operator's
// spectrum in the left half plane for W3, W4 and W5 on five random spacing-function layouts and
// five random adapted Delaunay node sets, where the paper's Taylor Laplacian reaches far into the
// right half plane; it is exact on quadratics; and d/dx and the Laplacian converge at orders >= 1.8
// and
// >= 0.8 on refined scattered nodes.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "adapt/delaunay_nodes.hpp"
#include "adapt/graded_layouts.hpp"
#include "adapt/node_layouts.hpp"
#include "adapt/spacing_layout.hpp"
#include "core/boundary/boundary_conditions.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "support/gsph_method.hpp"
#include "support/laplacian_spectrum.hpp"
#include "support/smooth_field.hpp"
#include "support/symmetric_stencil.hpp"

using namespace meshfree;
using meshfree::test::max_real_eigenvalue;

namespace {

// A spacing-function layout whose spacing varies by a random 30-60 % about h0 (random phases).
NodeSet random_scattered(unsigned seed, double h0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double p1 = u(rng), p2 = u(rng), a = 0.3 + 0.3 * u(rng);
  return spacing_function_layout([=](double x, double y) {
    return h0 * (1.0 + a * std::sin(2.0 * M_PI * (x + p1)) * std::sin(2.0 * M_PI * (y + p2)));
  });
}

// A 9^2 lattice refined twice by CGAL insertion inside a random disc (three marking passes).
NodeSet random_adapted(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DelaunayNodes2d mesh(9, 0.0, 1.0, 2);
  AdaptParams ap;
  ap.max_levels = 2;
  const double cx = u(rng), cy = u(rng), r = 0.15 + 0.2 * u(rng);
  for (int pass = 0; pass < 3; ++pass) {
    const NodeSet nodes = mesh.node_set();
    Eigen::VectorXd ind(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i)
      ind[i] = std::hypot(nodes.coord(i, 0) - cx, nodes.coord(i, 1) - cy) < r ? 100.0 : 0.0;
    mesh.adapt(ind, ap);
  }
  return mesh.node_set();
}

constexpr auto& kKernels = test::kGsphKernels;
MethodParams gsph(KernelType k, GsphLaplacian lap = GsphLaplacian::Auto) {
  return test::gsph_method(k, lap);
}

}  // namespace

TEST_CASE("GSPH heat operator is stable on scattered and adapted nodes at the default kappa",
          "[core][stability][gsph-scattered]") {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const NodeSet scattered = random_scattered(seed, 0.06);
    const NodeSet adapted = random_adapted(seed);
    REQUIRE_FALSE(scattered.is_tensor_grid());
    REQUIRE(adapted.size() > 81 + 40);
    for (KernelType k : kKernels) {
      INFO(Kernel(k).name() << " seed " << seed << ": " << scattered.size() << " scattered, "
                            << adapted.size() << " adapted nodes");
      CHECK(max_real_eigenvalue(scattered, gsph(k)) <= 1e-8);
      CHECK(max_real_eigenvalue(adapted, gsph(k)) <= 1e-8);
    }
  }
}

TEST_CASE("GSPH heat operator is stable on a CGAL-adapted 3D node set",
          "[core][stability][gsph-scattered][quick]") {
  // Measured on these 378 nodes, max Re lambda dx^2 of the Taylor Laplacian: W3 +2.5, W4 +6.2, W5
  // +0.70.
  DelaunayNodes3d mesh(6, 0.0, 1.0, 1);
  AdaptParams ap;
  ap.max_levels = 1;
  for (int pass = 0; pass < 2; ++pass) {
    const NodeSet nodes = mesh.node_set();
    Eigen::VectorXd ind(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i)
      ind[i] = (nodes.point(i) - Eigen::Vector3d(0.4, 0.5, 0.45)).norm() < 0.3 ? 100.0 : 0.0;
    mesh.adapt(ind, ap);
  }
  const NodeSet nodes = mesh.node_set();
  REQUIRE(nodes.size() > 6 * 6 * 6 + 50);
  for (KernelType k : kKernels) {
    const double taylor = max_real_eigenvalue(nodes, gsph(k, GsphLaplacian::Taylor));
    INFO(Kernel(k).name() << ", " << nodes.size() << " nodes; Taylor: " << taylor);
    CHECK(max_real_eigenvalue(nodes, gsph(k)) <= 1e-8);
  }
}

TEST_CASE("the paper's Taylor Laplacian is unstable on the same nodes (the check can fail)",
          "[core][stability][gsph-scattered][quick]") {
  // Measured max Re lambda dx^2 over the five seeds, scattered / adapted: W3 +1.2 / +2.1,
  // W4 +125 / +14.8, W5 +0.13 / +0.26 (all seeds positive for W4 and W5; kappa 1.25 and 1.0,
  // the 2D defaults then). W5 at its 2D default 0.9 is stable on seed 3 (-0.021 / -0.012), so
  // the check runs it at 1.0.
  for (KernelType k : {KernelType::W4, KernelType::W5}) {
    INFO(Kernel(k).name());
    MethodParams p = gsph(k, GsphLaplacian::Taylor);
    p.gsph.kappa = k == KernelType::W5 ? 1.0 : 0.0;
    CHECK(max_real_eigenvalue(random_scattered(3, 0.06), p) > 0.04);
    CHECK(max_real_eigenvalue(random_adapted(3), p) > 0.04);
  }
}

TEST_CASE("GSPH on scattered nodes: gradient and Laplacian exact on quadratics",
          "[core][gsph-scattered][quick]") {
  const NodeSet nodes = random_scattered(2, 0.08);
  Eigen::VectorXd f(nodes.size());
  const auto q = [](double x, double y) {
    return 0.3 + 1.1 * x - 0.7 * y + 0.9 * x * x - 1.3 * x * y + 0.4 * y * y;
  };
  for (Index i = 0; i < nodes.size(); ++i) f[i] = q(nodes.coord(i, 0), nodes.coord(i, 1));
  for (KernelType k : kKernels) {
    auto engine = make_engine(gsph(k), 2);
    const Operators D = build_operators(nodes, *engine);
    const Eigen::VectorXd fx = D[Op::Dx] * f, lap = D[Op::Laplacian] * f;
    double ex = 0.0, el = 0.0;
    for (Index i = 0; i < nodes.size(); ++i) {
      if (nodes.is_boundary(i)) continue;
      const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
      ex = std::max(ex, std::abs(fx[i] - (1.1 + 1.8 * x - 1.3 * y)));
      el = std::max(el, std::abs(lap[i] - 2.6));
    }
    INFO(Kernel(k).name());
    CHECK(ex < 1e-9);
    CHECK(el < 1e-7);
  }
}

TEST_CASE("GSPH on scattered nodes: d/dx converges at order >= 1.8, the Laplacian at >= 0.8",
          "[core][gsph-scattered][quick]") {
  // Orders over h0 = 0.1, 0.05, 0.025 (about 120 to 1,900 nodes), interior nodes; measured, RMS
  // d/dx / max d/dx / RMS Laplacian / max Laplacian: W3 1.91 / 1.70 / 1.61 / 0.89, W4 2.01 /
  // 1.41 / 1.62 / 0.95, W5 1.84 / 1.65 / 1.60 / 0.83. The max norm of d/dx follows the worst of
  // the scattered stencils, so the order 1.8 is asserted in the RMS norm.
  const auto f = test::smooth_field;
  const auto fx = test::smooth_field_dx;
  const auto lap = test::smooth_field_laplacian;
  const double h0[] = {0.1, 0.05, 0.025};
  for (KernelType k : kKernels) {
    Eigen::Array<double, 3, 4> err;  // per h0: RMS and max of d/dx, RMS and max of the Laplacian
    for (int level = 0; level < 3; ++level) {
      const NodeSet nodes = random_scattered(4, h0[level]);
      auto engine = make_engine(gsph(k), 2);
      const Operators D = build_operators(nodes, *engine);
      Eigen::VectorXd u(nodes.size());
      for (Index i = 0; i < nodes.size(); ++i) u[i] = f(nodes.coord(i, 0), nodes.coord(i, 1));
      const Eigen::VectorXd ux = D[Op::Dx] * u, ul = D[Op::Laplacian] * u;
      double sx = 0.0, mx = 0.0, sl = 0.0, ml = 0.0;
      int count = 0;
      for (Index i = 0; i < nodes.size(); ++i) {
        if (nodes.is_boundary(i)) continue;
        const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
        const double ex = std::abs(ux[i] - fx(x, y)), el = std::abs(ul[i] - lap(x, y));
        sx += ex * ex;
        sl += el * el;
        mx = std::max(mx, ex);
        ml = std::max(ml, el);
        ++count;
      }
      err.row(level) << std::sqrt(sx / count), mx, std::sqrt(sl / count), ml;
    }
    const Eigen::Array4d order = (err.row(0) / err.row(2)).log() / std::log(h0[0] / h0[2]);
    INFO(Kernel(k).name() << ": orders RMS d/dx " << order[0] << ", max d/dx " << order[1]
                          << ", RMS Laplacian " << order[2] << ", max Laplacian " << order[3]
                          << "; errors at h0 0.025: " << err.row(2));
    CHECK(order[0] >= 1.8);
    CHECK(order[1] >= 1.3);
    CHECK(order[2] >= 1.5);
    CHECK(order[3] >= 0.8);
  }
}

TEST_CASE("GSPH Neumann rows on scattered layouts are led by their own node",
          "[core][gsph-scattered][quick]") {
  // Boundary nodes of scattered and adapted node sets take the kernel-weighted least-squares
  // moments (test functions W times the Taylor monomials). Measured over the dT/dy rows of heat's
  // Neumann side (y = 1), decoupled from each other, at n = 21 / 31 / 41 density: the smallest
  // self weight over the sum of the others' magnitudes W3 0.50 / 0.50 / 0.51, W4 0.40 / 0.40 /
  // 0.26, W5 0.47 / 0.43 / 0.34. With the kernel-derivative test functions W4 went to -0.03
  // (node 89 of the n = 31 layout: -0.45/dx against 15.8/dx), and heat stopped at step 1.
  for (int n : {21, 31, 41}) {
    NodeSet nodes = layout_nodes(NodeLayout::Scattered, Grading::Uniform, n);
    for (Index i = 0; i < nodes.size(); ++i) {
      if (!nodes.is_boundary(i)) continue;
      BoundaryTag t = nodes.tag(i);
      const bool neumann = t.on_side(1, true) && !t.on_side(0, false) && !t.on_side(0, true);
      t.kind = neumann ? BoundaryKind::Neumann : BoundaryKind::Dirichlet;
      if (neumann) t.normal = Eigen::Vector3d(0.0, 1.0, 0.0);
      nodes.set_tag(i, t);
    }
    for (KernelType k : kKernels) {
      auto engine = make_engine(gsph(k), 2);
      const Operators g = neumann_gradient_operators(nodes, *engine, true);
      const SparseMatrix& dy = g[Op::Dy];
      double worst = 1e300;
      int rows = 0;
      for (Index i = 0; i < nodes.size(); ++i) {
        if (nodes.tag(i).kind != BoundaryKind::Neumann) continue;
        double self = 0.0, off = 0.0;
        for (SparseMatrix::InnerIterator it(dy, i); it; ++it) {
          if (it.col() == i)
            self = it.value();
          else
            off += std::abs(it.value());
        }
        worst = std::min(worst, self / off);
        ++rows;
      }
      INFO(Kernel(k).name() << " n " << n << ": " << rows
                            << " Neumann rows, smallest self / sum |off| " << worst);
      CHECK(rows > n / 2);
      CHECK(worst > 0.2);
    }
  }
}

TEST_CASE("GSPH's quartic Laplacian keeps the heat operator stable on adapted nodes and grids",
          "[core][stability][gsph-scattered][gsph-quartic]") {
  // The fourth-order rows (core/weights/fourth_order_laplacian.hpp) are not positive; they are
  // taken at the point-symmetric stencils only (on these adapted sets their uniform parts: at least
  // 30 %, 24 % and 9 % of the interior nodes for W3, W4, W5). Measured max Re lambda dx^2 over the
  // five seeds: W3 -0.0126, W4 -0.0126, W5 -0.0125; on the 21^2 grid -0.049 for each.
  for (KernelType k : kKernels) {
    double worst = -1e300;
    double least_share = 1.0;
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const NodeSet nodes = random_adapted(seed);
      worst = std::max(worst, max_real_eigenvalue(nodes, gsph(k, GsphLaplacian::Quartic)));
      // the share of interior nodes with a point-symmetric stencil (the fourth-order rows)
      auto engine = make_engine(gsph(k, GsphLaplacian::Quartic), 2);
      Stencils st;
      build_operators(nodes, *engine, {}, nullptr, &st);
      Index symmetric = 0, interior = 0;
      for (Index i = 0; i < nodes.size(); ++i) {
        if (nodes.is_boundary(i)) continue;
        ++interior;
        symmetric += test::symmetric_stencil(nodes, st, i);
      }
      least_share =
          std::min(least_share, static_cast<double>(symmetric) / static_cast<double>(interior));
    }
    const double grid = max_real_eigenvalue(uniform_grid(2, 21), gsph(k, GsphLaplacian::Quartic));
    INFO(Kernel(k).name() << ": adapted " << worst << " (symmetric stencils: at least "
                          << least_share << " of the interior), 21^2 grid " << grid);
    CHECK(least_share > 0.05);
    CHECK(worst <= 1e-8);
    CHECK(grid <= 1e-8);
  }
}

TEST_CASE("GSPH's gradient rows stay bounded on the 3D front's adapted nodes, W4 included",
          "[core][stability][gsph-scattered]") {
  // A 9^3 lattice refined twice by CGAL insertion in the band |x + y + z - 0.5| < 0.15 (the 3D
  // front's kind of node set: 2565 nodes, 1654 interior). The Liu quartic W4 changes the sign of
  // W' at q = 1.8, and before the gradient bound (core/weights/gsph_weights.cpp) its joint system
  // was near-singular at some nodes: dx sum_j |D_ij| up to 55.8, and -(a . grad) with a along the
  // diagonal had max Re lambda dx_min = +2.7 (W3 0.64, W5 0.78); burgers3d-adaptive with W4 left
  // [0, 1] at every kappa tried. With the bound: dx sum |D| at most W3 4.1, W4 4.5, W5 5.5, and
  // W4's advection +0.67. (No GSPH, nor the positive Laplacian, makes pure advection on adapted
  // nodes exactly stable: viscosity damps these modes on the front.)
  DelaunayNodes3d mesh(9, 0.0, 1.0, 2);
  AdaptParams ap;
  ap.max_levels = 2;
  for (int pass = 0; pass <= 2; ++pass) {
    const NodeSet nodes = mesh.node_set();
    Eigen::VectorXd ind(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i)
      ind[i] = std::abs(nodes.coord(i, 0) + nodes.coord(i, 1) + nodes.coord(i, 2) - 0.5) < 0.15
                   ? 100.0
                   : 0.0;
    mesh.adapt(ind, ap);
  }
  const NodeSet nodes = mesh.node_set();
  REQUIRE(nodes.size() > 2000);
  for (KernelType k : kKernels) {
    const MethodParams p = gsph(k);
    auto engine = make_engine(p, 3);
    const Op ops[] = {Op::Dx, Op::Dy, Op::Dz};
    const Operators D = build_operators(nodes, *engine, ops);
    double widest = 0.0;  // max over interior rows of dx_i sum_j |D_ij|
    for (Index i = 0; i < nodes.size(); ++i) {
      if (nodes.is_boundary(i)) continue;
      for (Op op : ops) widest = std::max(widest, D[op].row(i).cwiseAbs().sum() * nodes.spacing(i));
    }
    INFO(Kernel(k).name() << ": max dx sum |D| " << widest);
    // h_i sum |D_ij| <= 12 with h_i >= kappa dx_i.
    CHECK(widest <= 12.0 / default_kappa(k, 3));
    if (k == KernelType::W4) {
      const Eigen::MatrixXd adv =
          -(Eigen::MatrixXd(D[Op::Dx]) + Eigen::MatrixXd(D[Op::Dy]) + Eigen::MatrixXd(D[Op::Dz])) /
          std::sqrt(3.0);
      const double growth =
          test::max_real_part(test::interior_block(nodes, adv)) * nodes.min_spacing();
      INFO("W4 advection max Re lambda dx_min " << growth);
      CHECK(growth < 1.0);
    }
  }
}
