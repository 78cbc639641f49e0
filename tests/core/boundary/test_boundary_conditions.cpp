// Boundary conditions inserted directly (SPEC §3): explicit insertion recovers Neumann node
// values exactly where the gradient is exact, and the boundary-row system (Dirichlet identity
// rows, Neumann n.grad rows) solves a mixed Poisson problem with a falling error.
#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <cmath>

#include "adapt/node_layouts.hpp"
#include "core/boundary/boundary_conditions.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/weights/engine_registry.hpp"
#include "problems/common/error_norms.hpp"
#include "support/laplacian_spectrum.hpp"
#include "support/polynomial_fields.hpp"

using namespace meshfree;

namespace {

// Neumann on y = 1 (outward normal +y) except at the corners, Dirichlet elsewhere on the box.
void tag_mixed(NodeSet& nodes, const std::function<double(const double*)>& u,
               const std::function<double(const double*)>& dudy) {
  for (Index i = 0; i < nodes.size(); ++i) {
    if (!nodes.is_boundary(i)) continue;
    BoundaryTag t = nodes.tag(i);
    const bool top = t.on_side(1, true);
    const bool side = t.on_side(0, false) || t.on_side(0, true);
    if (top && !side) {
      t.kind = BoundaryKind::Neumann;
      t.normal = Eigen::Vector3d(0, 1, 0);
      t.value = dudy(nodes.point_data(i));
    } else {
      t.kind = BoundaryKind::Dirichlet;
      t.value = u(nodes.point_data(i));
    }
    nodes.set_tag(i, t);
  }
}

}  // namespace

TEST_CASE("explicit Neumann insertion recovers exact node values", "[core][boundary][quick]") {
  const test::PolynomialField quad(2, 2, 31), cubic(2, 3, 32);
  for (const char* method : {"gsph", "rbf-fd"}) {
    const test::PolynomialField& f = std::string(method) == "gsph" ? quad : cubic;
    NodeSet nodes = uniform_grid(2, 11);
    tag_mixed(
        nodes, [&](const double* x) { return f.value(x); },
        [&](const double* x) { return f.of(Op::Dy, x); });
    MethodParams p;
    p.method = method;
    auto engine = make_engine(p, 2);
    const Operators D = build_operators(nodes, *engine);
    BoundaryInsertion bc(nodes, D);
    REQUIRE(bc.neumann().size() == 9);
    Eigen::VectorXd u = f.sample(nodes);
    const Eigen::VectorXd exact = u;
    for (Index i = 0; i < nodes.size(); ++i)
      if (nodes.is_boundary(i)) u[i] = 100.0;  // wrong boundary values
    bc.apply(u);
    INFO(method);
    CHECK((u - exact).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("mixed Dirichlet-Neumann Poisson problem converges", "[core][boundary][quick]") {
  // u = sin(pi x) cosh(y) + x y^2: -lap u = f; Neumann du/dy on y = 1.
  auto u = [](const double* x) {
    return std::sin(M_PI * x[0]) * std::cosh(x[1]) + x[0] * x[1] * x[1];
  };
  auto dudy = [](const double* x) {
    return std::sin(M_PI * x[0]) * std::sinh(x[1]) + 2 * x[0] * x[1];
  };
  auto lap = [](const double* x) {
    return (1.0 - M_PI * M_PI) * std::sin(M_PI * x[0]) * std::cosh(x[1]) + 2 * x[0];
  };
  for (const char* method : {"gsph", "rbf", "rbf-fd"}) {
    std::vector<double> h, err;
    for (int n : {11, 21, 41}) {
      NodeSet nodes = uniform_grid(2, n);
      tag_mixed(nodes, u, dudy);
      MethodParams p;
      p.method = method;
      auto engine = make_engine(p, 2);
      const Operators D = build_operators(nodes, *engine);
      const SparseMatrix A = with_boundary_rows(D[Op::Laplacian], nodes, D);
      Eigen::VectorXd rhs(nodes.size()), exact(nodes.size());
      for (Index i = 0; i < nodes.size(); ++i) {
        rhs[i] = lap(nodes.point_data(i));
        exact[i] = u(nodes.point_data(i));
      }
      const Eigen::SparseMatrix<double> Ac = A;
      Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(Ac);
      REQUIRE(lu.info() == Eigen::Success);
      const Eigen::VectorXd sol = lu.solve(boundary_rhs(rhs, nodes));
      h.push_back(1.0 / (n - 1));
      err.push_back((sol - exact).cwiseAbs().maxCoeff());
    }
    INFO(method << " errors " << err[0] << " " << err[1] << " " << err[2]);
    // Measured max errors at n = 11, 21, 41: gsph (W4, kappa 1.08, positive Laplacian) 8.5e-3
    // 1.4e-3 2.3e-4 (fitted order 2.6; at kappa 1.16 1.7e-2 4.8e-3 1.4e-3, order 1.82); rbf-fd
    // 6.0e-2 1.2e-2 3.0e-3 (its Laplacian is O(h^2) at the one-sided boundary rows); MQ-RBF 0.15
    // 0.026 0.040, saturated like its Laplacian (SPEC §4).
    if (std::string(method) == "rbf") {
      CHECK(err.back() < 0.06);
      CHECK(err.back() > 0.5 * err[1]);  // no longer falling
    } else {
      CHECK(observed_order(h, err) > 1.9);
      CHECK(err.back() < (std::string(method) == "gsph" ? 2e-3 : 5e-3));
    }
  }
}

namespace {

// Largest real part, times dx^2, of the RBF-FD Laplacian at interior nodes after the boundary
// values (homogeneous data) are eliminated, with the Neumann rows joint or decoupled.
double heat_operator_max_real(NodeSet nodes, double dx, bool decoupled) {
  tag_mixed(
      nodes, [](const double*) { return 0.0; }, [](const double*) { return 0.0; });
  MethodParams p;
  p.method = "rbf-fd";
  auto engine = make_engine(p, 2);
  const Op lap_op[] = {Op::Laplacian};
  const Operators D = build_operators(nodes, *engine, lap_op);
  auto neumann_engine = make_engine(neumann_row_method(p), 2);
  BoundaryInsertion bc(nodes, neumann_gradient_operators(nodes, *neumann_engine, decoupled));
  std::vector<Index> inner;
  for (Index i = 0; i < nodes.size(); ++i)
    if (!nodes.is_boundary(i)) inner.push_back(i);
  const Eigen::MatrixXd L = Eigen::MatrixXd(D[Op::Laplacian]);
  Eigen::MatrixXd a(inner.size(), inner.size());
  for (std::size_t c = 0; c < inner.size(); ++c) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(nodes.size());
    f[inner[c]] = 1.0;
    bc.apply(f, Eigen::VectorXd::Zero(nodes.size()));
    const Eigen::VectorXd y = L * f;
    for (std::size_t r = 0; r < inner.size(); ++r) a(r, c) = y[inner[r]];
  }
  return test::max_real_part(a) * dx * dx;
}

}  // namespace

TEST_CASE("decoupled Neumann rows keep the scattered-node heat operator stable",
          "[core][boundary]") {
  // Measured (21^2 density): scattered joint +426, decoupled -0.031; the 21^2 grid -0.031 both
  // ways.
  const double dx = 1.0 / 20;
  const NodeSet scattered = layout_nodes(NodeLayout::Scattered, Grading::Uniform, 21);
  CHECK(heat_operator_max_real(scattered, dx, false) > 1.0);
  CHECK(heat_operator_max_real(scattered, dx, true) < 0.0);
  const NodeSet grid = uniform_grid(2, 21);
  const double joint = heat_operator_max_real(grid, dx, false),
               decoupled = heat_operator_max_real(grid, dx, true);
  CHECK(joint < 0.0);
  CHECK(decoupled < 0.0);
  // Decoupled rows stay exact where the gradient is: Neumann values of a quadratic recovered.
  const test::PolynomialField f(2, 2, 41);
  NodeSet nodes = layout_nodes(NodeLayout::Scattered, Grading::Uniform, 15);
  tag_mixed(
      nodes, [&](const double* x) { return f.value(x); },
      [&](const double* x) { return f.of(Op::Dy, x); });
  MethodParams p;
  p.method = "rbf-fd";
  auto engine = make_engine(neumann_row_method(p), 2);
  BoundaryInsertion bc(nodes, neumann_gradient_operators(nodes, *engine, true));
  REQUIRE(bc.neumann().size() > 5);
  Eigen::VectorXd u = f.sample(nodes);
  const Eigen::VectorXd exact = u;
  for (Index i : bc.neumann()) u[i] = 100.0;
  bc.apply(u);
  CHECK((u - exact).cwiseAbs().maxCoeff() < 1e-8);
}
