#include "core/parallel/distributed_boundary.hpp"

#include <memory>

#include "core/parallel/ghosted_fields.hpp"

namespace meshfree {

namespace {

// Every process's entries, in process order, on every process.
template <class T>
std::vector<T> gather_all(const ProcessGroup& group, const std::vector<T>& mine,
                          MPI_Datatype type) {
  const std::vector<long> counts = group.gather(static_cast<long>(mine.size()));
  std::vector<int> n(counts.begin(), counts.end()), offsets(counts.size(), 0);
  for (std::size_t p = 1; p < n.size(); ++p) offsets[p] = offsets[p - 1] + n[p - 1];
  std::vector<T> all(static_cast<std::size_t>(offsets.back() + n.back()));
  MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), type, all.data(), n.data(),
                 offsets.data(), type, group.comm);
  return all;
}

}  // namespace

RowExchange block_exchange(const ProcessGroup& group, const DistributedBlock& block) {
  RowExchange e;
  if (!block.split || group.size == 1) return e;
  e.column_node.resize(static_cast<std::size_t>(block.column_count()));
  for (Index c = 0; c < block.column_count(); ++c) e.column_node[c] = column_node(block, c);
  e.gather_ints = [&group](const std::vector<int>& mine) {
    return gather_all(group, mine, MPI_INT);
  };
  e.gather_doubles = [&group](const std::vector<double>& mine) {
    return gather_all(group, mine, MPI_DOUBLE);
  };
  e.sum = [&group](Eigen::VectorXd& v) {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM,
                  group.comm);
  };
  auto ghosted = std::make_shared<GhostedFields>(group, block, 1);
  e.with_halo = [ghosted](const double* rows) {
    ghosted->assign(rows);
    return static_cast<const double*>(ghosted->data());
  };
  return e;
}

}  // namespace meshfree
