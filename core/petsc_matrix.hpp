// Our row-major Eigen operators as PETSc AIJ matrices. Both formats are CSR with int indices:
// the pattern is handed over once (MatSeqAIJSetPreallocationCSR) and new values of the same
// pattern are one copy of the value array, no per-entry calls. Eigen stays the operator store.
// Invariant: set_values accepts only a matrix of the pattern the PetscMatrix was made with.
#pragma once

#include <petscmat.h>
#include <petscvec.h>

#include <Eigen/Core>

#include "core/operators.hpp"

namespace meshfree {

class PetscMatrix {
 public:
  // m must be compressed (build_operators' and setFromTriplets' output are).
  PetscMatrix(MPI_Comm comm, const SparseMatrix& m);
  ~PetscMatrix();
  PetscMatrix(const PetscMatrix&) = delete;
  PetscMatrix& operator=(const PetscMatrix&) = delete;

  void set_values(const SparseMatrix& m);
  Mat mat() const { return mat_; }

 private:
  Mat mat_ = nullptr;
  Index rows_ = 0, nonzeros_ = 0;
};

// An owned PETSc vector of n entries on comm.
class PetscVector {
 public:
  PetscVector(MPI_Comm comm, Index n);
  ~PetscVector();
  PetscVector(const PetscVector&) = delete;
  PetscVector& operator=(const PetscVector&) = delete;
  Vec vec() const { return vec_; }
  void copy_from(const Eigen::Ref<const Eigen::VectorXd>& x);
  void copy_to(Eigen::Ref<Eigen::VectorXd> x) const;

 private:
  Vec vec_ = nullptr;
};

}  // namespace meshfree
