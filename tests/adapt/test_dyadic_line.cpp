// Refinement and coarsening on the dyadic line (SPEC §6.7): nodes go where the indicator
// exceeds the threshold and leave when it falls; spacing and level bounds, 2:1 grading, no
// duplicates, boundary nodes and tags kept; RBF transfer exact for polynomials; operators on an
// adapted set equal a from-scratch build on the same points.
#include <catch2/catch.hpp>
#include <cmath>

#include "adapt/dyadic_line.hpp"
#include "adapt/refinement_indicator.hpp"
#include "adapt/solution_transfer.hpp"
#include "core/common/errors.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

namespace {

// Indicator 100 within 0.05 of x0, 0 elsewhere.
Eigen::VectorXd bump(const DyadicLine& line, double x0) {
  const auto x = line.positions();
  Eigen::VectorXd ind(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    ind[static_cast<Eigen::Index>(i)] = std::abs(x[i] - x0) < 0.05 ? 100.0 : 0.0;
  return ind;
}

void check_invariants(const DyadicLine& line, int max_levels) {
  const auto x = line.positions();
  REQUIRE(x.front() == -1.0);
  REQUIRE(x.back() == Approx(1.0));
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double h = x[i] - x[i - 1];
    CHECK(h >= line.finest_spacing() * (1 - 1e-12));  // no duplicates, no finer than the finest
    CHECK(h <= line.initial_spacing() * (1 + 1e-12));
    CHECK(line.level(static_cast<Index>(i - 1)) <= max_levels);
    if (i >= 2) {
      const double hl = x[i - 1] - x[i - 2];
      CHECK(h <= 2 * hl * (1 + 1e-12));
      CHECK(hl <= 2 * h * (1 + 1e-12));
    }
  }
}

}  // namespace

TEST_CASE("refinement follows the indicator and coarsening undoes it", "[adapt][quick]") {
  AdaptParams p;
  p.max_levels = 4;
  DyadicLine line(-1.0, 1.0, 21, 4);
  const Index initial = line.size();
  for (int pass = 0; pass < 6; ++pass) {
    line.adapt(bump(line, 0.3), p);
    check_invariants(line, 4);
  }
  // Finest spacing reached at the bump, untouched far away.
  const auto x = line.positions();
  double near = 1.0, far = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double mid = 0.5 * (x[i] + x[i - 1]), h = x[i] - x[i - 1];
    if (std::abs(mid - 0.3) < 0.04) near = std::min(near, h);
    if (std::abs(mid - 0.3) > 0.5) far = std::max(far, h);
  }
  CHECK(near == Approx(line.finest_spacing()));
  CHECK(far == Approx(line.initial_spacing()));
  CHECK(line.size() > initial + 10);
  // The indicator moves away: the refined region coarsens back, the new one refines.
  for (int pass = 0; pass < 8; ++pass) {
    line.adapt(bump(line, -0.6), p);
    check_invariants(line, 4);
  }
  const auto y = line.positions();
  for (std::size_t i = 1; i < y.size(); ++i)
    if (std::abs(0.5 * (y[i] + y[i - 1]) - 0.3) < 0.1)
      CHECK(y[i] - y[i - 1] == Approx(line.initial_spacing()));
  // Smooth everywhere: back to the initial nodes exactly.
  for (int pass = 0; pass < 8; ++pass) line.adapt(Eigen::VectorXd::Zero(line.size()), p);
  CHECK(line.size() == initial);
  // Hysteresis: an indicator between the coarsening and refinement levels changes nothing.
  line.adapt(bump(line, 0.0), p);
  const Index refined = line.size();
  line.adapt(Eigen::VectorXd::Constant(line.size(), 0.5 * p.threshold), p);
  CHECK(line.size() == refined);
}

TEST_CASE("adapted node sets keep their boundary tags and match a fresh build", "[adapt][quick]") {
  AdaptParams p;
  DyadicLine line(-1.0, 1.0, 17, 3);
  line.adapt(bump(line, -0.95), p);
  line.adapt(bump(line, -0.95), p);
  const NodeSet nodes = line_node_set(line);
  REQUIRE(nodes.tag(0).kind == BoundaryKind::Dirichlet);
  REQUIRE(nodes.tag(nodes.size() - 1).kind == BoundaryKind::Dirichlet);
  CHECK(nodes.tag(0).normal[0] == -1.0);
  CHECK(nodes.tag(nodes.size() - 1).normal[0] == 1.0);
  for (Index i = 1; i + 1 < nodes.size(); ++i) CHECK_FALSE(nodes.is_boundary(i));
  MethodParams m;
  m.method = "rbf-fd";
  auto e1 = make_engine(m, 1), e2 = make_engine(m, 1);
  const NodeSet fresh = tensor_grid({line.positions()});
  const Operators a = build_operators(nodes, *e1), b = build_operators(fresh, *e2);
  CHECK((Eigen::MatrixXd(a[Op::Dxx]) - Eigen::MatrixXd(b[Op::Dxx])).cwiseAbs().maxCoeff() == 0.0);
  // The second-derivative indicator is |u_xx| from these operators: exact on a quadratic.
  const SecondDerivativeIndicator ind;
  Eigen::VectorXd u(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i) u[i] = 3.0 * nodes.coord(i, 0) * nodes.coord(i, 0) - 1.0;
  CHECK((ind.evaluate(nodes, a, u).array() - 6.0).abs().maxCoeff() < 1e-8);
}

TEST_CASE("solution transfer keeps old values and is exact for polynomials", "[adapt][quick]") {
  DyadicLine line(-1.0, 1.0, 11, 3);
  const NodeSet before = line_node_set(line);
  AdaptParams p;
  line.adapt(bump(line, 0.0), p);
  const NodeSet after = line_node_set(line);
  REQUIRE(after.size() > before.size());
  for (int degree : {0, 1, 3}) {
    auto poly = [&](double x) {
      return degree == 0 ? 2.5 : degree == 1 ? 1.0 - 2.0 * x : x * x * x - x + 0.5;
    };
    Eigen::VectorXd u(before.size());
    for (Index i = 0; i < before.size(); ++i) u[i] = poly(before.coord(i, 0));
    const Eigen::VectorXd v = transfer_field(before, u, after);
    for (Index i = 0; i < after.size(); ++i)
      CHECK(v[i] == Approx(poly(after.coord(i, 0))).margin(1e-10));
  }
  // A non-polynomial field: nodes kept from the old set carry their values over untouched.
  Eigen::VectorXd u(before.size());
  for (Index i = 0; i < before.size(); ++i) u[i] = std::sin(3.0 * before.coord(i, 0));
  const Eigen::VectorXd v = transfer_field(before, u, after);
  for (Index i = 0; i < after.size(); ++i)
    for (Index j = 0; j < before.size(); ++j)
      if (after.coord(i, 0) == before.coord(j, 0)) CHECK(v[i] == u[j]);
}

TEST_CASE("scaled second-derivative indicator is |u_xx| (dx/dx0)^2", "[adapt][quick]") {
  // On a refined dyadic line the RBF-FD u_xx of a quadratic is exact, so the indicator is
  // 2 (dx_i / dx0)^2 for u = x^2 and the paper's indicator is 2 everywhere.
  DyadicLine line(-1.0, 1.0, 9, 3);
  AdaptParams a;
  a.max_levels = 3;
  Eigen::VectorXd marks = Eigen::VectorXd::Zero(line.size());
  marks[line.size() / 2] = 100.0;
  line.adapt(marks, a);
  const NodeSet nodes = line_node_set(line);
  REQUIRE(nodes.min_spacing() < nodes.max_spacing());
  MethodParams p;
  p.method = "rbf-fd";
  auto engine = make_engine(p, 1);
  const Operators D = build_operators(nodes, *engine);
  Eigen::VectorXd u(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i) u[i] = nodes.coord(i, 0) * nodes.coord(i, 0);
  const double dx0 = 2.0 / 8;
  const auto scaled = make_refinement_indicator("scaled-second-derivative", dx0);
  const auto paper = make_refinement_indicator("second-derivative", dx0);
  const Eigen::VectorXd s = scaled->evaluate(nodes, D, u), q = paper->evaluate(nodes, D, u);
  for (Index i = 0; i < nodes.size(); ++i) {
    CHECK(q[i] == Approx(2.0).epsilon(1e-6));
    CHECK(s[i] == Approx(2.0 * std::pow(nodes.spacing(i) / dx0, 2)).epsilon(1e-6));
  }
  CHECK_THROWS_AS(make_refinement_indicator("gradient", dx0), InputError);
}
