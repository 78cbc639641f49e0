// The grad-h term of paper eq 11 on a graded node set (the tensor grid of paper eq 12, n = 41,
// where dx varies by a factor of 1.4). Measured and asserted: GSPH stays exact for
// quadratics with or without the term (it only changes the weighting functions) and its du/dx
// estimate changes by 0.35% of its error (6.7e-6 against 1.9e-3); for standard uncorrected SPH the
// term changes the error by about 1% (max over all nodes 1.180 without, 1.168 with), while SPH's
// error does not converge on graded nodes at all, unlike GSPH's.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "support/polynomial_fields.hpp"

using namespace meshfree;

namespace {

NodeSet graded_grid(int n) {
  std::vector<double> ax(n);
  for (int k = 0; k < n; ++k)
    ax[k] = 0.5 * (1.0 - std::sqrt(2.0) * std::cos(M_PI / 4 + k * M_PI / (2.0 * (n - 1))));
  return tensor_grid({ax, ax});
}

struct DxError {
  double all = 0.0, deep = 0.0;  // deep: more than 0.2 from the boundary
  Eigen::VectorXd values;
};

DxError dx_error(const NodeSet& nodes, const std::string& method, GradHMode g) {
  MethodParams p;
  p.method = method;
  p.gsph.kernel = KernelType::W3;
  p.gsph.grad_h = g;
  auto engine = make_engine(p, 2);
  const Op ops[] = {Op::Dx};
  const Operators D = build_operators(nodes, *engine, ops);
  DxError e;
  Eigen::VectorXd u(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i)
    u[i] = std::sin(2 * nodes.coord(i, 0)) * std::cos(nodes.coord(i, 1) * nodes.coord(i, 1));
  e.values = D[Op::Dx] * u;
  for (Index i = 0; i < nodes.size(); ++i) {
    const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
    const double err = std::abs(e.values[i] - 2 * std::cos(2 * x) * std::cos(y * y));
    e.all = std::max(e.all, err);
    if (std::min({x, y, 1 - x, 1 - y}) > 0.2) e.deep = std::max(e.deep, err);
  }
  return e;
}

}  // namespace

TEST_CASE("grad-h term: GSPH stays exact and barely changes", "[core][variable-h][quick]") {
  const NodeSet nodes = graded_grid(41);
  REQUIRE(nodes.max_spacing() / nodes.min_spacing() > 1.35);
  MethodParams p;
  p.gsph.grad_h = GradHMode::Auto;
  GsphWeights engine(p.gsph, 2);
  const Operators D = build_operators(nodes, engine);
  CHECK(engine.grad_h_active());  // h varies, so Auto turns it on
  const test::PolynomialField quadratic(2, 2, 17);
  for (Op op : ops_for_dim(2)) {
    INFO(op_name(op));
    CHECK((D[op] * quadratic.sample(nodes) - quadratic.exact(nodes, op)).cwiseAbs().maxCoeff() <
          1e-7);
  }
  const DxError on = dx_error(nodes, "gsph", GradHMode::On);
  const DxError off = dx_error(nodes, "gsph", GradHMode::Off);
  const double change = (on.values - off.values).cwiseAbs().maxCoeff();
  CHECK(change > 0.0);             // the term is there...
  CHECK(change < 1e-2 * off.all);  // ...and changes the GSPH estimate by < 1% of its error
  CHECK(on.all == Approx(off.all).epsilon(1e-2));
}

TEST_CASE("grad-h term: standard SPH with and without it", "[core][variable-h][quick]") {
  const DxError on = dx_error(graded_grid(41), "sph", GradHMode::On);
  const DxError off = dx_error(graded_grid(41), "sph", GradHMode::Off);
  const double rel = (off.all - on.all) / off.all;
  CHECK(rel > 0.002);  // measured 1.0%: the term helps where h varies fastest (near the walls)
  CHECK(rel < 0.05);
  CHECK(on.deep == Approx(off.deep).epsilon(0.05));
  // Uncorrected SPH is inconsistent on graded nodes: its error does not fall with n, while
  // GSPH's falls at second order.
  const DxError sph81 = dx_error(graded_grid(81), "sph", GradHMode::On);
  const DxError gsph41 = dx_error(graded_grid(41), "gsph", GradHMode::On);
  const DxError gsph81 = dx_error(graded_grid(81), "gsph", GradHMode::On);
  CHECK(sph81.deep > 0.5 * on.deep);
  CHECK(gsph41.all / gsph81.all > 3.0);
  CHECK(sph81.deep > 10.0 * gsph81.deep);
}
