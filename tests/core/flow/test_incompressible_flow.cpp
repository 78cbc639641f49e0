// IncompressibleFlow (SPEC §5): the one-pass predictor over the shared stencil pattern gives
// the step of the three separate operator products, with and without a background flow; the
// local step limit (max |u| rho(Dx) + |v| rho(Dy)) is the directional CFL radius: rho(Dx) for a
// uniform flow along x, at most the one-speed bound, and zero with the fluid at rest.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/flow/incompressible_flow.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

namespace {

struct Setup {
  NodeSet nodes = uniform_grid(2, 17);
  std::vector<Index> walls = nodes.nodes_of_kind(BoundaryKind::Dirichlet);
  Operators ops;
  Setup() {
    MethodParams p;
    p.method = "rbf-fd";
    auto e = make_engine(p, 2);
    const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
    ops = build_operators(nodes, *e, wanted);
  }
};

// The same operators with one explicitly stored zero added to the Laplacian: its pattern then
// differs from the gradient's, which forces the three separate products.
Operators with_distinct_laplacian_pattern(const NodeSet& nodes, const Operators& ops) {
  SparseMatrix lap = ops.get(Op::Laplacian);
  std::vector<Eigen::Triplet<double>> t;
  for (Index i = 0; i < lap.outerSize(); ++i)
    for (SparseMatrix::InnerIterator it(lap, i); it; ++it) t.emplace_back(i, it.col(), it.value());
  Index col = 0;  // a column outside row 0's stencil
  while (lap.coeff(0, col) != 0.0) ++col;
  t.emplace_back(0, col, 0.0);
  SparseMatrix padded(lap.rows(), lap.cols());
  padded.setFromTriplets(t.begin(), t.end());
  padded.makeCompressed();
  Operators::Matrices m;
  m[op_index(Op::Dx)] = std::make_shared<const SparseMatrix>(ops.get(Op::Dx));
  m[op_index(Op::Dy)] = std::make_shared<const SparseMatrix>(ops.get(Op::Dy));
  m[op_index(Op::Laplacian)] = std::make_shared<const SparseMatrix>(padded);
  return Operators(nodes, m);
}

}  // namespace

TEST_CASE("flow predictor: the one-pass product gives the separate products' step",
          "[core][flow][quick]") {
  Setup s;
  const Operators separate_ops = with_distinct_laplacian_pattern(s.nodes, s.ops);
  const Index n = s.nodes.size();
  BackgroundFlow background{Fields::Random(n, 2), Fields::Random(n, 4)};
  for (bool with_background : {false, true}) {
    FlowParams fp;
    fp.nu = 0.01;
    fp.body_force = Eigen::Vector2d(0.3, -0.2);
    auto lid = [&](Index i) {
      return Eigen::Vector2d(s.nodes.coord(i, 1) > 1.0 - 1e-12 ? 1.0 : 0.0, 0.0);
    };
    const BackgroundFlow* bg = with_background ? &background : nullptr;
    IncompressibleFlow fused(s.nodes, s.ops, s.walls, lid, fp, nullptr, bg);
    IncompressibleFlow plain(s.nodes, separate_ops, s.walls, lid, fp, nullptr, bg);
    REQUIRE(fused.fused_predictor());
    REQUIRE_FALSE(plain.fused_predictor());
    const Fields start = Fields::Random(n, 2) * 0.5;
    for (IncompressibleFlow* f : {&fused, &plain}) {
      for (Index i = 0; i < n; ++i)
        if (!s.nodes.is_boundary(i)) f->velocity().row(i) = start.row(i);
      for (int k = 0; k < 3; ++k) f->step(k * 1e-3, 1e-3);
    }
    INFO("background " << with_background);
    const double scale = fused.velocity().cwiseAbs().maxCoeff();
    CHECK(scale > 0.1);
    CHECK((fused.velocity() - plain.velocity()).cwiseAbs().maxCoeff() < 1e-12 * scale);
    CHECK((fused.pressure() - plain.pressure()).cwiseAbs().maxCoeff() <
          1e-10 * fused.pressure().cwiseAbs().maxCoeff());
  }
}

TEST_CASE("flow step limit: the local advection radius is the directional CFL radius",
          "[core][flow][quick]") {
  Setup s;
  FlowParams fp;
  fp.nu = 0.01;
  IncompressibleFlow flow(
      s.nodes, s.ops, s.walls, [](Index) { return Eigen::Vector2d::Zero(); }, fp);
  CHECK(flow.local_radii().advection == 0.0);
  CHECK(flow.local_radii().diffusion == Approx(flow.step_radii(1.0).diffusion));
  const double rho_sum = flow.step_radii(1.0).advection;  // rho(Dx) + rho(Dy)
  // A uniform flow along x sees rho(Dx) only: half the sum on this symmetric grid (to the
  // power iteration's accuracy).
  for (Index i = 0; i < s.nodes.size(); ++i) flow.velocity().row(i) << 2.0, 0.0;
  CHECK(flow.local_radii().advection == Approx(0.5 * 2.0 * rho_sum).epsilon(2e-3));
  // Any field: between the largest single-direction radius and the one-speed bound.
  flow.velocity().setRandom();
  const double vmax = flow.velocity().cwiseAbs().maxCoeff();
  CHECK(flow.local_radii().advection <= flow.step_radii(vmax).advection);
  CHECK(flow.local_radii().advection >= 0.5 * 0.5 * vmax * rho_sum);
  CHECK(flow.local_stable_dt(0.8) >= flow.stable_dt(0.8, vmax));
}
