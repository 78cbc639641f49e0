// PetscMatrix and PetscVector (core/solvers/petsc_matrix) on their own: the PETSc AIJ matrix made
// from a row-major Eigen operator multiplies a vector exactly as the Eigen operator does (the
// same entries summed in the same order), new values of the same pattern replace the old ones,
// and a matrix of another pattern is refused.
#include <petscmat.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/common/errors.hpp"
#include "core/solvers/petsc_matrix.hpp"

using namespace meshfree;

namespace {

// A nonsymmetric operator with rows of different lengths (an empty row among them).
SparseMatrix sample_operator(int n, double scale) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    if (i == 3) continue;
    t.emplace_back(i, i, scale * (2.0 + std::sin(i)));
    if (i + 2 < n) t.emplace_back(i, i + 2, -scale / (1.0 + i));
    if (i > 0 && i % 2 == 0) t.emplace_back(i, 0, scale * 0.25 * i);
  }
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

Eigen::VectorXd petsc_product(const PetscMatrix& a, const Eigen::VectorXd& x) {
  PetscVector px(PETSC_COMM_SELF, Index(x.size())), py(PETSC_COMM_SELF, Index(x.size()));
  px.copy_from(x);
  REQUIRE(MatMult(a.mat(), px.vec(), py.vec()) == 0);
  Eigen::VectorXd y(x.size());
  py.copy_to(y);
  return y;
}

}  // namespace

TEST_CASE("a PETSc matrix multiplies as its Eigen operator, and takes new values of its pattern",
          "[core][solvers][quick]") {
  const int n = 40;
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = std::cos(0.3 * i) + 0.1 * i;
  const SparseMatrix m = sample_operator(n, 1.0);
  PetscMatrix a(PETSC_COMM_SELF, m);
  PetscInt rows = 0, cols = 0;
  MatGetSize(a.mat(), &rows, &cols);
  CHECK(rows == n);
  CHECK(cols == n);
  const Eigen::VectorXd eigen_y = m * x;
  CHECK((petsc_product(a, x) - eigen_y).cwiseAbs().maxCoeff() == 0.0);

  const SparseMatrix scaled = sample_operator(n, -3.5);
  a.set_values(scaled);
  const Eigen::VectorXd scaled_y = scaled * x;
  CHECK((petsc_product(a, x) - scaled_y).cwiseAbs().maxCoeff() == 0.0);

  SparseMatrix other = sample_operator(n, 1.0);
  other.coeffRef(3, 3) = 1.0;  // a new entry: another pattern
  other.makeCompressed();
  CHECK_THROWS_AS(a.set_values(other), RunError);
}
