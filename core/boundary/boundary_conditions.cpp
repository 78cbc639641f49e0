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

namespace {

std::vector<SparseMatrix> gradient_copy(const NodeSet& nodes, const Operators& ops) {
  std::vector<SparseMatrix> g;
  for (int a = 0; a < nodes.dim(); ++a) g.push_back(ops.get(first_derivative(a)));
  return g;
}

}  // namespace

BoundaryInsertion::BoundaryInsertion(const NodeSet& nodes, const Operators& ops)
    : BoundaryInsertion(nodes, gradient_copy(nodes, ops)) {}

BoundaryInsertion::BoundaryInsertion(const NodeSet& row_nodes, std::span<const SparseMatrix> grad,
                                     RowExchange exchange)
    : nodes_(row_nodes), version_(row_nodes.version()), exchange_(std::move(exchange)) {
  const int dim = row_nodes.dim();
  if (static_cast<int>(grad.size()) < dim)
    throw RunError("BoundaryInsertion: " + std::to_string(grad.size()) +
                   " gradient operators for " + std::to_string(dim) + " dimensions");
  const Index n = grad[0].rows(), columns = grad[0].cols();
  for (int a = 0; a < dim; ++a)
    if (grad[a].rows() != n || grad[a].cols() != columns || n > row_nodes.size())
      throw RunError("BoundaryInsertion: the gradient operators are not the rows x columns");
  const std::vector<Index>& col_node = exchange_.column_node;
  if (!col_node.empty() && static_cast<Index>(col_node.size()) != columns)
    throw RunError("BoundaryInsertion: the exchange numbers another column count");
  auto node_of = [&](Index c) { return col_node.empty() ? c : col_node[c]; };
  // The joint system's numbering: every process's Neumann nodes in node-set order.
  std::vector<int> mine;
  for (Index r = 0; r < n; ++r)
    if (row_nodes.tag(r).kind == BoundaryKind::Neumann) mine.push_back(int(node_of(r)));
  std::vector<int> all = exchange_.gather_ints ? exchange_.gather_ints(mine) : mine;
  std::sort(all.begin(), all.end());
  const Index total = static_cast<Index>(all.size());
  auto number = [&](Index node) -> Index {
    const auto it = std::lower_bound(all.begin(), all.end(), static_cast<int>(node));
    return it != all.end() && *it == node ? static_cast<Index>(it - all.begin()) : -1;
  };
  tag_values_ = Eigen::VectorXd::Zero(n);
  std::vector<int> entry_index;  // (row, column) pairs of the joint system, this process's rows
  std::vector<double> entry_value;
  std::vector<Eigen::Triplet<double>> coupling, rows;
  std::vector<double> row(static_cast<std::size_t>(columns), 0.0);
  std::vector<char> marked(row.size(), 0);
  std::vector<int> touched;
  for (Index r = 0; r < n; ++r) {
    const BoundaryTag& tag = row_nodes.tag(r);
    tag_values_[r] = tag.value;
    if (tag.kind == BoundaryKind::Dirichlet) dirichlet_.push_back(r);
    if (tag.kind != BoundaryKind::Neumann) continue;
    if (tag.normal.squaredNorm() < 0.5)
      throw InputError("Neumann node " + std::to_string(node_of(r)) + " has no outward normal");
    const Index q = static_cast<Index>(neumann_.size());
    neumann_.push_back(r);
    neumann_number_.push_back(number(node_of(r)));
    // n . grad of this row, summed over the axes in axis order.
    for (int a = 0; a < dim; ++a) {
      if (tag.normal[a] == 0.0) continue;
      for (SparseMatrix::InnerIterator it(grad[a], r); it; ++it) {
        if (!marked[it.col()]) {
          marked[it.col()] = 1;
          touched.push_back(static_cast<int>(it.col()));
        }
        row[it.col()] += tag.normal[a] * it.value();
      }
    }
    std::sort(touched.begin(), touched.end());
    for (int c : touched) {
      rows.emplace_back(q, c, row[c]);
      const Index k = number(node_of(c));
      if (k >= 0) {
        entry_index.push_back(static_cast<int>(neumann_number_.back()));
        entry_index.push_back(static_cast<int>(k));
        entry_value.push_back(row[c]);
      } else {
        coupling.emplace_back(q, c, row[c]);
      }
      row[c] = 0.0;
      marked[c] = 0;
    }
    touched.clear();
  }
  const Index m = static_cast<Index>(neumann_.size());
  coupling_.resize(m, columns);
  coupling_.setFromTriplets(coupling.begin(), coupling.end());
  neumann_rows_.resize(m, columns);
  neumann_rows_.setFromTriplets(rows.begin(), rows.end());
  rhs_ = Eigen::VectorXd::Zero(total);
  solved_ = Eigen::VectorXd::Zero(total);
  if (total == 0) return;
  const std::vector<int> all_index =
      exchange_.gather_ints ? exchange_.gather_ints(entry_index) : entry_index;
  const std::vector<double> all_value =
      exchange_.gather_doubles ? exchange_.gather_doubles(entry_value) : entry_value;
  std::vector<Eigen::Triplet<double>> joint;
  joint.reserve(all_value.size());
  for (std::size_t e = 0; e < all_value.size(); ++e)
    joint.emplace_back(all_index[2 * e], all_index[2 * e + 1], all_value[e]);
  Eigen::SparseMatrix<double> b(total, total);
  b.setFromTriplets(joint.begin(), joint.end());
  lu_.compute(b);
  if (lu_.info() != Eigen::Success)
    throw RunError(
        "BoundaryInsertion: the Neumann rows are singular (no node value reproduces the "
        "prescribed normal derivative)");
}

void BoundaryInsertion::apply(StridedVector f) { insert(f, nullptr, Data::Tags); }

void BoundaryInsertion::apply(StridedVector f, const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (values.size() != f.size()) throw RunError("BoundaryInsertion::apply: one value per row");
  insert(f, values.data(), Data::Given);
}

void BoundaryInsertion::apply_homogeneous(StridedVector f) { insert(f, nullptr, Data::Zero); }

void BoundaryInsertion::insert(StridedVector f, const double* values, Data data) {
  if (nodes_.version() != version_)
    throw RunError("BoundaryInsertion: the node set changed; rebuild the boundary insertion");
  if (f.size() != tag_values_.size())
    throw RunError("BoundaryInsertion::apply: " + std::to_string(f.size()) + " values for " +
                   std::to_string(tag_values_.size()) + " rows");
  auto value = [&](Index r) {
    return data == Data::Zero ? 0.0 : data == Data::Given ? values[r] : tag_values_[r];
  };
  for (Index r : dirichlet_) f[r] = value(r);
  if (rhs_.size() == 0) return;
  // The values the rows read, the Dirichlet values above included.
  const double* x = f.data();
  Index stride = f.innerStride();
  if (exchange_.with_halo) {
    if (stride != 1) {
      rows_copy_ = f;
      x = rows_copy_.data();
    }
    x = exchange_.with_halo(x);
    stride = 1;
  }
  rhs_.setZero();
  for (Index q = 0; q < coupling_.rows(); ++q) {
    double s = value(neumann_[q]);
    for (SparseMatrix::InnerIterator it(coupling_, q); it; ++it)
      s -= it.value() * x[it.col() * stride];
    rhs_[neumann_number_[q]] = s;
  }
  if (exchange_.sum) exchange_.sum(rhs_);
  solved_ = lu_.solve(rhs_);
  for (std::size_t q = 0; q < neumann_.size(); ++q) f[neumann_[q]] = solved_[neumann_number_[q]];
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
