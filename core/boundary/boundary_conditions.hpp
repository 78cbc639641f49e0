// Direct insertion of boundary conditions (paper, GSPH section; SPEC §3). Dirichlet nodes take
// their value; at Neumann nodes the prescribed normal derivative replaces the estimated one and
// the node values are those that make the normal-gradient rows match it,
// f_i = (g_n - sum_{j != i} w_ij f_j) / w_ii, solved jointly for all Neumann nodes because
// neighbouring Neumann nodes appear in each other's rows. Works with every engine's operators.
#pragma once

#include <Eigen/SparseLU>
#include <span>
#include <vector>

#include "core/operators/operators.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree {

// The row of n.grad at node i (outward normal from its tag) as a sparse matrix over all nodes,
// one row per listed node.
SparseMatrix normal_derivative_rows(const NodeSet& nodes, const Operators& ops,
                                    const std::vector<Index>& rows);
// The same from the gradient matrices d/dx_a, a < dim, with their columns (e.g. a distributed
// run's owned rows, core/parallel/distributed_block).
SparseMatrix normal_derivative_rows(const NodeSet& nodes, std::span<const SparseMatrix> grad,
                                    const std::vector<Index>& rows);

class BoundaryInsertion {
 public:
  // One field, possibly a column of a multi-field state (strided).
  using StridedVector = Eigen::Ref<Eigen::VectorXd, 0, Eigen::InnerStride<>>;
  BoundaryInsertion(const NodeSet& nodes, const Operators& ops);

  // Boundary values from the node tags.
  void apply(StridedVector f);
  // Boundary values per node (entries at interior nodes are ignored): u for Dirichlet nodes,
  // du/dn for Neumann nodes. For time-dependent boundary data.
  void apply(StridedVector f, const Eigen::Ref<const Eigen::VectorXd>& values);

  const std::vector<Index>& dirichlet() const { return dirichlet_; }
  const std::vector<Index>& neumann() const { return neumann_; }
  // n.grad at the Neumann nodes (one row per neumann() entry, all columns): the rows a steady
  // solve imposes, rows * f = du/dn.
  const SparseMatrix& neumann_rows() const { return neumann_rows_; }
  // The boundary data from the node tags (u at Dirichlet nodes, du/dn at Neumann nodes).
  const Eigen::VectorXd& tag_values() const { return tag_values_; }

 private:
  const NodeSet& nodes_;
  std::uint64_t version_;
  std::vector<Index> dirichlet_, neumann_;
  SparseMatrix neumann_rows_;
  SparseMatrix coupling_;  // Neumann rows restricted to the non-Neumann columns
  Eigen::SparseLU<Eigen::SparseMatrix<double>> neumann_lu_;  // Neumann rows, Neumann columns
  Eigen::VectorXd tag_values_, rhs_, fn_;
};

// The gradient operators (Dx, Dy, Dz) for the Neumann rows. With decoupled, each Neumann node's
// stencil leaves out the other Neumann nodes, so that the Neumann block of the insertion is
// diagonal. On scattered nodes beside a Neumann side the joint block can have a near-null mode
// along the side: on the spacing-function layout (adapt/spacing_layout, 21^2 density) the RBF-FD
// heat operator had one eigenvalue at +426/dx^2 with joint rows and none in the right half plane
// with decoupled ones (tests/core/boundary/test_boundary_conditions.cpp). Tensor grids keep the
// joint rows.
Operators neumann_gradient_operators(const NodeSet& nodes, WeightEngine& engine, bool decoupled);
// The decoupling above, on stencils of `nodes` (any numbering): Neumann rows lose the other
// Neumann nodes.
void decouple_neumann_members(const NodeSet& nodes, Stencils& stencils);

// For implicit solves: a copy of op whose boundary rows are replaced by the identity (Dirichlet)
// or by n.grad (Neumann); pair it with boundary_rhs.
SparseMatrix with_boundary_rows(const SparseMatrix& op, const NodeSet& nodes, const Operators& ops);
// The same with the gradient given as d/dx_a, a < dim (e.g. from owned_row_operators).
SparseMatrix with_boundary_rows(const SparseMatrix& op, const NodeSet& nodes,
                                std::span<const SparseMatrix> grad);
// rhs with its boundary entries replaced by the tag values.
Eigen::VectorXd boundary_rhs(const Eigen::Ref<const Eigen::VectorXd>& rhs, const NodeSet& nodes);

}  // namespace meshfree
