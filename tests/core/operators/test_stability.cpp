// Stability of the default operators (SPEC §5): the Laplacian with Dirichlet boundaries (the
// interior-interior block) must have no eigenvalue with positive real part, for every method
// with its default parameters, in 1D, 2D and 3D on small uniform node sets. The check itself is
// shown to fail for a setting SPEC §5 records as unstable (W4, kappa = 1.2). The flows apply
// more than the Laplacian, so GSPH's defaults are also checked on the advection operator with
// walls, on the pressure projection's coupling (its matrix's smallest singular values and the
// checkerboard's gradient) and on the projected viscous operator that the march integrates.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "adapt/graded_layouts.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "support/laplacian_spectrum.hpp"
#include "support/pressure_coupling.hpp"
#include "support/projected_viscous_spectrum.hpp"

using namespace meshfree;
using meshfree::test::max_real_advection_eigenvalue;
using meshfree::test::max_real_eigenvalue;
using meshfree::test::max_real_projected_viscous_eigenvalue;
using meshfree::test::pressure_coupling;

namespace {

std::vector<std::pair<std::string, MethodParams>> default_methods() {
  std::vector<std::pair<std::string, MethodParams>> out;
  for (const char* k : {"W3", "W4", "W5"}) {
    MethodParams p;
    p.gsph.kernel = Kernel::from_name(k).type();
    out.emplace_back(std::string("gsph-") + k, p);
  }
  for (const char* m : {"rbf", "rbf-fd"}) {
    MethodParams p;
    p.method = m;
    out.emplace_back(m, p);
  }
  return out;
}

}  // namespace

TEST_CASE("default Laplacians with Dirichlet boundaries are stable", "[core][stability]") {
  const std::vector<std::pair<int, int>> sets = {{1, 41}, {2, 9}, {2, 12}, {2, 17}, {3, 9}};
  for (const auto& [dim, n] : sets) {
    const NodeSet nodes = uniform_grid(dim, n);
    // The continuous operator's slowest mode, -d pi^2, bounds the physical part of the spectrum.
    for (const auto& [name, p] : default_methods()) {
      INFO(name << " dim " << dim << " n " << n);
      CHECK(max_real_eigenvalue(nodes, p) < 0.0);
    }
  }
}

TEST_CASE("the stability check catches SPEC's unstable setting", "[core][stability][quick]") {
  MethodParams p;
  p.gsph.kernel = KernelType::W4;
  p.gsph.kappa = 1.2;
  p.gsph.laplacian = GsphLaplacian::Taylor;  // SPEC's Laplacian: the trace of the GSPH Hessian
  CHECK(max_real_eigenvalue(uniform_grid(2, 17), p) > 0.1);
  p.gsph.kappa = 0.0;  // the default, 1.08 in 2D: Taylor's Laplacian is unstable there (+0.17)...
  CHECK(max_real_eigenvalue(uniform_grid(2, 17), p) > 0.1);
  p.gsph.laplacian = GsphLaplacian::Auto;  // ...hence W4's positive Laplacian in 2D
  CHECK(max_real_eigenvalue(uniform_grid(2, 17), p) < 0.0);
  p.gsph.kernel = KernelType::W3;
  p.gsph.kappa = 1.1;  // stable in 2D, but not in 3D: hence the 3D default 1.05
  CHECK(max_real_eigenvalue(uniform_grid(3, 9), p) > 0.1);
}

TEST_CASE(
    "GSPH on the graded grid: the axis-stretched kernel is stable where the isotropic one is not",
    "[core][stability][quick]") {
  // The eq-12 grid's wall cells are up to sqrt(2) times longer along the wall than across it; an
  // isotropic kernel with h = kappa * (the longer step) reaches kappa * sqrt(2) steps across
  // them, past the stable range. Measured on 17^2 (max Re times dx_min^2), isotropic / axes:
  // W3 kappa 1.1 +0.086 / -0.051, W4 kappa 1.05 +0.75 / -0.013, W5 kappa 1.0 +0.32 / -0.051.
  const NodeSet nodes = graded_grid(Grading::Chebyshev, 2, 17);
  REQUIRE(nodes.has_anisotropic_spacing());
  const std::pair<KernelType, double> settings[] = {
      {KernelType::W3, 1.1}, {KernelType::W4, 1.05}, {KernelType::W5, 1.0}};
  for (const auto& [kernel, kappa] : settings) {
    MethodParams p;
    p.gsph.kernel = kernel;
    p.gsph.kappa = kappa;
    p.gsph.laplacian = GsphLaplacian::Taylor;  // W4's 2D default is the positive one, stable anyway
    INFO(Kernel(kernel).name() << " kappa " << kappa);
    p.gsph.shape = KernelShape::Isotropic;
    CHECK(max_real_eigenvalue(nodes, p) > 0.05);
    p.gsph.shape = KernelShape::Axes;
    CHECK(max_real_eigenvalue(nodes, p) < 0.0);
  }
}

TEST_CASE("GSPH's default gradients are stable under advection with Dirichlet walls",
          "[core][stability]") {
  // The interior block of -(a . grad), times dx: below 1e-8 for W3, W4 and W5 at their 2D defaults
  // for these directions (W4 at 1.08 shows +2.1e-4 on 12^2 for a at 150 degrees, +1.3e-5 on 41^2,
  // and rounding on 9^2 and 17^2..33^2 over twelve directions: docs/methods.md). The check fails
  // for W4 at its former default kappa 1.25 (+0.028 on 17^2, a mode along the first row beside a
  // wall), which no Laplacian makes stable: the cavity diverged there at Re 100, whatever dt.
  const double dirs[][2] = {{1.0, 0.0}, {0.0, -1.0}, {1.0, 1.0}, {-1.0, 0.5}};
  for (int n : {12, 17, 25}) {
    const NodeSet nodes = uniform_grid(2, n);
    for (KernelType k : {KernelType::W3, KernelType::W4, KernelType::W5}) {
      MethodParams p;
      p.gsph.kernel = k;
      for (const auto& a : dirs) {
        INFO(Kernel(k).name() << " n " << n << " a (" << a[0] << ", " << a[1] << ")");
        CHECK(max_real_advection_eigenvalue(nodes, p, a[0], a[1]) < 1e-8);
      }
    }
  }
  MethodParams w4;
  w4.gsph.kernel = KernelType::W4;
  w4.gsph.kappa = 1.25;
  CHECK(max_real_advection_eigenvalue(uniform_grid(2, 17), w4, 1.0, 0.0) > 0.01);
}

TEST_CASE("GSPH's default gradients couple the pressure checkerboard", "[core][stability][quick]") {
  // Every centred gradient misses p = (-1)^(i+j) on a uniform grid; a modulated checkerboard
  // (-1)^(i+j) phi(x) has gradient c grad phi, c = dx sum_j w_j x_j (-1)^(x_j + y_j) over the
  // interior D_x row (offsets in steps). Where c is near zero D.G nearly loses these modes, the
  // projection is near-singular and small changes of the nodes make it unstable. Measured:
  // W3 1.1 -0.19, W5 0.9 -0.19, W4 1.08 -0.18; W4's c crosses zero at kappa 1.157 (1.16: +0.008).
  const int n = 21;
  const NodeSet nodes = uniform_grid(2, n);
  const double dx = 1.0 / (n - 1);
  const Index centre = (n / 2) * n + n / 2;
  auto checkerboard_gradient = [&](const MethodParams& p) {
    auto engine = make_engine(p, 2);
    const Op ops[] = {Op::Dx};
    const Operators d = build_operators(nodes, *engine, ops);
    double c = 0.0;
    for (SparseMatrix::InnerIterator it(d[Op::Dx], centre); it; ++it) {
      const long x = std::lround((nodes.coord(it.col(), 0) - nodes.coord(centre, 0)) / dx);
      const long y = std::lround((nodes.coord(it.col(), 1) - nodes.coord(centre, 1)) / dx);
      c += it.value() * dx * double(x) * ((x + y) % 2 == 0 ? 1.0 : -1.0);
    }
    return c;
  };
  for (KernelType k : {KernelType::W3, KernelType::W4, KernelType::W5}) {
    MethodParams p;
    p.gsph.kernel = k;
    INFO(Kernel(k).name());
    CHECK(std::abs(checkerboard_gradient(p)) > 0.1);
  }
  MethodParams w4;
  w4.gsph.kernel = KernelType::W4;
  w4.gsph.kappa = 1.16;
  CHECK(std::abs(checkerboard_gradient(w4)) < 0.02);
}

TEST_CASE("GSPH's default operators couple pressure to velocity on the cavity's grids",
          "[core][stability]") {
  // The second-smallest singular value of the projection's pressure matrix (tests/support/
  // pressure_coupling.hpp). Measured at the defaults: W3 0.73-0.84 and W5 0.69-0.74 on every grid
  // below; W4 (1.08) 0.61-0.67 uniform, 0.10-0.75 graded (0.10 on the graded 21^2). W4 at 1.16
  // gave 8.5e-3 (graded 17^2; the march diverged at step 6) and 2.9e-4 (graded 33^2); at 1.1,
  // 2.6e-2 on the graded 65^2 (march and Newton failed).
  const std::pair<Grading, int> grids[] = {{Grading::Uniform, 17},   {Grading::Uniform, 65},
                                           {Grading::Chebyshev, 17}, {Grading::Chebyshev, 21},
                                           {Grading::Chebyshev, 25}, {Grading::Chebyshev, 33},
                                           {Grading::Chebyshev, 49}, {Grading::Chebyshev, 65}};
  for (const auto& [grading, n] : grids) {
    const NodeSet nodes = graded_grid(grading, 2, n);
    for (KernelType k : {KernelType::W3, KernelType::W4, KernelType::W5}) {
      MethodParams p;
      p.gsph.kernel = k;
      INFO(Kernel(k).name() << (grading == Grading::Uniform ? " uniform " : " graded ") << n);
      CHECK(pressure_coupling(nodes, p) > 0.05);
    }
  }
  MethodParams w4;
  w4.gsph.kernel = KernelType::W4;
  w4.gsph.kappa = 1.16;
  CHECK(pressure_coupling(graded_grid(Grading::Chebyshev, 2, 33), w4) < 0.01);
}

TEST_CASE("the march's projected viscous operator is stable for GSPH's defaults",
          "[core][stability]") {
  // u' = nu P L u (tests/support/projected_viscous_spectrum.hpp), times dx_min^2: rounding at the
  // defaults (below 1e-10 measured). W4 at 1.16 on the graded 17^2 gives +7.4 (+2814 unscaled: the
  // graded cavity's march diverged there within six steps at any dt), although its Laplacian alone
  // is stable there.
  for (Grading grading : {Grading::Uniform, Grading::Chebyshev})
    for (int n : {13, 17}) {
      const NodeSet nodes = graded_grid(grading, 2, n);
      for (KernelType k : {KernelType::W3, KernelType::W4, KernelType::W5}) {
        MethodParams p;
        p.gsph.kernel = k;
        INFO(Kernel(k).name() << (grading == Grading::Uniform ? " uniform " : " graded ") << n);
        CHECK(max_real_projected_viscous_eigenvalue(nodes, p) < 1e-8);
      }
    }
  MethodParams w4;
  w4.gsph.kernel = KernelType::W4;
  w4.gsph.kappa = 1.16;
  CHECK(max_real_projected_viscous_eigenvalue(graded_grid(Grading::Chebyshev, 2, 17), w4) > 1.0);
}
