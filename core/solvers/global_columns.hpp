// GlobalColumns: the columns of one process's rows of a distributed PETSc matrix.
// The owned-row operators of core/parallel/distributed_block number their columns locally (owned
// nodes, then the halo); a product of two such operators (PETSc's MatMatMult of their MPIAIJ forms)
// reaches beyond the halo, to the halo's own stencil members. This map keeps both: local
// column c < column_count() is the block's, later ones are appended as products meet them;
// global() maps every local column to its global node index (the new, Morton-ordered index of
// core/parallel/node_partition). product_rows gives chosen rows of a product in these local
// columns.
#pragma once

#include <petscmat.h>

#include <unordered_map>
#include <vector>

#include "core/operators/operators.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/solvers/petsc_matrix.hpp"

namespace meshfree {

class GlobalColumns {
 public:
  GlobalColumns(const ProcessGroup& group, const DistributedBlock& block);
  PetscInt first() const { return offsets_[rank_]; }  // this process's first global node
  const std::vector<PetscInt>& offsets() const { return offsets_; }  // per process, and the total
  int owner(PetscInt global) const;  // the process that owns a global node
  Index local(PetscInt global);      // its local column, appended if new
  const std::vector<PetscInt>& global() const { return global_; }
  Index size() const { return static_cast<Index>(global_.size()); }
  // The operator (owned rows, block columns) as this process's rows of an MPIAIJ matrix.
  PetscMatrix distributed(const SparseMatrix& owned_rows) const;

 private:
  MPI_Comm comm_;
  int rank_ = 0;
  Index block_columns_ = 0;
  std::vector<PetscInt> offsets_, global_;
  std::unordered_map<PetscInt, Index> local_of_;
};

// The listed owned rows of the product a * b (MPIAIJ matrices of owned-row operators), scaled,
// as triplets (row position in `rows`, local column, value) appended to out. Collective.
void product_rows(const PetscMatrix& a, const PetscMatrix& b, double scale,
                  const std::vector<Index>& rows, GlobalColumns& columns,
                  std::vector<Eigen::Triplet<double, int>>& out);

}  // namespace meshfree
