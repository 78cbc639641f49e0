// The iterative stage solver (core/solvers/linear_solver) and its sparsified preconditioner
// (core/operators/sparsified_operator): the sparsified copy keeps the diagonal and the largest
// entries and the row sums, expanded to interleaved fields without coupling them; several fields
// solved at once give each field's own solution; a preconditioner that cannot do the job is
// replaced by one on the whole matrix instead of failing the solve.
#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/operators/sparsified_operator.hpp"
#include "core/solvers/linear_solver.hpp"

using namespace meshfree;

namespace {

// I - s L for a 1D Laplacian with a fourth-neighbour coupling (a wider stencil's far weights),
// Dirichlet identity rows at both ends.
SparseMatrix stage_matrix(int n, double s, double far) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    if (i == 0 || i == n - 1) {
      t.emplace_back(i, i, 1.0);
      continue;
    }
    double diagonal = 1.0 + 2.0 * s;
    t.emplace_back(i, i - 1, -s);
    t.emplace_back(i, i + 1, -s);
    if (i >= 4 && i + 4 < n) {  // a zero-sum far pair
      t.emplace_back(i, i - 4, -s * far);
      t.emplace_back(i, i + 4, -s * far);
      diagonal += 2.0 * s * far;
    }
    t.emplace_back(i, i, diagonal);
  }
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

}  // namespace

TEST_CASE(
    "the sparsified preconditioner keeps the largest entries and the row sums, field by field",
    "[core][solver][quick]") {
  const SparseMatrix a = stage_matrix(20, 3.0, 0.1);
  const SparseMatrix p = sparsified_operator(a, 2, 3);
  REQUIRE(p.rows() == 60);
  for (int i = 0; i < 20; ++i) {
    const double row_sum = a.row(i).sum();
    for (int c = 0; c < 3; ++c) {
      const int r = 3 * i + c;
      CHECK(p.row(r).sum() == Approx(row_sum).epsilon(1e-14));
      int entries = 0;
      for (SparseMatrix::InnerIterator it(p, r); it; ++it) {
        ++entries;
        CHECK(it.col() % 3 == c);  // no coupling between the fields
        if (it.col() != r) CHECK(it.value() == a.coeff(i, it.col() / 3));
      }
      CHECK(entries == (i == 0 || i == 19 ? 1 : 3));  // the diagonal and the two nearest
    }
  }
  CHECK_THROWS(sparsified_operator(a, 0, 1));
}

TEST_CASE("several fields solved at once each get their own solution", "[core][solver][quick]") {
  const int n = 400, fields = 3;
  const SparseMatrix a = stage_matrix(n, 50.0, 0.2);
  Eigen::VectorXd b(n * fields), x = Eigen::VectorXd::Zero(n * fields);
  for (int i = 0; i < n * fields; ++i) b[i] = std::sin(0.37 * i) + (i % fields);
  LinearSolverParams params;
  params.kind = LinearSolverKind::Iterative;
  params.rtol = 1e-12;
  params.components = fields;
  params.preconditioner_keep = 2;
  LinearSolver solver(PETSC_COMM_SELF, a, params);
  solver.solve(b, x, "test solve");
  const Eigen::SparseMatrix<double> column_major = a;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(column_major);
  for (int c = 0; c < fields; ++c) {
    Eigen::VectorXd bc(n), xc(n);
    for (int i = 0; i < n; ++i) bc[i] = b[fields * i + c], xc[i] = x[fields * i + c];
    const Eigen::VectorXd exact = lu.solve(bc);
    CHECK((xc - exact).norm() < 1e-9 * exact.norm());
  }
  CHECK(solver.description().find("sparsified to 3 entries") != std::string::npos);
  CHECK(solver.description().find("whole matrix") == std::string::npos);
}

TEST_CASE("a sparsified preconditioner that fails is replaced by one on the whole matrix",
          "[core][solver][quick]") {
  // Keeping one off-diagonal of a tridiagonal matrix leaves a poor preconditioner; ILU(0) of the
  // whole (tridiagonal) matrix is its exact LU. Three iterations allowed: only the latter does.
  const int n = 300;
  const SparseMatrix a = stage_matrix(n, 200.0, 0.0);
  Eigen::VectorXd b(n), x = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) b[i] = std::cos(0.11 * i);
  LinearSolverParams params;
  params.kind = LinearSolverKind::Iterative;
  params.rtol = 1e-10;
  params.max_iterations = 3;
  params.preconditioner_keep = 1;
  LinearSolver solver(PETSC_COMM_SELF, a, params);
  solver.solve(b, x, "test solve");
  CHECK(solver.description().find("whole matrix") != std::string::npos);
  const Eigen::VectorXd residual = b - Eigen::SparseMatrix<double>(a) * x;
  CHECK(residual.norm() < 1e-9 * b.norm());
  // A solve that converges but slowly with the sparsified copy switches too, for the next ones.
  params.max_iterations = 500;
  LinearSolver slow(PETSC_COMM_SELF, a, params);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  slow.solve(b, z, "test solve");
  INFO("iterations with the sparsified copy: " << slow.iterations());
  CHECK(slow.iterations() > kSparsifiedIterationLimit);
  CHECK(slow.description().find("whole matrix") != std::string::npos);
  const long before = slow.iterations();
  z.setZero();
  slow.solve(b, z, "test solve");
  CHECK(slow.iterations() - before <= 2);
  // Without a fallback left, a failure is an error naming the stage.
  LinearSolverParams strict = params;
  strict.preconditioner_keep = 0;
  strict.max_iterations = 1;
  LinearSolver weak(PETSC_COMM_SELF, stage_matrix(n, 200.0, 0.3), strict);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  CHECK_THROWS_WITH(weak.solve(b, y, "the named stage"), Catch::Contains("the named stage"));
}
