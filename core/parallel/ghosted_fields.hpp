// GhostedFields: m interleaved fields on a process's owned nodes plus its ghosts (the halo of
// core/parallel/distributed_block), held in a PETSc ghosted vector (VecCreateGhostBlock) so that
// update() fetches the ghosts' values from the processes that own them: the halo exchange of
// a distributed product is PETSc's. Layout: owned rows first, then the ghosts, m values a row.
// On one process there are no ghosts and update() does nothing.
#pragma once

#include <petscvec.h>

#include "core/operators/fields.hpp"
#include "core/operators/operators.hpp"
#include "core/parallel/distributed_block.hpp"

namespace meshfree {

class GhostedFields {
 public:
  GhostedFields(const ProcessGroup& group, const DistributedBlock& block, int components);
  ~GhostedFields();
  GhostedFields(const GhostedFields&) = delete;
  GhostedFields& operator=(const GhostedFields&) = delete;

  // The local form: (owned + ghosts) x components values, row-major (valid until update()).
  double* data() { return local_; }
  const double* data() const { return local_; }
  // Copies the owned rows from u (owned x components) and fetches the ghosts.
  void assign(const Fields& u);
  // The same from owned x components values, row-major.
  void assign(const double* owned);
  void update();
  // op (owned rows x (owned + ghosts)) times the one-component field whose owned rows are given:
  // assigns them, fetches the ghosts and multiplies.
  Eigen::VectorXd product(const SparseMatrix& op, const Eigen::VectorXd& owned);

 private:
  Vec global_ = nullptr, local_form_ = nullptr;
  double* local_ = nullptr;
  Index owned_ = 0;
  int components_ = 1;
};

}  // namespace meshfree
