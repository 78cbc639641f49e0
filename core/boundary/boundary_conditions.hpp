// Direct insertion of boundary conditions (paper, GSPH section; SPEC §3). Dirichlet nodes take
// their value; at Neumann nodes the prescribed normal derivative replaces the estimated one and
// the node values are those that make the normal-gradient rows match it,
// f_i = (g_n - sum_{j != i} w_ij f_j) / w_ii, solved jointly for all Neumann nodes because
// neighbouring Neumann nodes appear in each other's rows. Works with every engine's operators.
#pragma once

#include <Eigen/SparseLU>
#include <cstdint>
#include <functional>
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

// How the rows of a boundary insertion are spread over processes. The default is one process:
// every node a row, no halo, nothing to gather or sum. A distributed run's
// (core/parallel/distributed_boundary) numbers the columns by node, gathers the joint system over
// the processes, fetches the halo's values and sums the right-hand sides.
struct RowExchange {
  std::vector<Index> column_node;  // node-set index of each column; empty: column c is node c
  // Every process's entries, in process order, on every process.
  std::function<std::vector<int>(const std::vector<int>&)> gather_ints;
  std::function<std::vector<double>(const std::vector<double>&)> gather_doubles;
  std::function<void(Eigen::VectorXd&)> sum;  // element-wise over the processes, in place
  // The values the rows read (the rows', then the halo's) of a field given on the rows.
  std::function<const double*(const double* rows)> with_halo;
};

// Dirichlet rows take their value; the Neumann rows' values make n.grad meet the prescribed
// derivative, solved jointly over every Neumann node of the node set (K of them, a side: ~sqrt(N)
// in 2D): the K x K system is gathered and factorised once on every process, and each insertion
// forms its rows' right-hand sides from the rows' and the halo's values, sums them over the
// processes (K numbers) and solves.
class BoundaryInsertion {
 public:
  // One field, possibly a column of a multi-field state (strided).
  using StridedVector = Eigen::Ref<Eigen::VectorXd, 0, Eigen::InnerStride<>>;
  // One process: every node of the set a row, the gradient of ops.
  BoundaryInsertion(const NodeSet& nodes, const Operators& ops);
  // The rows are the first grad[0].rows() nodes of row_nodes (their tags the conditions), grad
  // their d/dx_a, a < dim (rows x columns, the columns as the exchange numbers them). The joint
  // system numbers the Neumann nodes of all processes in node-set order. row_nodes must outlive
  // the insertion (a change of it is refused at apply). Collective when the exchange is a
  // distributed run's.
  BoundaryInsertion(const NodeSet& row_nodes, std::span<const SparseMatrix> grad,
                    RowExchange exchange = {});

  // Boundary values from the node tags. Collective, as every apply.
  void apply(StridedVector f);
  // Boundary values per row (entries at interior rows are ignored): u for Dirichlet rows,
  // du/dn for Neumann rows. For time-dependent boundary data.
  void apply(StridedVector f, const Eigen::Ref<const Eigen::VectorXd>& values);
  // Zero boundary data (the operator with the boundary values eliminated, for a step limit).
  void apply_homogeneous(StridedVector f);

  // Rows with a condition (Dirichlet, Neumann), in row order.
  const std::vector<Index>& dirichlet() const { return dirichlet_; }
  const std::vector<Index>& neumann() const { return neumann_; }
  // n.grad at the Neumann rows (one row per neumann() entry, the columns of grad): the rows a
  // steady solve imposes, rows * f = du/dn.
  const SparseMatrix& neumann_rows() const { return neumann_rows_; }
  // The boundary data from the node tags, per row (u at Dirichlet rows, du/dn at Neumann rows).
  const Eigen::VectorXd& tag_values() const { return tag_values_; }

 private:
  enum class Data { Tags, Given, Zero };
  void insert(StridedVector f, const double* values, Data data);
  const NodeSet& nodes_;
  std::uint64_t version_;
  RowExchange exchange_;
  std::vector<Index> dirichlet_, neumann_;
  std::vector<Index> neumann_number_;  // each Neumann row's number in the joint system
  SparseMatrix neumann_rows_;
  SparseMatrix coupling_;  // Neumann rows x columns, without the joint system's columns
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;  // the joint system
  Eigen::VectorXd tag_values_, rhs_, solved_, rows_copy_;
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
