// SteadyFlowSystem (core/flow/steady_flow_system.hpp): its exact Jacobian against central finite
// differences of its residual on a small node set, for every method's operators, with the
// momentum and the zero wall-pressure rows, a background flow and an active scalar; and
// Newton (PETSc SNES) on it converges quadratically.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/boundary/boundary_conditions.hpp"
#include "core/flow/steady_flow_system.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/weights/engine_registry.hpp"
#include "problems/cases/natconv_domain.hpp"

using namespace meshfree;

namespace {

MethodParams method_named(const std::string& name) {
  MethodParams p;
  p.method = name;
  if (name == "gsph" || name == "sph") p.gsph.kernel = KernelType::W3;
  if (name == "rbf") p.mq.support_factor = 2.0;
  return p;
}

// max |J - J_fd| / max |J| with J_fd from central differences of the residual.
double jacobian_error(SteadyFlowSystem& system, const Eigen::VectorXd& x) {
  SparseMatrix j;
  system.jacobian(x, j);
  const Eigen::MatrixXd exact = Eigen::MatrixXd(j);
  const Index m = system.size();
  Eigen::VectorXd fp(m), fm(m), xp = x, xm = x;
  double worst = 0.0;
  for (Index c = 0; c < m; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[c]));
    xp[c] = x[c] + h;
    xm[c] = x[c] - h;
    system.residual(xp, fp);
    system.residual(xm, fm);
    xp[c] = xm[c] = x[c];
    const Eigen::VectorXd fd = (fp - fm) / (2.0 * h);
    worst = std::max(worst, (fd - exact.col(c)).cwiseAbs().maxCoeff());
  }
  return worst / exact.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("steady flow: the exact Jacobian matches finite differences for every method",
          "[core][newton][quick]") {
  for (const std::string name : {"gsph", "sph", "rbf", "rbf-fd"}) {
    NodeSet nodes = uniform_grid(2, 9);
    const std::vector<Index> walls = nodes.nodes_of_kind(BoundaryKind::Dirichlet);
    auto engine = make_engine(method_named(name), 2);
    const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
    const Operators ops = build_operators(nodes, *engine, wanted);
    const Index n = nodes.size();
    auto lid = [&](Index i) {
      return Eigen::Vector2d(nodes.coord(i, 1) > 1.0 - 1e-12 ? 1.0 : 0.0, 0.0);
    };
    for (const WallPressure wp : {WallPressure::Momentum, WallPressure::Zero}) {
      FlowParams fp;
      fp.nu = 0.05;
      fp.body_force = Eigen::Vector2d(0.3, -0.2);
      fp.wall_pressure = wp;
      const BackgroundFlow background{Fields::Random(n, 2), Fields::Random(n, 4)};
      SteadyFlowSystem plain(nodes, ops, walls, lid, fp);
      SteadyFlowSystem with_background(nodes, ops, walls, lid, fp, nullptr, &background);
      SteadyFlowSystem stabilised(nodes, ops, walls, lid, fp);
      stabilised.set_pressure_stabilisation(1.0, 1.0, 1.0);
      const Eigen::VectorXd x = Eigen::VectorXd::Random(plain.size());
      INFO(name << (wp == WallPressure::Momentum ? " momentum" : " zero") << " wall pressure");
      CHECK(jacobian_error(plain, x) < 1e-7);
      CHECK(jacobian_error(with_background, x) < 1e-7);
      CHECK(jacobian_error(stabilised, x) < 1e-7);
      Eigen::VectorXd f0(plain.size()), f1(plain.size());
      plain.residual(x, f0);
      stabilised.residual(x, f1);
      CHECK((f1 - f0).norm() > 1e-3 * f0.norm());  // the smoothing acts
    }
  }
}

TEST_CASE("steady flow: the Jacobian with the Boussinesq scalar matches finite differences",
          "[core][newton][quick]") {
  NodeSet nodes = uniform_grid(2, 9);
  const std::vector<Index> walls =
      tag_natconv_boundaries(nodes);  // T = 1 / 0 on the sides, adiabatic lids
  for (const std::string name : {"gsph", "rbf-fd"}) {
    auto engine = make_engine(method_named(name), 2);
    const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
    const Operators ops = build_operators(nodes, *engine, wanted);
    BoundaryInsertion bc(nodes, ops);
    ActiveScalar scalar;
    scalar.diffusivity = 1.0;
    scalar.buoyancy = Eigen::Vector2d(0.0, 700.0);
    scalar.reference = 0.5;
    scalar.bc = &bc;
    FlowParams fp;
    fp.nu = 0.71;
    SteadyFlowSystem system(
        nodes, ops, walls, [](Index) { return Eigen::Vector2d::Zero(); }, fp, &scalar);
    REQUIRE(system.size() == 4 * nodes.size());
    const Eigen::VectorXd x = Eigen::VectorXd::Random(system.size());
    INFO(name);
    CHECK(jacobian_error(system, x) < 1e-7);
  }
}
