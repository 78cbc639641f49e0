// Our row-major Eigen operators as PETSc AIJ matrices. Both formats are CSR with int indices:
// the pattern is handed over once (MatSeqAIJSetPreallocationCSR) and new values of the same
// pattern are one copy of the value array, no per-entry calls. Eigen stays the operator store.
// In a distributed run (core/parallel/distributed_block) the matrix is a process's owned rows, with
// its columns owned first and then the halo's, and becomes its rows of an MPIAIJ matrix: each local
// column gets its global index, and each row's entries are handed to PETSc in global order.
// Invariant: set_values accepts only a matrix of the pattern the PetscMatrix was made with.
#pragma once

#include <petscmat.h>
#include <petscvec.h>

#include <Eigen/Core>
#include <vector>

#include "core/operators/operators.hpp"

namespace meshfree {

class PetscMatrix {
 public:
  // m must be compressed (build_operators' and setFromTriplets' output are).
  PetscMatrix(MPI_Comm comm, const SparseMatrix& m);
  // Distributed: m holds this process's rows, global rows first_row.., and local column c is
  // global column global_column[c]; the owned columns are the rows' own (a square system).
  PetscMatrix(MPI_Comm comm, const SparseMatrix& m, PetscInt first_row,
              const std::vector<PetscInt>& global_column);
  ~PetscMatrix();
  PetscMatrix(const PetscMatrix&) = delete;
  PetscMatrix& operator=(const PetscMatrix&) = delete;

  void set_values(const SparseMatrix& m);
  Mat mat() const { return mat_; }

 private:
  Mat mat_ = nullptr;
  Index rows_ = 0, nonzeros_ = 0;
  // Distributed: row r's entries in global column order are m's entries order_[k] for k in
  // [outer r, outer r+1), with global columns columns_[k].
  bool distributed_ = false;
  PetscInt first_row_ = 0;
  std::vector<PetscInt> columns_;
  std::vector<int> order_;
  std::vector<PetscScalar> row_values_;
};

// An owned PETSc vector of n entries on comm (this process's n entries of a distributed vector
// when comm has more than one process).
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
