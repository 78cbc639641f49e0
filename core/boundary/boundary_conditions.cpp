#include "core/boundary/boundary_conditions.hpp"

#include <algorithm>

#include "core/common/errors.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree {

void decouple_neumann_members(const NodeSet& nodes, Stencils& stencils) {
  if (stencils.size() != nodes.size())
    throw RunError("decouple_neumann_members: stencils of another node set");
  std::size_t kept = 0;
  int from = stencils.offsets[0];
  for (Index i = 0; i < nodes.size(); ++i) {
    const bool neumann = nodes.tag(i).kind == BoundaryKind::Neumann;
    const int to = stencils.offsets[i + 1];
    for (int k = from; k < to; ++k) {
      const Index j = stencils.indices[k];
      if (!neumann || j == i || nodes.tag(j).kind != BoundaryKind::Neumann)
        stencils.indices[kept++] = j;
    }
    from = to;
    stencils.offsets[i + 1] = static_cast<int>(kept);
  }
  stencils.indices.resize(kept);
}

Operators neumann_gradient_operators(const NodeSet& nodes, WeightEngine& engine, bool decoupled) {
  std::vector<Op> grad;
  for (int a = 0; a < nodes.dim(); ++a) grad.push_back(first_derivative(a));
  if (!decoupled) return build_operators(nodes, engine, grad);
  const NeighbourSearch search(nodes);
  Stencils kept = build_stencils(nodes, search, engine);
  decouple_neumann_members(nodes, kept);
  return assemble_operators(nodes, kept, engine, grad);
}

namespace {

// The gradient matrices d/dx_a, a < dim, of an Operators object.
std::vector<const SparseMatrix*> gradient_of(const NodeSet& nodes, const Operators& ops) {
  std::vector<const SparseMatrix*> g;
  for (int a = 0; a < nodes.dim(); ++a) g.push_back(&ops.get(first_derivative(a)));
  return g;
}

std::vector<const SparseMatrix*> gradient_of(const NodeSet& nodes,
                                             std::span<const SparseMatrix> grad) {
  if (static_cast<int>(grad.size()) < nodes.dim())
    throw RunError("boundary rows: " + std::to_string(grad.size()) + " gradient operators for " +
                   std::to_string(nodes.dim()) + " dimensions");
  std::vector<const SparseMatrix*> g;
  for (int a = 0; a < nodes.dim(); ++a) g.push_back(&grad[a]);
  return g;
}

SparseMatrix normal_rows(const NodeSet& nodes, const std::vector<const SparseMatrix*>& grad,
                         const std::vector<Index>& rows) {
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Index i = rows[r];
    const Eigen::Vector3d& nrm = nodes.tag(i).normal;
    for (int a = 0; a < nodes.dim(); ++a) {
      if (nrm[a] == 0.0) continue;
      for (SparseMatrix::InnerIterator it(*grad[a], i); it; ++it)
        t.emplace_back(static_cast<int>(r), it.col(), nrm[a] * it.value());
    }
  }
  SparseMatrix m(static_cast<Index>(rows.size()), grad[0]->cols());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

}  // namespace

SparseMatrix normal_derivative_rows(const NodeSet& nodes, const Operators& ops,
                                    const std::vector<Index>& rows) {
  return normal_rows(nodes, gradient_of(nodes, ops), rows);
}

SparseMatrix normal_derivative_rows(const NodeSet& nodes, std::span<const SparseMatrix> grad,
                                    const std::vector<Index>& rows) {
  return normal_rows(nodes, gradient_of(nodes, grad), rows);
}

BoundaryInsertion::BoundaryInsertion(const NodeSet& nodes, const Operators& ops)
    : nodes_(nodes),
      version_(nodes.version()),
      dirichlet_(nodes.nodes_of_kind(BoundaryKind::Dirichlet)),
      neumann_(nodes.nodes_of_kind(BoundaryKind::Neumann)),
      tag_values_(Eigen::VectorXd::Zero(nodes.size())) {
  for (Index i = 0; i < nodes.size(); ++i) tag_values_[i] = nodes.tag(i).value;
  if (neumann_.empty()) return;
  for (Index i : neumann_)
    if (nodes.tag(i).normal.squaredNorm() < 0.5)
      throw InputError("Neumann node " + std::to_string(i) + " has no outward normal");
  neumann_rows_ = normal_derivative_rows(nodes, ops, neumann_);
  const SparseMatrix& rows = neumann_rows_;
  std::vector<Index> col_of(nodes.size(), -1);
  for (std::size_t k = 0; k < neumann_.size(); ++k) col_of[neumann_[k]] = static_cast<Index>(k);
  std::vector<Eigen::Triplet<double>> nn, rest;
  for (Index r = 0; r < rows.rows(); ++r)
    for (SparseMatrix::InnerIterator it(rows, r); it; ++it) {
      if (col_of[it.col()] >= 0)
        nn.emplace_back(r, col_of[it.col()], it.value());
      else
        rest.emplace_back(r, it.col(), it.value());
    }
  Eigen::SparseMatrix<double> b(rows.rows(), rows.rows());
  b.setFromTriplets(nn.begin(), nn.end());
  coupling_.resize(rows.rows(), nodes.size());
  coupling_.setFromTriplets(rest.begin(), rest.end());
  neumann_lu_.compute(b);
  if (neumann_lu_.info() != Eigen::Success)
    throw RunError(
        "BoundaryInsertion: the Neumann rows are singular (no node value reproduces "
        "the prescribed normal derivative)");
  rhs_.resize(rows.rows());
  fn_.resize(rows.rows());
}

void BoundaryInsertion::apply(StridedVector f) { apply(f, tag_values_); }

void BoundaryInsertion::apply(StridedVector f, const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (nodes_.version() != version_)
    throw RunError("BoundaryInsertion: the node set changed; rebuild the boundary insertion");
  for (Index i : dirichlet_) f[i] = values[i];
  if (neumann_.empty()) return;
  for (std::size_t k = 0; k < neumann_.size(); ++k) rhs_[k] = values[neumann_[k]];
  rhs_.noalias() -= coupling_ * f;
  fn_ = neumann_lu_.solve(rhs_);
  for (std::size_t k = 0; k < neumann_.size(); ++k) f[neumann_[k]] = fn_[k];
}

namespace {

SparseMatrix boundary_rows_of(const SparseMatrix& op, const NodeSet& nodes,
                              const std::vector<const SparseMatrix*>& grad) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(op.nonZeros());
  // The rows of op only (a distributed run's local node set also holds its halo's nodes).
  std::vector<Index> neumann = nodes.nodes_of_kind(BoundaryKind::Neumann);
  neumann.erase(
      std::remove_if(neumann.begin(), neumann.end(), [&](Index i) { return i >= op.rows(); }),
      neumann.end());
  const SparseMatrix nrows = normal_rows(nodes, grad, neumann);
  std::vector<Index> neumann_row(nodes.size(), -1);
  for (std::size_t k = 0; k < neumann.size(); ++k) neumann_row[neumann[k]] = static_cast<Index>(k);
  for (Index i = 0; i < op.rows(); ++i) {
    switch (nodes.tag(i).kind) {
      case BoundaryKind::Interior:
        for (SparseMatrix::InnerIterator it(op, i); it; ++it)
          t.emplace_back(i, it.col(), it.value());
        break;
      case BoundaryKind::Dirichlet:
        t.emplace_back(i, i, 1.0);
        break;
      case BoundaryKind::Neumann:
        for (SparseMatrix::InnerIterator it(nrows, neumann_row[i]); it; ++it)
          t.emplace_back(i, it.col(), it.value());
        break;
    }
  }
  SparseMatrix m(op.rows(), op.cols());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

}  // namespace

SparseMatrix with_boundary_rows(const SparseMatrix& op, const NodeSet& nodes,
                                const Operators& ops) {
  return boundary_rows_of(op, nodes, gradient_of(nodes, ops));
}

SparseMatrix with_boundary_rows(const SparseMatrix& op, const NodeSet& nodes,
                                std::span<const SparseMatrix> grad) {
  return boundary_rows_of(op, nodes, gradient_of(nodes, grad));
}

Eigen::VectorXd boundary_rhs(const Eigen::Ref<const Eigen::VectorXd>& rhs, const NodeSet& nodes) {
  Eigen::VectorXd out = rhs;
  for (Index i = 0; i < nodes.size(); ++i)
    if (nodes.is_boundary(i)) out[i] = nodes.tag(i).value;
  return out;
}

}  // namespace meshfree
