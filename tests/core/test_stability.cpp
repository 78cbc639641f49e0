// Stability of the default operators (SPEC §5): the Laplacian with Dirichlet boundaries (the
// interior-interior block) must have no eigenvalue with positive real part, for every method
// with its default parameters, in 1D, 2D and 3D on small uniform node sets. The check itself is
// shown to fail for a setting SPEC §5 records as unstable (W4, kappa = 1.2).
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "core/engine_registry.hpp"
#include "adapt/graded_layouts.hpp"
#include "core/node_generators.hpp"
#include "core/operators.hpp"
#include "support/laplacian_spectrum.hpp"

using namespace meshfree;
using meshfree::test::max_real_advection_eigenvalue;
using meshfree::test::max_real_eigenvalue;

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

TEST_CASE("the stability check catches SPEC's unstable setting", "[core][stability]") {
  MethodParams p;
  p.gsph.kernel = KernelType::W4;
  p.gsph.kappa = 1.2;
  p.gsph.laplacian = GsphLaplacian::Taylor;  // SPEC's Laplacian: the trace of the GSPH Hessian
  CHECK(max_real_eigenvalue(uniform_grid(2, 17), p) > 0.1);
  p.gsph.kappa = 0.0;  // the default, 1.16 in 2D: Taylor's Laplacian is unstable there (+1.5)...
  CHECK(max_real_eigenvalue(uniform_grid(2, 17), p) > 0.1);
  p.gsph.laplacian = GsphLaplacian::Auto;  // ...hence W4's positive Laplacian in 2D
  CHECK(max_real_eigenvalue(uniform_grid(2, 17), p) < 0.0);
  p.gsph.kernel = KernelType::W3;
  p.gsph.kappa = 1.1;  // stable in 2D, but not in 3D: hence the 3D default 1.05
  CHECK(max_real_eigenvalue(uniform_grid(3, 9), p) > 0.1);
}

TEST_CASE("GSPH on the graded grid: the axis-stretched kernel is stable where the isotropic one is not",
          "[core][stability]") {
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

TEST_CASE("GSPH's default gradients are stable under advection with Dirichlet walls", "[core][stability]") {
  // The interior block of -(a . grad), times dx: rounding (below 1e-14 measured) for W3, W4 and W5
  // at their 2D defaults. The check fails for W4 at its former default kappa 1.25 (+0.028 on 17^2,
  // a mode along the first row beside a wall), which no Laplacian makes stable: the cavity
  // diverged there at Re 100, whatever dt.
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
