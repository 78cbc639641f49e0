// The axis-stretched GSPH kernel (KernelShape::Axes, core/weights/gsph_weights.hpp): on cells
// longer in one direction the kernel W(|S^-1 r|, h) with S = diag(dx_a / dx) sees the grid as
// square. The weights must be the square grid's, rescaled by the chain rule (a property that fails
// for any slip in the stretching or the back-transformation), stay exact for quadratics, and equal
// the isotropic kernel's where the cells are square.
#include <catch2/catch.hpp>

#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "support/polynomial_fields.hpp"

using namespace meshfree;

namespace {

Operators gsph_operators(const NodeSet& nodes, KernelShape shape) {
  MethodParams p;
  p.gsph.kernel = KernelType::W3;
  p.gsph.shape = shape;
  auto engine = make_engine(p, nodes.dim());
  return build_operators(nodes, *engine);
}

double max_abs(const Eigen::SparseMatrix<double, Eigen::RowMajor>& a) {
  return Eigen::MatrixXd(a).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("axis-stretched GSPH kernel: rectangular cells get the square grid's weights rescaled",
          "[core][gsph][quick]") {
  // 13 x 13 nodes on the unit square and on [0, 1] x [0, 2]: cells twice as tall as wide.
  const NodeSet square = tensor_grid({uniform_axis(0.0, 1.0, 13), uniform_axis(0.0, 1.0, 13)});
  const NodeSet tall = tensor_grid({uniform_axis(0.0, 1.0, 13), uniform_axis(0.0, 2.0, 13)});
  REQUIRE(tall.has_anisotropic_spacing());
  REQUIRE_FALSE(square.has_anisotropic_spacing());
  CHECK(tall.axis_spacing(0, 0) == Approx(1.0 / 12));
  CHECK(tall.axis_spacing(0, 1) == Approx(2.0 / 12));
  const Operators S = gsph_operators(square, KernelShape::Axes);
  const Operators T = gsph_operators(tall, KernelShape::Axes);
  // d/dy = (1/2) d/dy_square, d2/dy2 = (1/4) d2/dy2_square, d2/dxdy = (1/2) d2/dxdy_square.
  const double dx_scale = max_abs(S[Op::Dx]);
  CHECK(max_abs(T[Op::Dx] - S[Op::Dx]) < 1e-10 * dx_scale);
  CHECK(max_abs(T[Op::Dy] - 0.5 * S[Op::Dy]) < 1e-10 * dx_scale);
  const double dxx_scale = max_abs(S[Op::Dxx]);
  CHECK(max_abs(T[Op::Dxx] - S[Op::Dxx]) < 1e-10 * dxx_scale);
  CHECK(max_abs(T[Op::Dyy] - 0.25 * S[Op::Dyy]) < 1e-10 * dxx_scale);
  CHECK(max_abs(T[Op::Dxy] - 0.5 * S[Op::Dxy]) < 1e-10 * dxx_scale);
  // The isotropic kernel on the tall cells is a different (wider in x) estimator.
  const Operators I = gsph_operators(tall, KernelShape::Isotropic);
  CHECK(max_abs(I[Op::Dxx] - S[Op::Dxx]) > 1e-3 * dxx_scale);
  // Both shapes are exact for quadratics on the tall cells (joint form).
  const test::PolynomialField quadratic(2, 2, 5);
  for (const Operators* D : {&T, &I})
    for (Op op : ops_for_dim(2)) {
      INFO(op_name(op));
      const Eigen::VectorXd err = (*D)[op] * quadratic.sample(tall) - quadratic.exact(tall, op);
      CHECK(err.cwiseAbs().maxCoeff() < 1e-8);
    }
}

TEST_CASE("axis-stretched GSPH kernel equals the isotropic one on square cells",
          "[core][gsph][quick]") {
  const NodeSet nodes = uniform_grid(2, 11);
  const Operators A = gsph_operators(nodes, KernelShape::Axes);
  const Operators I = gsph_operators(nodes, KernelShape::Isotropic);
  for (Op op : ops_for_dim(2)) {
    INFO(op_name(op));
    CHECK(max_abs(A[op] - I[op]) < 1e-12 * max_abs(I[op]));  // the steps differ by rounding only
  }
}
