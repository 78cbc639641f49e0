// The "do-nothing" outflow rows of SteadyFlowSystem (nu n.grad w - p n = 0, D.w = 0) on a
// channel filled with Poisson-disk nodes (core/nodes/poisson_fill): their exact Jacobian
// against finite differences, and Newton reaching plane Poiseuille flow — parabolic inflow,
// no-slip walls, do-nothing outflow; u = 4 U y (1 - y), v = 0, p = 8 nu U (2 - x) — to
// rounding, which RBF-FD's quadratic polynomials reproduce exactly on any nodes.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/flow/incompressible_flow.hpp"
#include "core/flow/steady_flow_system.hpp"
#include "core/nodes/poisson_fill.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

namespace {

struct Channel {
  Domain domain{2};
  NodeSet nodes{2};
  std::vector<Index> walls, outflow;
};

// [0, 2] x [0, 1]: inlet x = 0, outlet x = 2, walls; an outlet node that is also on a wall
// (the corner) is a wall.
Channel channel(double h) {
  Channel c;
  c.domain.add(make_rectangle({0.0, 0.0}, {2.0, 1.0}, {"inlet", "outlet", "wall", "wall"}),
               Combine::Union, "channel");
  FillParams p;
  p.max_nodes = 100000;
  c.nodes = fill_domain(
      c.domain, [h](const Eigen::Vector3d&) { return h; }, p);
  const int outlet = c.domain.part_index("outlet"), wall = c.domain.part_index("wall");
  for (Index i = 0; i < c.nodes.size(); ++i) {
    const int part = c.nodes.tag(i).part;
    if (part < 0) continue;
    const Eigen::Vector3d x(c.nodes.coord(i, 0), c.nodes.coord(i, 1), 0.0);
    if (part == outlet && c.domain.distance_to_part(wall, x) > 1e-12)
      c.outflow.push_back(i);
    else
      c.walls.push_back(i);
  }
  return c;
}

const double kU = 1.5, kNu = 0.1;
double exact_u(double y) { return 4.0 * kU * y * (1.0 - y); }

// RBF-FD's Dx, Dy and Laplacian on the channel's nodes.
Operators channel_operators(const Channel& c) {
  MethodParams method;
  method.method = "rbf-fd";
  auto engine = make_engine(method, 2);
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  return build_operators(c.nodes, *engine, wanted);
}

// The parabolic inflow at the inlet, no slip elsewhere.
Eigen::Vector2d inflow_velocity(const Channel& c, Index i) {
  return Eigen::Vector2d(c.nodes.coord(i, 0) < 1e-12 ? exact_u(c.nodes.coord(i, 1)) : 0.0, 0.0);
}

}  // namespace

TEST_CASE("do-nothing outflow: exact Jacobian, and Newton gives Poiseuille flow to rounding",
          "[core][newton][quick]") {
  const Channel c = channel(0.1);
  REQUIRE(c.outflow.size() > 5);
  const Operators ops = channel_operators(c);
  auto inflow = [&](Index i) { return inflow_velocity(c, i); };
  FlowParams fp;
  fp.nu = kNu;
  SteadyFlowSystem system(c.nodes, ops, c.walls, inflow, fp, nullptr, nullptr, {}, c.outflow);
  // The Jacobian at a random state against central differences of the residual.
  const Index m = system.size();
  const Eigen::VectorXd r = Eigen::VectorXd::Random(m);
  SparseMatrix j;
  system.jacobian(r, j);
  Eigen::VectorXd fp_(m), fm(m), xp = r, xm = r;
  double worst = 0.0;
  for (Index col = 0; col < m; col += 7) {  // every 7th column
    xp[col] = r[col] + 1e-6;
    xm[col] = r[col] - 1e-6;
    system.residual(xp, fp_);
    system.residual(xm, fm);
    xp[col] = xm[col] = r[col];
    const Eigen::VectorXd fd = (fp_ - fm) / 2e-6;
    worst = std::max(worst, (fd - Eigen::VectorXd(j.col(col))).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-6 * Eigen::MatrixXd(j).cwiseAbs().maxCoeff());
  // Newton from rest.
  NewtonParams np;
  np.tol = 1e-12;
  NewtonSolver newton(PETSC_COMM_SELF, system, np);
  system.set_residual_scales(kU, kNu * kU, 1.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m);
  const NewtonReport report = newton.solve(x);
  REQUIRE(report.converged);
  const Index n = c.nodes.size();
  double eu = 0.0, ev = 0.0, ep = 0.0;
  for (Index i = 0; i < n; ++i) {
    const double xi = c.nodes.coord(i, 0), yi = c.nodes.coord(i, 1);
    eu = std::max(eu, std::abs(x[i] - exact_u(yi)));
    ev = std::max(ev, std::abs(x[n + i]));
    ep = std::max(ep, std::abs(x[2 * n + i] - 8.0 * kNu * kU * (2.0 - xi)));
  }
  INFO(n << " nodes, " << report.iterations << " Newton steps; max errors u " << eu << ", v " << ev
         << ", p " << ep);
  CHECK(eu < 1e-9 * kU);
  CHECK(ev < 1e-9 * kU);
  CHECK(ep < 1e-8 * 16.0 * kNu * kU);
}

TEST_CASE("pressure outflow: the projection march keeps Poiseuille flow, hyperviscosity on",
          "[core][flow][quick]") {
  // IncompressibleFlow with the outlet as a pressure outflow (p = 0 rows) from the exact flow:
  // its momentum rows (one-sided at the outlet), the projection and the hyperviscosity
  // - c U h^3 L L v (L L v = 0 for the quadratic u, which RBF-FD reproduces) leave it unchanged.
  const Channel c = channel(0.1);
  const Operators ops = channel_operators(c);
  auto inflow = [&](Index i) { return inflow_velocity(c, i); };
  for (double hyper : {0.0, 1.0 / 16.0}) {
    FlowParams fp;
    fp.nu = kNu;
    fp.hyperviscosity = hyper;
    fp.hyperviscosity_speed = kU;
    IncompressibleFlow flow(c.nodes, ops, c.walls, inflow, fp, nullptr, nullptr, {}, c.outflow);
    const Index n = c.nodes.size();
    for (Index i = 0; i < n; ++i) {
      flow.velocity()(i, 0) = exact_u(c.nodes.coord(i, 1));
      flow.velocity()(i, 1) = 0.0;
      flow.pressure()[i] = 8.0 * kNu * kU * (2.0 - c.nodes.coord(i, 0));
    }
    const double dt = 0.5 * flow.stable_dt(1.0, kU);
    for (int k = 0; k < 50; ++k) flow.step(k * dt, dt);
    double eu = 0.0, ev = 0.0, ep = 0.0;
    for (Index i = 0; i < n; ++i) {
      eu = std::max(eu, std::abs(flow.velocity()(i, 0) - exact_u(c.nodes.coord(i, 1))));
      ev = std::max(ev, std::abs(flow.velocity()(i, 1)));
      ep =
          std::max(ep, std::abs(flow.pressure()[i] - 8.0 * kNu * kU * (2.0 - c.nodes.coord(i, 0))));
    }
    INFO("hyperviscosity " << hyper << ": 50 steps of " << dt << "; max errors u " << eu << ", v "
                           << ev << ", p " << ep);
    CHECK(eu < 1e-9 * kU);
    CHECK(ev < 1e-9 * kU);
    CHECK(ep < 1e-8 * 16.0 * kNu * kU);
  }
  FlowParams iterate;
  iterate.nu = kNu;
  iterate.pressure = PressureMode::Iterate;
  CHECK_THROWS_AS(
      IncompressibleFlow(c.nodes, ops, c.walls, inflow, iterate, nullptr, nullptr, {}, c.outflow),
      InputError);
}
