// Direct boundary insertion (core/boundary/boundary_conditions, SPEC §3) on a process's owned rows
// in a distributed run (core/parallel/distributed_block): Dirichlet rows take their value; the
// Neumann nodes' values make the normal-gradient rows meet the prescribed derivative, solved
// jointly over all Neumann nodes of the node set as in the serial insertion. The joint system
// couples Neumann nodes across processes, so its matrix (Neumann rows x Neumann columns, K x K with
// K the Neumann nodes of the whole set: a side, ~sqrt(N) in 2D) is gathered and factorised on every
// process; each insertion computes its owned rows' right-hand sides from the owned and ghost
// values, sums them over the processes (one reduction of K numbers) and solves. On one process
// it is the serial insertion.
#pragma once

#include <Eigen/SparseLU>
#include <span>
#include <vector>

#include "core/operators/fields.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/parallel/ghosted_fields.hpp"

namespace meshfree {

class DistributedBoundaryInsertion {
 public:
  // row_nodes: the set whose first block.owned_count() nodes are the owned rows, their tags
  // the conditions (block.local, or the node set on one process); grad: the owned rows of
  // d/dx_a, a < dim (owned x (owned + ghosts)). The joint system numbers the Neumann nodes of
  // all processes in node-set order.
  DistributedBoundaryInsertion(const ProcessGroup& group, const DistributedBlock& block,
                               const NodeSet& row_nodes, std::span<const SparseMatrix> grad);

  // Boundary values of the one-column field f (owned rows) from the node tags; homogeneous:
  // zero data (for the step limit of the operator with the boundary values eliminated).
  // Collective: every process calls it at once.
  void apply(Fields& f, bool homogeneous = false);
  // The same with the data given per owned row (read at the Dirichlet and Neumann rows).
  void apply(Fields& f, const Eigen::VectorXd& values);

  // Owned rows with a boundary condition (Dirichlet, then Neumann).
  const std::vector<Index>& dirichlet() const { return dirichlet_; }
  const std::vector<Index>& neumann() const { return neumann_; }

 private:
  const ProcessGroup& group_;
  std::vector<Index> dirichlet_, neumann_;  // owned rows
  std::vector<double> dirichlet_value_, neumann_value_;
  std::vector<Index> neumann_number_;  // the owned Neumann rows' numbers in the joint system
  SparseMatrix coupling_;              // owned Neumann rows x (owned + ghosts), no Neumann columns
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;
  Eigen::VectorXd neumann_rhs_, neumann_values_;
  GhostedFields ghosted_;
  // values: per owned row, or null for the tags' (zero when homogeneous).
  void insert(Fields& f, const Eigen::VectorXd* values, bool homogeneous);
};

}  // namespace meshfree
