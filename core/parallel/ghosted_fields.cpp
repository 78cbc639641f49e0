#include "core/parallel/ghosted_fields.hpp"

#include <algorithm>
#include <vector>

#include "core/common/errors.hpp"
#include "core/parallel/petsc_session.hpp"

namespace meshfree {

GhostedFields::GhostedFields(const ProcessGroup& group, const DistributedBlock& block,
                             int components)
    : owned_(block.owned_count()), components_(components) {
  const std::vector<PetscInt> ghosts(block.ghost_global.begin(), block.ghost_global.end());
  petsc_check(VecCreateGhostBlock(group.comm, components,
                                  static_cast<PetscInt>(owned_) * components, PETSC_DECIDE,
                                  static_cast<PetscInt>(ghosts.size()), ghosts.data(), &global_),
              "VecCreateGhostBlock (the halo of this process)");
  petsc_check(VecGhostGetLocalForm(global_, &local_form_), "VecGhostGetLocalForm");
  petsc_check(VecGetArray(local_form_, &local_), "VecGetArray");
}

GhostedFields::~GhostedFields() {
  if (local_form_) {
    VecRestoreArray(local_form_, &local_);
    VecGhostRestoreLocalForm(global_, &local_form_);
  }
  if (global_) VecDestroy(&global_);
}

void GhostedFields::assign(const Fields& u) {
  if (u.rows() != owned_ || u.cols() != components_)
    throw RunError("GhostedFields::assign: the fields are not owned rows x components");
  assign(u.data());
}

void GhostedFields::assign(const double* owned) {
  std::copy(owned, owned + static_cast<std::size_t>(owned_) * components_, local_);
  update();
}

Eigen::VectorXd GhostedFields::product(const SparseMatrix& op, const Eigen::VectorXd& owned) {
  if (components_ != 1 || owned.size() != owned_ || op.cols() < owned_)
    throw RunError("GhostedFields::product: not a one-component field of the owned rows");
  assign(owned.data());
  return op * Eigen::Map<const Eigen::VectorXd>(local_, op.cols());
}

void GhostedFields::update() {
  // The local form shares the vector's storage; it is handed back to PETSc for the exchange.
  petsc_check(VecRestoreArray(local_form_, &local_), "VecRestoreArray");
  petsc_check(VecGhostUpdateBegin(global_, INSERT_VALUES, SCATTER_FORWARD),
              "VecGhostUpdateBegin (halo exchange)");
  petsc_check(VecGhostUpdateEnd(global_, INSERT_VALUES, SCATTER_FORWARD),
              "VecGhostUpdateEnd (halo exchange)");
  petsc_check(VecGetArray(local_form_, &local_), "VecGetArray");
}

}  // namespace meshfree
