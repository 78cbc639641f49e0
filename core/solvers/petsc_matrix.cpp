#include "core/solvers/petsc_matrix.hpp"

#include <algorithm>

#include "core/common/errors.hpp"
#include "core/parallel/petsc_session.hpp"

namespace meshfree {

namespace {

void require_serial(MPI_Comm comm, const char* what) {
  PetscMPIInt size = 1;
  MPI_Comm_size(comm, &size);
  if (size != 1)
    throw RunError(std::string(what) + ": a single-process matrix on a communicator of " +
                   std::to_string(size) + " processes (give the distributed rows and columns)");
}

}  // namespace

PetscMatrix::PetscMatrix(MPI_Comm comm, const SparseMatrix& m)
    : rows_(m.rows()), nonzeros_(m.nonZeros()) {
  require_serial(comm, "PetscMatrix");
  if (!m.isCompressed()) throw RunError("PetscMatrix: the Eigen matrix must be compressed");
  petsc_check(MatCreate(comm, &mat_), "MatCreate");
  petsc_check(MatSetSizes(mat_, m.rows(), m.cols(), m.rows(), m.cols()), "MatSetSizes");
  petsc_check(MatSetType(mat_, MATSEQAIJ), "MatSetType");
  petsc_check(
      MatSeqAIJSetPreallocationCSR(mat_, m.outerIndexPtr(), m.innerIndexPtr(), m.valuePtr()),
      "MatSeqAIJSetPreallocationCSR");
}

PetscMatrix::PetscMatrix(MPI_Comm comm, const SparseMatrix& m, PetscInt first_row,
                         const std::vector<PetscInt>& global_column)
    : rows_(m.rows()), nonzeros_(m.nonZeros()), distributed_(true), first_row_(first_row) {
  if (!m.isCompressed()) throw RunError("PetscMatrix: the Eigen matrix must be compressed");
  if (static_cast<Index>(global_column.size()) != m.cols() || m.cols() < m.rows())
    throw RunError("PetscMatrix: " + std::to_string(global_column.size()) +
                   " global columns for a " + std::to_string(m.rows()) + " x " +
                   std::to_string(m.cols()) + " block of rows");
  const int* outer = m.outerIndexPtr();
  const int* inner = m.innerIndexPtr();
  columns_.resize(static_cast<std::size_t>(nonzeros_));
  order_.resize(static_cast<std::size_t>(nonzeros_));
  std::vector<PetscInt> diagonal(static_cast<std::size_t>(rows_)),
      off(static_cast<std::size_t>(rows_));
  const PetscInt last_row = first_row + static_cast<PetscInt>(rows_);
  for (Index r = 0; r < rows_; ++r) {
    for (int k = outer[r]; k < outer[r + 1]; ++k) order_[k] = k;
    std::sort(order_.begin() + outer[r], order_.begin() + outer[r + 1],
              [&](int a, int b) { return global_column[inner[a]] < global_column[inner[b]]; });
    for (int k = outer[r]; k < outer[r + 1]; ++k) {
      columns_[k] = global_column[inner[order_[k]]];
      ++(columns_[k] >= first_row && columns_[k] < last_row ? diagonal[r] : off[r]);
    }
  }
  row_values_.resize(static_cast<std::size_t>(m.cols()));
  petsc_check(MatCreate(comm, &mat_), "MatCreate");
  petsc_check(MatSetSizes(mat_, m.rows(), m.rows(), PETSC_DETERMINE, PETSC_DETERMINE),
              "MatSetSizes");
  petsc_check(MatSetType(mat_, MATMPIAIJ), "MatSetType");
  petsc_check(MatMPIAIJSetPreallocation(mat_, 0, diagonal.data(), 0, off.data()),
              "MatMPIAIJSetPreallocation");
  set_values(m);
}

PetscMatrix::~PetscMatrix() {
  if (mat_) MatDestroy(&mat_);
}

void PetscMatrix::set_values(const SparseMatrix& m) {
  if (m.rows() != rows_ || m.nonZeros() != nonzeros_ || !m.isCompressed())
    throw RunError(
        "PetscMatrix::set_values: the matrix does not have the pattern this PETSc matrix was made "
        "with");
  if (distributed_) {
    const int* outer = m.outerIndexPtr();
    const double* v = m.valuePtr();
    for (Index r = 0; r < rows_; ++r) {
      const int from = outer[r], count = outer[r + 1] - outer[r];
      for (int k = 0; k < count; ++k) row_values_[k] = v[order_[from + k]];
      const PetscInt row = first_row_ + static_cast<PetscInt>(r);
      petsc_check(MatSetValues(mat_, 1, &row, count, columns_.data() + from, row_values_.data(),
                               INSERT_VALUES),
                  "MatSetValues");
    }
    petsc_check(MatAssemblyBegin(mat_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    petsc_check(MatAssemblyEnd(mat_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
    return;
  }
  PetscScalar* a = nullptr;
  petsc_check(MatSeqAIJGetArray(mat_, &a), "MatSeqAIJGetArray");
  std::copy(m.valuePtr(), m.valuePtr() + m.nonZeros(), a);
  // Restoring marks the matrix changed, so a preconditioner built on it is rebuilt.
  petsc_check(MatSeqAIJRestoreArray(mat_, &a), "MatSeqAIJRestoreArray");
}

PetscVector::PetscVector(MPI_Comm comm, Index n) {
  PetscMPIInt size = 1;
  MPI_Comm_size(comm, &size);
  if (size == 1)
    petsc_check(VecCreateSeq(comm, n, &vec_), "VecCreateSeq");
  else
    petsc_check(VecCreateMPI(comm, n, PETSC_DETERMINE, &vec_), "VecCreateMPI");
}

PetscVector::~PetscVector() {
  if (vec_) VecDestroy(&vec_);
}

void PetscVector::copy_from(const Eigen::Ref<const Eigen::VectorXd>& x) {
  PetscScalar* a = nullptr;
  petsc_check(VecGetArrayWrite(vec_, &a), "VecGetArrayWrite");
  std::copy(x.data(), x.data() + x.size(), a);
  petsc_check(VecRestoreArrayWrite(vec_, &a), "VecRestoreArrayWrite");
}

void PetscVector::copy_to(Eigen::Ref<Eigen::VectorXd> x) const {
  const PetscScalar* a = nullptr;
  petsc_check(VecGetArrayRead(vec_, &a), "VecGetArrayRead");
  std::copy(a, a + x.size(), x.data());
  petsc_check(VecRestoreArrayRead(vec_, &a), "VecRestoreArrayRead");
}

}  // namespace meshfree
