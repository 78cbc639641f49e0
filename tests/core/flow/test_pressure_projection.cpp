// The pressure projection D.P.G of SPEC §5 on a walled square (the cavity's setting): one
// direct solve makes a random wall-compatible velocity divergence-free at every non-wall node,
// and projecting again changes nothing (a true projection), for GSPH, MQ-RBF and RBF-FD.
// Periodic operators: constants exact, second order across the period.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/flow/pressure_projection.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/parallel/periodic_operators.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

TEST_CASE("D.P.G projection on a walled square is exact and idempotent",
          "[core][projection][quick]") {
  for (const char* m : {"gsph", "rbf", "rbf-fd"}) {
    const NodeSet nodes = uniform_grid(2, 15);
    const std::vector<Index> walls = nodes.nodes_of_kind(BoundaryKind::Dirichlet);
    MethodParams p;
    p.method = m;
    auto e = make_engine(p, 2);
    const Op ops[] = {Op::Dx, Op::Dy, Op::Laplacian};
    const Operators D = build_operators(nodes, *e, ops);
    PressureProjection proj(nodes, D, walls, walls.front());
    Fields u = Fields::Random(nodes.size(), 2);
    for (Index w : walls) u.row(w).setZero();
    INFO(m);
    CHECK(proj.max_divergence(u) > 1.0);
    proj.project(u, 0.1);
    CHECK(proj.max_divergence(u) < 1e-10);
    const Eigen::VectorXd phi = proj.project(u, 0.1);
    CHECK(phi.cwiseAbs().maxCoeff() < 1e-8);
  }
}

TEST_CASE("periodic operators fold images onto their nodes", "[core][periodic][quick]") {
  std::vector<double> h, err;
  for (int n : {16, 32}) {
    std::vector<double> xs(n);
    for (int k = 0; k < n; ++k) xs[k] = static_cast<double>(k) / n;
    NodeSet nodes = tensor_grid({xs, uniform_axis(0.0, 1.0, n + 1)});  // dx = dy
    MethodParams p;
    auto e = make_engine(p, 2);
    const Op ops[] = {Op::Dx, Op::Dxx};
    const Operators D = build_periodic_operators(nodes, *e, ops, {0, 0.0, 1.0});
    REQUIRE(D[Op::Dx].cols() == nodes.size());
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(nodes.size());
    CHECK((D[Op::Dx] * one).cwiseAbs().maxCoeff() < 1e-10);
    Eigen::VectorXd f(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) f[i] = std::sin(2 * M_PI * nodes.coord(i, 0));
    const Eigen::VectorXd d = D[Op::Dx] * f;
    double e_max = 0.0;
    for (Index i = 0; i < nodes.size(); ++i)
      e_max = std::max(e_max, std::abs(d[i] - 2 * M_PI * std::cos(2 * M_PI * nodes.coord(i, 0))));
    h.push_back(1.0 / n);
    err.push_back(e_max);
  }
  // Second order everywhere, the nodes at x = 0 and x = 1 - dx included: no one-sided rows.
  CHECK(std::log(err[0] / err[1]) / std::log(2.0) > 1.8);
}
