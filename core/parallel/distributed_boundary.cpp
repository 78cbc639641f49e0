#include "core/parallel/distributed_boundary.hpp"

#include <algorithm>
#include <string>

#include "core/common/errors.hpp"

namespace meshfree {

namespace {

// Every process's entries, in process order, on every process.
template <class T>
std::vector<T> gather_all(const ProcessGroup& group, const std::vector<T>& mine,
                          MPI_Datatype type) {
  if (group.size == 1) return mine;
  const std::vector<long> counts = group.gather(static_cast<long>(mine.size()));
  std::vector<int> n(counts.begin(), counts.end()), offsets(counts.size(), 0);
  for (std::size_t p = 1; p < n.size(); ++p) offsets[p] = offsets[p - 1] + n[p - 1];
  std::vector<T> all(static_cast<std::size_t>(offsets.back() + n.back()));
  MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), type, all.data(), n.data(),
                 offsets.data(), type, group.comm);
  return all;
}

}  // namespace

DistributedBoundaryInsertion::DistributedBoundaryInsertion(const ProcessGroup& group,
                                                           const DistributedBlock& block,
                                                           const NodeSet& row_nodes,
                                                           std::span<const SparseMatrix> grad)
    : group_(group), ghosted_(group, block, 1) {
  const Index n = block.owned_count();
  const int dim = row_nodes.dim();
  if (static_cast<int>(grad.size()) < dim)
    throw RunError("DistributedBoundaryInsertion: " + std::to_string(grad.size()) +
                   " gradient operators for " + std::to_string(dim) + " dimensions");
  for (const SparseMatrix& g : grad)
    if (g.rows() != n || g.cols() != block.column_count())
      throw RunError(
          "DistributedBoundaryInsertion: a gradient operator is not owned rows x (owned + ghosts)");
  // The joint system's numbering: every process's Neumann nodes in node-set order.
  std::vector<int> mine;
  for (Index r = 0; r < n; ++r)
    if (row_nodes.tag(r).kind == BoundaryKind::Neumann)
      mine.push_back(static_cast<int>(block.owned[r]));
  std::vector<int> all_neumann = gather_all(group, mine, MPI_INT);
  std::sort(all_neumann.begin(), all_neumann.end());
  const Index total = static_cast<Index>(all_neumann.size());
  auto number = [&](Index node) -> Index {
    const auto it =
        std::lower_bound(all_neumann.begin(), all_neumann.end(), static_cast<int>(node));
    return it != all_neumann.end() && *it == node ? static_cast<Index>(it - all_neumann.begin())
                                                  : -1;
  };
  std::vector<int> entry_index;  // (row, column) pairs of the joint block, this process's rows
  std::vector<double> entry_value;
  std::vector<Eigen::Triplet<double>> coupling;
  std::vector<double> row(static_cast<std::size_t>(block.column_count()), 0.0);
  std::vector<char> marked(row.size(), 0);
  std::vector<int> touched;
  for (Index r = 0; r < n; ++r) {
    const BoundaryTag& tag = row_nodes.tag(r);
    if (tag.kind == BoundaryKind::Dirichlet) {
      dirichlet_.push_back(r);
      dirichlet_value_.push_back(tag.value);
      continue;
    }
    if (tag.kind != BoundaryKind::Neumann) continue;
    if (tag.normal.squaredNorm() < 0.5)
      throw InputError("Neumann node " + std::to_string(block.owned[r]) + " has no outward normal");
    const Index q = static_cast<Index>(neumann_.size());
    neumann_.push_back(r);
    neumann_value_.push_back(tag.value);
    neumann_number_.push_back(number(block.owned[r]));
    // n . grad of this row, summed over the axes in axis order (as the serial rows are).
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
      const Index k = number(column_node(block, c));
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
  coupling_.resize(static_cast<Index>(neumann_.size()), block.column_count());
  coupling_.setFromTriplets(coupling.begin(), coupling.end());
  neumann_rhs_ = Eigen::VectorXd::Zero(total);
  neumann_values_ = Eigen::VectorXd::Zero(total);
  if (total == 0) return;
  const std::vector<int> all_index = gather_all(group, entry_index, MPI_INT);
  const std::vector<double> all_value = gather_all(group, entry_value, MPI_DOUBLE);
  std::vector<Eigen::Triplet<double>> joint;
  joint.reserve(all_value.size());
  for (std::size_t e = 0; e < all_value.size(); ++e)
    joint.emplace_back(all_index[2 * e], all_index[2 * e + 1], all_value[e]);
  Eigen::SparseMatrix<double> b(total, total);
  b.setFromTriplets(joint.begin(), joint.end());
  lu_.compute(b);
  if (lu_.info() != Eigen::Success)
    throw RunError(
        "DistributedBoundaryInsertion: the Neumann rows are singular (no node value reproduces "
        "the prescribed normal derivative)");
}

void DistributedBoundaryInsertion::apply(Fields& f, bool homogeneous) {
  insert(f, nullptr, homogeneous);
}

void DistributedBoundaryInsertion::apply(Fields& f, const Eigen::VectorXd& values) {
  if (values.size() != f.rows())
    throw RunError("DistributedBoundaryInsertion::apply: one value per owned row");
  insert(f, &values, false);
}

void DistributedBoundaryInsertion::insert(Fields& f, const Eigen::VectorXd* values,
                                          bool homogeneous) {
  for (std::size_t k = 0; k < dirichlet_.size(); ++k)
    f(dirichlet_[k], 0) = homogeneous ? 0.0
                          : values    ? (*values)[dirichlet_[k]]
                                      : dirichlet_value_[k];
  if (neumann_rhs_.size() == 0) return;
  ghosted_.assign(f);  // the Dirichlet values above included
  const double* x = ghosted_.data();
  neumann_rhs_.setZero();
  for (Index q = 0; q < coupling_.rows(); ++q) {
    double s = homogeneous ? 0.0 : values ? (*values)[neumann_[q]] : neumann_value_[q];
    for (SparseMatrix::InnerIterator it(coupling_, q); it; ++it) s -= it.value() * x[it.col()];
    neumann_rhs_[neumann_number_[q]] = s;
  }
  if (group_.size > 1)
    MPI_Allreduce(MPI_IN_PLACE, neumann_rhs_.data(), static_cast<int>(neumann_rhs_.size()),
                  MPI_DOUBLE, MPI_SUM, group_.comm);
  neumann_values_ = lu_.solve(neumann_rhs_);
  for (std::size_t q = 0; q < neumann_.size(); ++q)
    f(neumann_[q], 0) = neumann_values_[neumann_number_[q]];
}

}  // namespace meshfree
