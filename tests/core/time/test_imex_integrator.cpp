// IMEX Runge-Kutta integration (core/time/imex_integrator): the orders 2 and 3 of ARS(2,3,2) and
// ARS(4,4,3) on a coupled nonlinear system whose implicit part reaches into a constrained
// (Dirichlet) row, L-stability on a stiff decay far beyond any explicit limit, the explicit
// parts' stability limits measured from the tableaux, the IMEX step rule, and the stage
// guesses extrapolated over equal steps (fewer GMRES iterations, the same accuracy).
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "core/common/errors.hpp"
#include "core/time/imex_integrator.hpp"
#include "core/time/time_loop.hpp"

using namespace meshfree;

namespace {

SparseMatrix dense_to_sparse(const std::vector<std::vector<double>>& a) {
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < a[i].size(); ++j)
      if (a[i][j] != 0.0) t.emplace_back(static_cast<int>(i), static_cast<int>(j), a[i][j]);
  SparseMatrix m(static_cast<Index>(a.size()), static_cast<Index>(a.size()));
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

// Exact solution (sin t, cos t, cos t): u0, u1 free with the implicit part
// L = [[-1, -2, 0.3], [2, -1, 0], [0, 0, 0]], u2 Dirichlet (cos t), and the explicit part
// E = -0.5 u0 u1 + f(t) on both free rows with f making the exact solution hold.
double coupled_error(TimeScheme scheme, double dt) {
  ImplicitPart part;
  part.linear = dense_to_sparse({{-1, -2, 0.3}, {2, -1, 0}, {0, 0, 0}});
  part.constraint = dense_to_sparse({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  part.boundary_data = [](double t, Fields& b) { b(2, 0) = std::cos(t); };
  auto rhs = [](double t, const Fields& u, Fields& e) {
    const double s = std::sin(t), c = std::cos(t), n = -0.5 * u(0, 0) * u(1, 0) + 0.5 * s * c;
    e(0, 0) = n + 3.0 * c + s - 0.3 * c;
    e(1, 0) = n + c - 3.0 * s;
    e(2, 0) = 1e3;  // never used: the constrained row is the boundary data
  };
  ImexIntegrator integ(
      scheme, 3, 1, rhs, part, [](double t, Fields& u) { u(2, 0) = std::cos(t); },
      LinearSolverParams{});
  Fields u(3, 1);
  u << 0.0, 1.0, 1.0;
  const int steps = static_cast<int>(std::lround(1.0 / dt));
  for (int k = 0; k < steps; ++k) integ.step(k * dt, dt, u);
  return std::max(std::abs(u(0, 0) - std::sin(1.0)), std::abs(u(1, 0) - std::cos(1.0)));
}

std::complex<double> explicit_stability(const ImexTableau& t, std::complex<double> z) {
  std::vector<std::complex<double>> k(t.stages);
  std::complex<double> r = 1.0;
  for (int i = 0; i < t.stages; ++i) {
    std::complex<double> y = 1.0;
    for (int j = 0; j < i; ++j) y += z * t.ae[i][j] * k[j];
    k[i] = y;
    r += z * t.be[i] * y;
  }
  return r;
}

}  // namespace

TEST_CASE("IMEX schemes converge at their orders with a constrained row",
          "[core][time][imex][quick]") {
  for (TimeScheme scheme :
       {TimeScheme::ImexArs232, TimeScheme::ImexArs343, TimeScheme::ImexArs443}) {
    const double min_order = imex_tableau(scheme).order - 0.15;
    const double e1 = coupled_error(scheme, 0.1), e2 = coupled_error(scheme, 0.05),
                 e3 = coupled_error(scheme, 0.025);
    INFO(time_scheme_name(scheme) << " errors " << e1 << " " << e2 << " " << e3);
    CHECK(std::log2(e2 / e3) > min_order);
    CHECK(std::log2(e1 / e2) > min_order - 0.3);
    CHECK(e3 < 1e-4);
  }
}

// u' = -k (u - g) + cos t with g = sin t a constrained node that L reaches into (as a
// Dirichlet neighbour does in a diffusion operator): exact u = sin t + e^{-kt}, the transient
// started by u(0) = 1 is gone after one step. Returns the error at t = 2.
double stiff_error(TimeScheme scheme, double dt, long* factorisations) {
  const double k = 1e6;
  ImplicitPart part;
  part.linear = dense_to_sparse({{-k, k}, {0, 0}});
  part.constraint = dense_to_sparse({{1, 0}, {0, 1}});
  part.boundary_data = [](double t, Fields& b) { b(1, 0) = std::sin(t); };
  ImexIntegrator integ(
      scheme, 2, 1,
      [](double t, const Fields&, Fields& e) {
        e.setZero();
        e(0, 0) = std::cos(t);
      },
      part, [](double t, Fields& u) { u(1, 0) = std::sin(t); }, LinearSolverParams{});
  Fields u(2, 1);
  u << 1.0, 0.0;
  const int steps = static_cast<int>(std::lround(2.0 / dt));
  for (int s = 0; s < steps; ++s) integ.step(s * dt, dt, u);
  *factorisations = integ.factorisations();
  return std::abs(u(0, 0) - std::sin(2.0));
}

TEST_CASE("IMEX schemes are L-stable on a stiff decay at a step 1e5 times its explicit limit",
          "[core][time][imex][quick]") {
  long f = 0;
  // ARS(4,4,3) is stiffly accurate (its result is its last stage): the error stays at order 3.
  CHECK(stiff_error(TimeScheme::ImexArs443, 0.2, &f) < 1e-5);
  CHECK(f == 1);
  // ARS(2,3,2)'s result is not its last stage: in the stiff limit the explicit weights leave an
  // O(dt^2) error that the decay does not remove. It stays bounded and second order.
  const double e1 = stiff_error(TimeScheme::ImexArs232, 0.2, &f),
               e2 = stiff_error(TimeScheme::ImexArs232, 0.1, &f);
  INFO("ARS(2,3,2) stiff errors " << e1 << " " << e2);
  CHECK(e1 < 0.1 * 0.2 * 0.2);
  CHECK(e1 / e2 > 3.5);
  // ARS(3,4,3)'s implicit part is stiffly accurate but its explicit weights are not its last
  // stage's: the stiff limit keeps an error of the explicit part's order in the forcing.
  const double e3 = stiff_error(TimeScheme::ImexArs343, 0.2, &f),
               e4 = stiff_error(TimeScheme::ImexArs343, 0.1, &f);
  INFO("ARS(3,4,3) stiff errors " << e3 << " " << e4);
  CHECK(e3 < 0.15 * 0.2 * 0.2);
  CHECK(e3 / e4 > 3.5);
}

TEST_CASE("IMEX explicit parts' stability limits are those the step rule uses",
          "[core][time][imex][quick]") {
  for (TimeScheme scheme :
       {TimeScheme::ImexArs232, TimeScheme::ImexArs343, TimeScheme::ImexArs443}) {
    const ImexTableau t = imex_tableau(scheme);
    const double im = imaginary_axis_limit(scheme), re = real_axis_limit(scheme);
    INFO(time_scheme_name(scheme));
    for (double f : {0.25, 0.5, 0.75, 0.999}) {
      CHECK(std::abs(explicit_stability(t, {0.0, f * im})) <= 1.0 + 1e-12);
      CHECK(std::abs(explicit_stability(t, {-f * re, 0.0})) <= 1.0 + 1e-12);
    }
    CHECK(std::abs(explicit_stability(t, {0.0, 1.002 * im})) > 1.0);
    CHECK(std::abs(explicit_stability(t, {-1.002 * re, 0.0})) > 1.0);
  }
}

TEST_CASE("IMEX refuses a boundary-condition row where the implicit term acts",
          "[core][time][imex][quick]") {
  // L Y is taken from the stage equation, which holds only where C is the identity.
  ImplicitPart part;
  part.linear = dense_to_sparse({{-1, 1}, {0, 0}});
  part.constraint = dense_to_sparse({{1, 0.5}, {0, 1}});
  part.boundary_data = [](double, Fields&) {};
  CHECK_THROWS_WITH(ImexIntegrator(
                        TimeScheme::ImexArs343, 2, 1, nullptr, part, [](double, Fields&) {},
                        LinearSolverParams{}),
                    Catch::Contains("C must be the identity where L acts"));
  part.constraint = dense_to_sparse({{1, 0}, {0, 1}});
  CHECK_NOTHROW(ImexIntegrator(
      TimeScheme::ImexArs343, 2, 1, nullptr, part, [](double, Fields&) {}, LinearSolverParams{}));
}

TEST_CASE("the IMEX step is set by advection alone", "[core][time][imex][quick]") {
  const StabilityRadii radii{1e6, 10.0};
  CHECK(stable_time_step(TimeScheme::ImexArs443, radii, 0.8) <= 0.8 * 1.5698 / 10.0);
  CHECK(stable_time_step(TimeScheme::ImexArs443, radii, 0.8) >
        0.84 * 0.8 * 1.5698 / 10.0);  // 2^(-1/4) = 0.841
  CHECK(stable_time_step(TimeScheme::SspRk3, radii, 0.8) < 1e-5);
  CHECK_THROWS_AS(stable_time_step(TimeScheme::ImexArs232, StabilityRadii{1e6, 0.0}, 0.8),
                  InputError);
  CHECK_THROWS_AS(require_explicit_scheme(TimeScheme::ImexArs443, "cavity"), InputError);
}

// u_t = lap u + f on the unit square, 5-point Laplacian on 32^2 nodes with Dirichlet edges,
// exact u = sin(pi x) sin(pi y) (1 + 0.5 sin 3t) for the continuous operator: the stage solves
// run through GMRES + ILU(0), whose iteration count the initial guess decides.
struct DiffusionRun {
  Fields u;
  double error = 0.0;
  double first_step_iterations = 0.0, later_iterations = 0.0;  // a solve, averaged
};
DiffusionRun diffusion_run(double dt, int steps, bool change_step_midway,
                           const LinearSolverParams& solver) {
  const int m = 32;
  const double h = 1.0 / (m - 1), pi = 3.14159265358979323846;
  const Index n = m * m;
  auto id = [m](int a, int b) { return static_cast<int>(b * m + a); };
  std::vector<Eigen::Triplet<double>> t;
  for (int b = 1; b + 1 < m; ++b)
    for (int a = 1; a + 1 < m; ++a) {
      t.emplace_back(id(a, b), id(a, b), -4.0 / (h * h));
      for (int nb : {id(a - 1, b), id(a + 1, b), id(a, b - 1), id(a, b + 1)})
        t.emplace_back(id(a, b), nb, 1.0 / (h * h));
    }
  ImplicitPart part;
  part.linear = SparseMatrix(n, n);
  part.linear.setFromTriplets(t.begin(), t.end());
  part.linear.makeCompressed();
  part.constraint = identity_matrix(n);
  auto shape = [&](Index i) { return std::sin(pi * (i % m) * h) * std::sin(pi * (i / m) * h); };
  auto edge = [&](Index i) { return i % m == 0 || i % m == m - 1 || i / m == 0 || i / m == m - 1; };
  part.boundary_data = [&](double, Fields& b) {
    for (Index i = 0; i < n; ++i)
      if (edge(i)) b(i, 0) = 0.0;
  };
  auto forcing = [&](double time, const Fields&, Fields& e) {
    for (Index i = 0; i < n; ++i)
      e(i, 0) = edge(i) ? 0.0
                        : shape(i) * (1.5 * std::cos(3 * time) +
                                      2 * pi * pi * (1 + 0.5 * std::sin(3 * time)));
  };
  ImexIntegrator integ(
      TimeScheme::ImexArs343, n, 1, forcing, part, [](double, Fields&) {}, solver);
  Fields u(n, 1);
  for (Index i = 0; i < n; ++i) u(i, 0) = shape(i);
  DiffusionRun r;
  double time = 0.0;
  for (int s = 0; s < steps; ++s) {
    const double step = change_step_midway && s >= steps / 2 ? 0.5 * dt : dt;
    integ.step(time, step, u);
    time += step;
    if (s == 0) r.first_step_iterations = double(integ.linear_iterations()) / integ.linear_solves();
  }
  const long first = static_cast<long>(r.first_step_iterations * 3 + 0.5);
  r.later_iterations = double(integ.linear_iterations() - first) / (integ.linear_solves() - 3);
  for (Index i = 0; i < n; ++i)
    r.error = std::max(r.error, std::abs(u(i, 0) - shape(i) * (1 + 0.5 * std::sin(3 * time))));
  r.u = u;
  return r;
}

TEST_CASE("IMEX stage guesses extrapolated over equal steps cut the iterations, not the accuracy",
          "[core][time][imex][quick]") {
  // dt 0.01 is 40 times the explicit limit h^2/4; the 5-point Laplacian's error at h = 1/31
  // (1.2e-3 of the amplitude 1.5) dominates. The same steps with a direct (LU) stage solve are
  // the reference: GMRES from the extrapolated guesses must land on them to its tolerance.
  for (bool halve : {false, true}) {
    const DiffusionRun r = diffusion_run(0.01, 40, halve, imex_solver_params());
    const DiffusionRun lu = diffusion_run(0.01, 40, halve, LinearSolverParams{});
    const double gap = (r.u - lu.u).cwiseAbs().maxCoeff();
    INFO((halve ? "step halved midway" : "equal steps")
         << ": iterations a solve: first step " << r.first_step_iterations << ", later "
         << r.later_iterations << "; max error " << r.error << ", from the LU run's " << gap);
    CHECK(r.error < 2e-3);
    CHECK(gap < 1e-7);
    // A new step size starts the history afresh: the first steps after it solve from the
    // previous stage's guess again.
    CHECK(r.later_iterations < (halve ? 0.7 : 0.6) * r.first_step_iterations);
  }
}
