// GSPH exactness (SPEC §3): the gradient is exact for linear fields and, in the joint form,
// every second derivative is exact for quadratics, at every node (boundary nodes and corners
// included), on uniform and randomly perturbed nodes in 1D/2D/3D. The paper's sequential form
// is exact for quadratics only where its gradient is, i.e. on symmetric (interior) stencils.
#include <catch2/catch.hpp>

#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "support/polynomial_fields.hpp"

using namespace meshfree;
using test::PolynomialField;

namespace {

double max_error(const NodeSet& nodes, const Operators& D, Op op, const PolynomialField& f,
                 bool boundary_only = false) {
  const Eigen::VectorXd num = D[op] * f.sample(nodes);
  const Eigen::VectorXd ex = f.exact(nodes, op);
  double m = 0.0;
  for (Index i = 0; i < nodes.size(); ++i)
    if (!boundary_only || nodes.is_boundary(i)) m = std::max(m, std::abs(num[i] - ex[i]));
  return m;
}

}  // namespace

TEST_CASE("GSPH joint form: exact gradients of linears and Hessians of quadratics",
          "[core][gsph]") {
  const int sizes[] = {0, 15, 9, 6};
  for (int dim = 1; dim <= 3; ++dim) {
    for (double perturbation : {0.0, 0.25}) {
      NodeSet nodes = uniform_grid(dim, sizes[dim]);
      if (perturbation > 0) perturb_interior(nodes, perturbation, 42 + dim);
      for (const char* kernel : {"W3", "W4", "W5"}) {
        MethodParams p;
        p.gsph.kernel = Kernel::from_name(kernel).type();
        auto engine = make_engine(p, dim);
        const Operators D = build_operators(nodes, *engine);
        const PolynomialField linear(dim, 1, 7), quadratic(dim, 2, 9);
        INFO("dim " << dim << " kernel " << kernel << " perturbation " << perturbation);
        for (int a = 0; a < dim; ++a) {
          CHECK(max_error(nodes, D, first_derivative(a), linear) < 1e-10);
          CHECK(max_error(nodes, D, first_derivative(a), quadratic) < 1e-9);
        }
        for (Op op : ops_for_dim(dim))
          if (op_index(op) >= op_index(Op::Dxx)) {
            INFO("operator " << op_name(op));
            CHECK(max_error(nodes, D, op, quadratic) < 1e-7);
            CHECK(max_error(nodes, D, op, quadratic, true) < 1e-7);  // boundary nodes too
          }
      }
    }
  }
}

TEST_CASE("GSPH sequential form (paper eqs 2-3) is exact inside but not at the boundary",
          "[core][gsph][quick]") {
  const NodeSet nodes = uniform_grid(2, 13);
  MethodParams p;
  p.gsph.form = GsphForm::Sequential;
  auto engine = make_engine(p, 2);
  const Operators D = build_operators(nodes, *engine);
  const PolynomialField linear(2, 1, 3), quadratic(2, 2, 4);
  CHECK(max_error(nodes, D, Op::Dx, linear) < 1e-10);
  CHECK(max_error(nodes, D, Op::Dy, linear) < 1e-10);
  // Interior stencils far enough from the boundary are symmetric: exact for quadratics there.
  const Eigen::VectorXd lap = D[Op::Laplacian] * quadratic.sample(nodes);
  const Eigen::VectorXd ex = quadratic.exact(nodes, Op::Laplacian);
  double deep = 0.0, boundary = 0.0;
  const double margin = 3.0 / 12.0;
  for (Index i = 0; i < nodes.size(); ++i) {
    const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
    const double e = std::abs(lap[i] - ex[i]);
    if (std::min({x, y, 1 - x, 1 - y}) > margin - 1e-12) deep = std::max(deep, e);
    if (nodes.is_boundary(i)) boundary = std::max(boundary, e);
  }
  CHECK(deep < 1e-8);
  CHECK(boundary > 1e-2);  // the gradient's O(h) error at one-sided stencils, divided by h
}

TEST_CASE("GSPH value estimate (paper eq 1) and the interpolating RBF values", "[core][gsph]") {
  NodeSet nodes = uniform_grid(2, 11);
  const Op ops[] = {Op::Value};
  MethodParams p;
  auto gsph = make_engine(p, 2);
  const Operators G = build_operators(nodes, *gsph, ops);
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(nodes.size());
  CHECK((G[Op::Value] * one - one).cwiseAbs().maxCoeff() < 1e-14);  // normalised: constants exact
  // A kernel average: exact for linears only where the stencil is symmetric (away from walls).
  const PolynomialField linear(2, 1, 5);
  const Eigen::VectorXd err = G[Op::Value] * linear.sample(nodes) - linear.sample(nodes);
  double inside = 0.0, boundary = 0.0;
  for (Index i = 0; i < nodes.size(); ++i) {
    const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
    if (std::min({x, y, 1 - x, 1 - y}) > 0.35) inside = std::max(inside, std::abs(err[i]));
    if (nodes.is_boundary(i)) boundary = std::max(boundary, std::abs(err[i]));
  }
  CHECK(inside < 1e-14);
  CHECK(boundary > 1e-3);
  p.method = "rbf-fd";
  auto fd = make_engine(p, 2);
  const Operators F = build_operators(nodes, *fd, ops);
  CHECK((F[Op::Value] * linear.sample(nodes) - linear.sample(nodes)).cwiseAbs().maxCoeff() == 0.0);
}
