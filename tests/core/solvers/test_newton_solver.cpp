// The Newton solver (core/solvers/newton_solver) on its own, on the 1D Bratu problem
// u'' + lambda e^u = 0, u(0) = u(1) = 0, by second-order finite differences. Its lower branch is
// known in closed form: u(x) = -2 ln(cosh((x - 1/2) theta / 2) / cosh(theta / 4)) with
// theta = sqrt(2 lambda) cosh(theta / 4), and no solution exists beyond the fold
// lambda_c = 3.51383... Checks: the discrete solution meets the exact one to the scheme's O(h^2),
// the residuals fall quadratically, the LU is kept across solves (continuation), and beyond the
// fold the solver reports failure instead of a solution.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/solvers/newton_solver.hpp"

using namespace meshfree;

namespace {

class Bratu final : public NonlinearSystem {
 public:
  Bratu(int interior, double lambda) : n_(interior), h_(1.0 / (interior + 1)), lambda_(lambda) {}
  void set_lambda(double lambda) { lambda_ = lambda; }
  Index size() const override { return n_; }
  void residual(const Eigen::Ref<const Eigen::VectorXd>& u,
                Eigen::Ref<Eigen::VectorXd> f) override {
    for (int i = 0; i < n_; ++i) {
      const double left = i > 0 ? u[i - 1] : 0.0, right = i + 1 < n_ ? u[i + 1] : 0.0;
      f[i] = (left - 2.0 * u[i] + right) / (h_ * h_) + lambda_ * std::exp(u[i]);
    }
  }
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& u, SparseMatrix& j) override {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n_; ++i) {
      if (i > 0) t.emplace_back(i, i - 1, 1.0 / (h_ * h_));
      t.emplace_back(i, i, -2.0 / (h_ * h_) + lambda_ * std::exp(u[i]));
      if (i + 1 < n_) t.emplace_back(i, i + 1, 1.0 / (h_ * h_));
    }
    j.resize(n_, n_);
    j.setFromTriplets(t.begin(), t.end());
    j.makeCompressed();
  }
  double residual_measure(const Eigen::Ref<const Eigen::VectorXd>& f) const override {
    return f.cwiseAbs().maxCoeff() / (lambda_ > 0.0 ? lambda_ : 1.0);
  }
  double x(int i) const { return (i + 1) * h_; }

 private:
  int n_;
  double h_, lambda_;
};

// theta of the lower branch by fixed-point iteration (a contraction there).
double bratu_theta(double lambda) {
  double theta = 1.0;
  for (int k = 0; k < 200; ++k) theta = std::sqrt(2.0 * lambda) * std::cosh(theta / 4.0);
  return theta;
}

double bratu_exact(double x, double theta) {
  return -2.0 * std::log(std::cosh((x - 0.5) * theta / 2.0) / std::cosh(theta / 4.0));
}

double max_error(const Bratu& system, const Eigen::VectorXd& u, double lambda) {
  const double theta = bratu_theta(lambda);
  double e = 0.0;
  for (int i = 0; i < u.size(); ++i)
    e = std::max(e, std::abs(u[i] - bratu_exact(system.x(i), theta)));
  return e;
}

}  // namespace

TEST_CASE("Newton solves the Bratu problem to the scheme's second order, quadratically",
          "[core][solvers][quick]") {
  NewtonParams params;
  params.tol = 1e-12;
  double previous = 0.0;
  for (int interior : {49, 99}) {
    Bratu system(interior, 1.0);
    NewtonSolver newton(PETSC_COMM_SELF, system, params);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(interior);
    const NewtonReport report = newton.solve(u);
    REQUIRE(report.converged);
    CHECK(report.iterations <= 6);
    // Quadratic convergence: once the residual is small, each step squares it (up to a constant).
    const auto& r = report.residuals;
    REQUIRE(r.size() >= 3);
    int quadratic_steps = 0;
    for (std::size_t k = 1; k + 1 < r.size(); ++k)
      if (r[k] < 1e-2 && r[k + 1] > 1e-13) {
        CHECK(r[k + 1] < 10.0 * r[k] * r[k]);
        ++quadratic_steps;
      }
    CHECK(quadratic_steps >= 1);  // the check above ran
    const double error = max_error(system, u, 1.0);
    CHECK(error < 1e-5);  // measured 5.7e-6 at h = 1/50, 1.4e-6 at 1/100
    if (previous > 0.0) CHECK(std::log2(previous / error) == Approx(2.0).margin(0.1));
    previous = error;
  }
}

TEST_CASE("Newton keeps its factorisation across a continuation and fails beyond the fold",
          "[core][solvers][quick]") {
  NewtonParams params;
  params.tol = 1e-10;
  Bratu system(99, 1.0);
  NewtonSolver newton(PETSC_COMM_SELF, system, params);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(99);
  int steps = 0;
  for (double lambda : {1.0, 1.2, 1.4, 1.6, 1.8, 2.0}) {
    system.set_lambda(lambda);
    const NewtonReport report = newton.solve(u);
    REQUIRE(report.converged);
    steps += report.iterations;
    CHECK(max_error(system, u, lambda) < 2e-5);  // measured 4.7e-6 (lambda 1) to 8.9e-6 (2)
  }
  // The lagged LU preconditions the later Jacobians: fewer factorisations than Newton steps.
  CHECK(newton.total_factorizations() < steps);
  // Beyond the fold lambda_c = 3.5138 there is no solution: no converged report.
  system.set_lambda(4.0);
  newton.refresh_preconditioner();
  const NewtonReport beyond = newton.solve(u);
  CHECK_FALSE(beyond.converged);
}
