#include "core/petsc_matrix.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "core/petsc_session.hpp"

namespace meshfree {

namespace {

void require_serial(MPI_Comm comm, const char* what) {
  PetscMPIInt size = 1;
  MPI_Comm_size(comm, &size);
  if (size != 1) throw InputError(std::string(what) + ": only single-process communicators are supported so far");
}

}  // namespace

PetscMatrix::PetscMatrix(MPI_Comm comm, const SparseMatrix& m) : rows_(m.rows()), nonzeros_(m.nonZeros()) {
  require_serial(comm, "PetscMatrix");
  if (!m.isCompressed()) throw RunError("PetscMatrix: the Eigen matrix must be compressed");
  petsc_check(MatCreate(comm, &mat_), "MatCreate");
  petsc_check(MatSetSizes(mat_, m.rows(), m.cols(), m.rows(), m.cols()), "MatSetSizes");
  petsc_check(MatSetType(mat_, MATSEQAIJ), "MatSetType");
  petsc_check(MatSeqAIJSetPreallocationCSR(mat_, m.outerIndexPtr(), m.innerIndexPtr(), m.valuePtr()),
              "MatSeqAIJSetPreallocationCSR");
}

PetscMatrix::~PetscMatrix() {
  if (mat_) MatDestroy(&mat_);
}

void PetscMatrix::set_values(const SparseMatrix& m) {
  if (m.rows() != rows_ || m.nonZeros() != nonzeros_ || !m.isCompressed())
    throw RunError("PetscMatrix::set_values: the matrix does not have the pattern this PETSc matrix was made with");
  PetscScalar* a = nullptr;
  petsc_check(MatSeqAIJGetArray(mat_, &a), "MatSeqAIJGetArray");
  std::copy(m.valuePtr(), m.valuePtr() + m.nonZeros(), a);
  // Restoring marks the matrix changed, so a preconditioner built on it is rebuilt.
  petsc_check(MatSeqAIJRestoreArray(mat_, &a), "MatSeqAIJRestoreArray");
}

PetscVector::PetscVector(MPI_Comm comm, Index n) {
  require_serial(comm, "PetscVector");
  petsc_check(VecCreateSeq(comm, n, &vec_), "VecCreateSeq");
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
