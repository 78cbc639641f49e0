// The projection march's wall closure on a DFG 2D-2 channel whose nodes made it diverge
// (problems/common/flow_march, core/flow/pressure_projection's wall smoothing): 3,007 nodes,
// h = 0.02 and 0.002 on the cylinder. With the wall rows n.G phi = 0 alone the pressure matrix
// has a near-null sawtooth along the cylinder and the projected operator an eigenvalue of
// +9.6e4 1/s: the march from a smooth field diverges within the first hundred steps at any dt.
// With the smoothed rows n.G phi + beta h (D.G - L) phi (beta = 1) it stays bounded and
// divergence-free.
#include <catch2/catch.hpp>
#include <filesystem>

#include "core/common/errors.hpp"
#include "problems/cases/flow_steps.hpp"
#include "problems/common/flow_march.hpp"
#include "support/dfg_geometry.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

// The march from the inflow's parabola everywhere (the walls as prescribed) to 0.015 s at 0.8
// of the explicit limit: about 110 steps.
FlowMarchRecord march(const FlowDomain& d, const Operators& ops, double beta) {
  const Index n = d.nodes.size();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * n);
  for (Index i = 0; i < n; ++i) {
    const double y = d.nodes.coord(i, 1);
    x[i] = 4.0 * 1.5 * y * (0.41 - y) / (0.41 * 0.41);
  }
  for (Index i : d.walls) {
    x[i] = d.wall_velocity[std::size_t(i)].x();
    x[n + i] = d.wall_velocity[std::size_t(i)].y();
  }
  FlowMarchParams p;
  p.t_end = 0.015;
  p.speed_bound = 1.5 * d.speed;
  p.wall_smoothing = beta;
  p.force_part = d.geometry.domain->part_index("cylinder");
  FlowMarchRecord r;
  march_flow(d, ops, p, x, {}, {}, r);
  return r;
}

}  // namespace

TEST_CASE("flow march: the smoothed wall rows keep the projection stable on fine cylinder nodes",
          "[problems][flow]") {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / "flow_march_stability";
  fs::create_directories(dir);
  write_dfg_geometry(dir / "dfg.toml", 0.02, 0.002, 0.15, 1.5);
  GeometryFlowParams params;
  params.geometry = dir / "dfg.toml";
  FillParams fill;
  const FlowDomain d = generated_flow_domain(params, fill);
  REQUIRE(d.nodes.size() == 3007);
  auto engine = make_engine(params.method, 2);
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  const Operators ops = build_operators(d.nodes, *engine, wanted);

  CHECK_THROWS_AS(march(d, ops, 0.0), RunError);  // n.G phi = 0 alone: diverges

  const FlowMarchRecord r = march(d, ops, 1.0);
  INFO(r.steps << " steps of " << r.dt << "; max divergence " << r.max_divergence << ", drag "
               << r.drag.back());
  CHECK(r.steps > 100);
  CHECK(r.max_divergence < 1e-8);
  // The drag on the cylinder as the flow starts up: finite and within 50 times its steady value
  // at Re 100 (c_D about 3.2, drag 0.016).
  CHECK(std::isfinite(r.drag.back()));
  CHECK(std::abs(r.drag.back()) < 0.8);
}
