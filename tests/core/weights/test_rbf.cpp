// RBF engines (SPEC §4). The paper's MQ-RBF is exact for constants and, with its parameters
// (q = 1.03, c = dx, 3dx support, constant term), its errors saturate: recorded here as the
// paper's method gives them. RBF-FD (PHS r^3 + cubics) is exact for polynomials up to degree 3
// at every node, corners included, and its du/dx error falls at third order; rows of translated
// stencils (a tensor grid) share one computed row, equal to what each row computes alone.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "core/nodes/neighbour_search.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"
#include "problems/cases/derivative_study.hpp"
#include "problems/common/error_norms.hpp"
#include "support/polynomial_fields.hpp"

using namespace meshfree;
using test::PolynomialField;

namespace {

struct SmoothFieldErrors {
  ErrorNorms dx, lap;
};

SmoothFieldErrors smooth_field_errors(const MethodParams& p, int n) {
  const NodeSet nodes = uniform_grid(2, n);
  auto engine = make_engine(p, 2);
  const Operators D = build_operators(nodes, *engine);
  const DerivativeStudyField::Samples f = DerivativeStudyField::sample(nodes);
  return {error_norms(nodes, D[Op::Dx] * f.u, f.dudx),
          error_norms(nodes, D[Op::Laplacian] * f.u, f.laplacian)};
}

}  // namespace

TEST_CASE("MQ-RBF derivative weights are exact for constants", "[core][rbf][quick]") {
  for (int dim = 1; dim <= 3; ++dim) {
    NodeSet nodes = uniform_grid(dim, dim == 3 ? 7 : 11);
    perturb_interior(nodes, 0.2, 3);
    for (double support : {2.0, 3.0}) {
      MethodParams p;
      p.method = "rbf";
      p.mq.support_factor = support;
      auto engine = make_engine(p, dim);
      const Operators D = build_operators(nodes, *engine);
      const Eigen::VectorXd one = Eigen::VectorXd::Ones(nodes.size());
      const double scale = 1.0 / std::pow(nodes.min_spacing(), 2);
      for (Op op : ops_for_dim(dim)) {
        INFO("dim " << dim << " support " << support << " op " << op_name(op));
        CHECK((D[op] * one).cwiseAbs().maxCoeff() < 1e-9 * scale);
      }
    }
  }
}

TEST_CASE("MQ-RBF with the paper's parameters saturates", "[core][rbf][quick]") {
  MethodParams p;
  p.method = "rbf";
  const SmoothFieldErrors e21 = smooth_field_errors(p, 21);
  const SmoothFieldErrors e41 = smooth_field_errors(p, 41);
  const SmoothFieldErrors e81 = smooth_field_errors(p, 81);
  // Measured (3dx support): du/dx interior max 3.96e-3, 2.45e-3, 1.95e-3; boundary ~1e-2;
  // Laplacian interior max 0.52, 0.48, 0.36 (SPEC §4: ~1e-3 inside, ~1e-2 at the boundary,
  // Laplacian 0.2-0.5 not falling).
  CHECK(e81.dx.max_interior > 1e-3);
  CHECK(e81.dx.max_interior < 3e-3);
  CHECK(e81.dx.max_all > 5e-3);
  CHECK(e41.dx.max_interior / e81.dx.max_interior < 1.5);  // far from second order (4x)
  for (const auto& e : {e21, e41, e81}) {
    CHECK(e.lap.max_interior > 0.2);
    CHECK(e.lap.max_interior < 0.6);
  }
}

TEST_CASE("RBF-FD is exact for polynomials up to its degree at corners too",
          "[core][rbf-fd][quick]") {
  const int sizes[] = {0, 15, 9, 6};
  for (int dim = 1; dim <= 3; ++dim) {
    for (double perturbation : {0.0, 0.25}) {
      NodeSet nodes = uniform_grid(dim, sizes[dim]);
      if (perturbation > 0) perturb_interior(nodes, perturbation, 5 + dim);
      MethodParams p;
      p.method = "rbf-fd";
      auto engine = make_engine(p, dim);
      const Operators D = build_operators(nodes, *engine);
      const PolynomialField cubic(dim, 3, 21 + dim);
      const Eigen::VectorXd f = cubic.sample(nodes);
      for (Op op : ops_for_dim(dim)) {
        INFO("dim " << dim << " perturbation " << perturbation << " op " << op_name(op));
        const Eigen::VectorXd err = D[op] * f - cubic.exact(nodes, op);
        CHECK(err.cwiseAbs().maxCoeff() < 1e-7);
      }
    }
  }
}

TEST_CASE("RBF-FD error falls at the expected order", "[core][rbf-fd][quick]") {
  MethodParams p;
  p.method = "rbf-fd";
  std::vector<double> h, dx_err, lap_err;
  for (int n : {21, 41, 81}) {
    const SmoothFieldErrors e = smooth_field_errors(p, n);
    h.push_back(1.0 / (n - 1));
    dx_err.push_back(e.dx.max_all);
    lap_err.push_back(e.lap.max_all);
  }
  // Cubic reproduction: O(h^3) for first derivatives, O(h^2) for second ones (measured 2.9 and
  // 1.8 over all nodes, the boundary rows being one-sided).
  CHECK(observed_order(h, dx_err) > 2.6);
  CHECK(observed_order(h, lap_err) > 1.6);
  CHECK(dx_err.back() < 1e-5);  // n = 81: SPEC §4 measured 4e-6
}

TEST_CASE("Translated stencils share their weights, equal to each row's own local system",
          "[core][rbf-fd]") {
  // A 3D tensor grid: rows whose stencils are translates copy one computed row. Every row must
  // still equal what its own local system gives; a perturbed grid has no translates. The same
  // grid numbered at random (as a distributed run's local set is, in Morton order) lists each
  // stencil's members in another order and must still find its translates.
  MethodParams p;
  p.method = "rbf-fd";
  const NodeSet grid = uniform_grid(3, 13);
  NodeSet shaken = uniform_grid(3, 13);
  perturb_interior(shaken, 0.2, 5);
  NodeSet shuffled(3);
  {
    std::vector<Index> perm(static_cast<std::size_t>(grid.size()));
    for (Index i = 0; i < grid.size(); ++i) perm[i] = i;
    std::mt19937 rng(7);
    std::shuffle(perm.begin(), perm.end(), rng);
    for (Index k : perm) shuffled.add(grid.point(k), grid.spacing(k), grid.volume(k), grid.tag(k));
  }
  for (const NodeSet* nodes : std::vector<const NodeSet*>{&grid, &shaken, &shuffled}) {
    auto engine = make_engine(p, 3);
    const NeighbourSearch search(*nodes);
    const Stencils stencils = build_stencils(*nodes, search, *engine);
    const Op ops[] = {Op::Dx, Op::Dzz, Op::Laplacian};
    ReuseStats stats;
    const Operators D = assemble_operators(*nodes, stencils, *engine, ops, nullptr, &stats);
    CHECK(stats.copied == 0);
    CHECK(stats.computed == nodes->size());
    // 13^3 grid: 7^3 distance classes to the faces, a few more where ties in the nearest-node
    // cap break the symmetry (measured: 380 local systems for 2197 rows).
    // Shuffled: measured the same 1817 shared rows as the ordered grid.
    if (nodes != &shaken)
      CHECK(nodes->size() - stats.translated < 400);
    else
      CHECK(stats.translated == 0);
    LocalWorkspace ws;
    double worst = 0.0;
    for (Index i = 0; i < nodes->size(); ++i) {
      const auto st = stencils.of(i);
      Eigen::MatrixXd w = Eigen::MatrixXd::Zero(kOpCount, static_cast<Eigen::Index>(st.size()));
      engine->compute(*nodes, i, st, w, ws);
      for (Op op : ops) {
        const double scale = w.row(op_index(op)).cwiseAbs().maxCoeff();
        for (std::size_t k = 0; k < st.size(); ++k)
          worst = std::max(worst, std::abs(D[op].coeff(i, st[k]) -
                                           w(op_index(op), static_cast<Eigen::Index>(k))) /
                                      scale);
      }
    }
    INFO((nodes == &grid       ? "grid"
          : nodes == &shuffled ? "shuffled"
                               : "perturbed")
         << ": " << stats.translated << " rows shared");
    CHECK(worst < 1e-11);
  }
}
