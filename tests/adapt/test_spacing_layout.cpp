// The scattered layout from a spacing function: local nearest-neighbour distances follow h(x),
// no near-coincident nodes, the node count follows the integral of 1/h^2, the boundary is
// tagged, volumes tile the square, and RBF-FD derivatives on the nodes converge.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "adapt/spacing_layout.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

namespace {

double graded(double x, double, double h0) { return h0 * (1.0 + 2.0 * x); }  // 3x coarser at x = 1

// Nearest-neighbour distance over h at every node.
std::vector<double> nn_ratio(const NodeSet& nodes, double h0) {
  const NeighbourSearch search(nodes);
  std::vector<double> out;
  for (Index i = 0; i < nodes.size(); ++i) {
    const std::vector<Index> nn = search.nearest(nodes.point_data(i), 2);
    out.push_back((nodes.point(nn[1]) - nodes.point(i)).norm() /
                  graded(nodes.coord(i, 0), nodes.coord(i, 1), h0));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("spacing-function layout follows h and tiles the square", "[adapt][spacing][quick]") {
  const double h0 = 0.02;
  const NodeSet nodes =
      spacing_function_layout([&](double x, double y) { return graded(x, y, h0); });
  // Integral of 1/h^2 over the square = 1/(3 h0^2); a hexagonal packing holds 2/sqrt(3) nodes per
  // h^2.
  const double expected = 2.0 / std::sqrt(3.0) / (3.0 * h0 * h0);
  INFO(nodes.size() << " nodes, expected about " << expected);
  CHECK(nodes.size() > 0.75 * expected);
  CHECK(nodes.size() < 1.25 * expected);
  const std::vector<double> r = nn_ratio(nodes, h0);
  INFO("nearest-neighbour distance / h: min " << r.front() << ", 5% " << r[r.size() / 20]
                                              << ", median " << r[r.size() / 2] << ", 95% "
                                              << r[r.size() * 19 / 20]);
  CHECK(r.front() > 0.45);
  CHECK(r[r.size() / 20] > 0.7);
  CHECK(r[r.size() * 19 / 20] < 1.2);
  CHECK(nodes.volumes().sum() == Approx(1.0).epsilon(1e-12));
  int boundary = 0;
  for (Index i = 0; i < nodes.size(); ++i) {
    const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
    const bool on = std::min({x, 1.0 - x, y, 1.0 - y}) <= 1e-12;
    CHECK(nodes.is_boundary(i) == on);
    boundary += on;
  }
  CHECK(boundary > 0);
}

TEST_CASE("RBF-FD derivatives converge on spacing-function layouts", "[adapt][spacing][quick]") {
  MethodParams mp;
  mp.method = "rbf-fd";
  std::vector<double> err;
  for (double h0 : {0.04, 0.02}) {
    const NodeSet nodes =
        spacing_function_layout([&](double x, double y) { return graded(x, y, h0); });
    auto engine = make_engine(mp, 2);
    const Op want[] = {Op::Dx};
    const Operators ops = build_operators(nodes, *engine, want);
    Eigen::VectorXd u(nodes.size()), ux(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) {
      const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
      u[i] = std::sin(x) * std::cos(y * y);
      ux[i] = std::cos(x) * std::cos(y * y);
    }
    const Eigen::VectorXd e = ops[Op::Dx] * u - ux;
    double worst = 0.0;
    for (Index i = 0; i < nodes.size(); ++i)
      if (!nodes.is_boundary(i)) worst = std::max(worst, std::abs(e[i]));
    err.push_back(worst);
  }
  INFO("max interior du/dx error: h0 0.04 " << err[0] << ", h0 0.02 " << err[1]);
  // Measured: 1.66e-3 and 3.0e-4 (order 2.5; the worst nodes sit next to the sides).
  CHECK(err[1] < 5e-4);
  CHECK(err[0] / err[1] > 4.0);  // better than second order when h halves
}
