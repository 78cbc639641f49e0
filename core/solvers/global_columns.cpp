#include "core/solvers/global_columns.hpp"

#include <algorithm>

#include "core/common/errors.hpp"
#include "core/parallel/petsc_session.hpp"

namespace meshfree {

GlobalColumns::GlobalColumns(const ProcessGroup& group, const DistributedBlock& block)
    : comm_(group.comm), rank_(group.rank), block_columns_(block.column_count()) {
  if (static_cast<int>(block.owned_counts.size()) != group.size)
    throw RunError(
        "GlobalColumns: the block has no per-process counts (make_distributed_block gives them)");
  offsets_.assign(static_cast<std::size_t>(group.size) + 1, 0);
  for (int r = 0; r < group.size; ++r)
    offsets_[r + 1] = offsets_[r] + static_cast<PetscInt>(block.owned_counts[r]);
  global_.reserve(static_cast<std::size_t>(block_columns_));
  for (Index c = 0; c < block.owned_count(); ++c)
    global_.push_back(first() + static_cast<PetscInt>(c));
  for (int g : block.ghost_global) global_.push_back(static_cast<PetscInt>(g));
  for (Index c = 0; c < size(); ++c) local_of_.emplace(global_[c], c);
}

int GlobalColumns::owner(PetscInt global) const {
  return static_cast<int>(std::upper_bound(offsets_.begin(), offsets_.end(), global) -
                          offsets_.begin()) -
         1;
}

Index GlobalColumns::local(PetscInt global) {
  auto [it, added] = local_of_.emplace(global, size());
  if (added) global_.push_back(global);
  return it->second;
}

PetscMatrix GlobalColumns::distributed(const SparseMatrix& owned_rows) const {
  if (owned_rows.cols() != block_columns_)
    throw RunError("GlobalColumns: not an owned-row operator of this block");
  return PetscMatrix(
      comm_, owned_rows, first(),
      std::vector<PetscInt>(global_.begin(),
                            global_.begin() + static_cast<std::ptrdiff_t>(block_columns_)));
}

void product_rows(const PetscMatrix& a, const PetscMatrix& b, double scale,
                  const std::vector<Index>& rows, GlobalColumns& columns,
                  std::vector<Eigen::Triplet<double, int>>& out) {
  Mat ab = nullptr;
  petsc_check(MatMatMult(a.mat(), b.mat(), MAT_INITIAL_MATRIX, PETSC_DEFAULT, &ab), "MatMatMult");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const PetscInt row = columns.first() + static_cast<PetscInt>(rows[k]);
    PetscInt count = 0;
    const PetscInt* cols = nullptr;
    const PetscScalar* vals = nullptr;
    petsc_check(MatGetRow(ab, row, &count, &cols, &vals), "MatGetRow");
    for (PetscInt e = 0; e < count; ++e)
      out.emplace_back(static_cast<int>(k), static_cast<int>(columns.local(cols[e])),
                       scale * vals[e]);
    petsc_check(MatRestoreRow(ab, row, &count, &cols, &vals), "MatRestoreRow");
  }
  MatDestroy(&ab);
}

}  // namespace meshfree
