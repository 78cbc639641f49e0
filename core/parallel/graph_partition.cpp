#include "core/parallel/graph_partition.hpp"

#include <petscis.h>
#include <petscmat.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/parallel/petsc_session.hpp"

namespace meshfree {

namespace {

// Destroys a PETSc object at scope exit (an exception between create and destroy leaks nothing).
template <class T, PetscErrorCode (*Destroy)(T*)>
struct Owned {
  T obj = nullptr;
  ~Owned() {
    if (obj) Destroy(&obj);
  }
};

const char* default_partitioner() {
#if defined(PETSC_HAVE_PTSCOTCH)
  return MATPARTITIONINGPTSCOTCH;
#elif defined(PETSC_HAVE_PARMETIS)
  return MATPARTITIONINGPARMETIS;
#else
  return MATPARTITIONINGCURRENT;
#endif
}

// The MatPartitioning types of this PETSc build, for the message about a bad one.
std::string available_partitioners() {
  std::string list = "current, average, square or hierarch";
#if defined(PETSC_HAVE_PTSCOTCH)
  list = "ptscotch, " + list;
#endif
#if defined(PETSC_HAVE_PARMETIS)
  list = "parmetis, " + list;
#endif
  return list;
}

// The symmetric adjacency of this process's rows (no diagonal), as PETSc's MPIAdj wants it:
// the pattern of the stencils plus its transpose, summed by PETSc.
Mat symmetric_adjacency(MPI_Comm comm, const NodePartition& initial, const Stencils& rows,
                        int rank) {
  const PetscInt n = static_cast<PetscInt>(initial.order.size());
  const PetscInt begin = initial.offsets[rank], end = initial.offsets[rank + 1];
  const PetscInt m = end - begin;
  if (rows.size() != m)
    throw RunError("refine_partition: the stencils are not this process's rows");
  std::vector<PetscInt> d_nnz(static_cast<std::size_t>(m), 0),
      o_nnz(static_cast<std::size_t>(m), 0);
  for (PetscInt r = 0; r < m; ++r)
    for (Index j : rows.of(r)) {
      const PetscInt c = initial.new_index[j];
      (c >= begin && c < end ? d_nnz : o_nnz)[r]++;
    }
  Owned<Mat, MatDestroy> a, at;
  petsc_check(MatCreateAIJ(comm, m, m, n, n, 0, d_nnz.data(), 0, o_nnz.data(), &a.obj),
              "the stencil graph");
  std::vector<PetscInt> cols;
  std::vector<PetscScalar> ones;
  for (PetscInt r = 0; r < m; ++r) {
    cols.clear();
    for (Index j : rows.of(r)) cols.push_back(initial.new_index[j]);
    ones.assign(cols.size(), 1.0);
    const PetscInt row = begin + r;
    petsc_check(MatSetValues(a.obj, 1, &row, static_cast<PetscInt>(cols.size()), cols.data(),
                             ones.data(), INSERT_VALUES),
                "the stencil graph");
  }
  petsc_check(MatAssemblyBegin(a.obj, MAT_FINAL_ASSEMBLY), "the stencil graph");
  petsc_check(MatAssemblyEnd(a.obj, MAT_FINAL_ASSEMBLY), "the stencil graph");
  petsc_check(MatTranspose(a.obj, MAT_INITIAL_MATRIX, &at.obj), "the stencil graph's transpose");
  petsc_check(MatAXPY(a.obj, 1.0, at.obj, DIFFERENT_NONZERO_PATTERN),
              "the symmetric stencil graph");
  // MPIAdj takes ownership of PetscMalloc'ed arrays.
  PetscInt* ia = nullptr;
  PetscInt* ja = nullptr;
  std::vector<PetscInt> adj_offsets(1, 0), adj_cols;
  for (PetscInt row = begin; row < end; ++row) {
    PetscInt nc = 0;
    const PetscInt* c = nullptr;
    petsc_check(MatGetRow(a.obj, row, &nc, &c, nullptr), "the symmetric stencil graph");
    for (PetscInt k = 0; k < nc; ++k)
      if (c[k] != row) adj_cols.push_back(c[k]);
    petsc_check(MatRestoreRow(a.obj, row, &nc, &c, nullptr), "the symmetric stencil graph");
    adj_offsets.push_back(static_cast<PetscInt>(adj_cols.size()));
  }
  petsc_check(PetscMalloc1(adj_offsets.size(), &ia), "the adjacency");
  petsc_check(PetscMalloc1(std::max<std::size_t>(1, adj_cols.size()), &ja), "the adjacency");
  std::copy(adj_offsets.begin(), adj_offsets.end(), ia);
  std::copy(adj_cols.begin(), adj_cols.end(), ja);
  Mat adj = nullptr;
  petsc_check(MatCreateMPIAdj(comm, m, n, ia, ja, nullptr, &adj), "the adjacency");
  return adj;
}

}  // namespace

GraphPartition refine_partition(MPI_Comm comm, const NodePartition& initial, const Stencils& rows,
                                int parts) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  if (initial.parts() != size)
    throw RunError("refine_partition: the initial split is not one part a process");
  const Index n = static_cast<Index>(initial.order.size());
  require_part_count(parts, n);
  GraphPartition out;
  if (parts == 1) {
    out.partition = partition_nodes_in_order(initial.order, 1);
    out.partitioner = "none";
    return out;
  }
  Owned<Mat, MatDestroy> adj;
  adj.obj = symmetric_adjacency(comm, initial, rows, rank);
  Owned<MatPartitioning, MatPartitioningDestroy> mp;
  Owned<IS, ISDestroy> part, all;
  petsc_check(MatPartitioningCreate(comm, &mp.obj), "MatPartitioningCreate");
  petsc_check(MatPartitioningSetAdjacency(mp.obj, adj.obj), "MatPartitioningSetAdjacency");
  petsc_check(MatPartitioningSetNParts(mp.obj, parts), "MatPartitioningSetNParts");
  petsc_check(MatPartitioningSetType(mp.obj, default_partitioner()), "MatPartitioningSetType");
  // A partitioner this PETSc does not have is a bad input (the same on every process).
  char wanted[64] = "";
  PetscBool set = PETSC_FALSE;
  petsc_check(PetscOptionsGetString(nullptr, nullptr, "-mat_partitioning_type", wanted,
                                    sizeof wanted, &set),
              "PetscOptionsGetString");
  if (set && MatPartitioningSetType(mp.obj, wanted) != 0)
    throw InputError(std::string("invalid parameter -mat_partitioning_type = ") + wanted +
                     ": must be " + available_partitioners());
  petsc_check(MatPartitioningSetFromOptions(mp.obj), "MatPartitioningSetFromOptions");
  MatPartitioningType type = nullptr;
  petsc_check(MatPartitioningGetType(mp.obj, &type), "MatPartitioningGetType");
  out.partitioner = type;
  petsc_check(MatPartitioningApply(mp.obj, &part.obj), "MatPartitioningApply");
  petsc_check(ISAllGather(part.obj, &all.obj), "ISAllGather");
  const PetscInt* target = nullptr;
  PetscInt len = 0;
  petsc_check(ISGetLocalSize(all.obj, &len), "ISGetLocalSize");
  if (len != n)
    throw RunError("refine_partition: the partitioner gave " + std::to_string(len) + " of " +
                   std::to_string(n) + " nodes");
  petsc_check(ISGetIndices(all.obj, &target), "ISGetIndices");
  // Part by part, each in Morton order (a stable sort of the Morton sequence by target part).
  std::vector<Index> morton(static_cast<std::size_t>(n));
  std::iota(morton.begin(), morton.end(), Index{0});
  std::vector<Index> count(static_cast<std::size_t>(parts), 0);
  bool valid = true;
  for (Index k = 0; k < n; ++k) {
    if (target[k] < 0 || target[k] >= parts)
      valid = false;
    else
      ++count[target[k]];
  }
  if (valid)
    std::stable_sort(morton.begin(), morton.end(),
                     [&](Index a, Index b) { return target[a] < target[b]; });
  ISRestoreIndices(all.obj, &target);
  valid = valid && std::all_of(count.begin(), count.end(), [](Index c) { return c > 0; });
  if (!valid) {
    // An empty part owns nothing to compute: keep the Morton split (the same on every process,
    // since every process holds the gathered targets).
    out.partition = partition_nodes_in_order(initial.order, parts);
    out.partitioner = "morton";
    return out;
  }
  NodePartition& p = out.partition;
  p.order.resize(static_cast<std::size_t>(n));
  for (Index k = 0; k < n; ++k) p.order[k] = initial.order[morton[k]];
  p.new_index.resize(static_cast<std::size_t>(n));
  for (Index k = 0; k < n; ++k) p.new_index[p.order[k]] = k;
  p.offsets.assign(1, 0);
  for (int q = 0; q < parts; ++q) p.offsets.push_back(p.offsets.back() + count[q]);
  return out;
}

Stencils nearest_members(const NodeSet& nodes, const Stencils& stencils,
                         std::span<const Index> rows) {
  if (static_cast<Index>(rows.size()) != stencils.size())
    throw RunError("nearest_members: one row a stencil");
  std::size_t keep = 1;
  for (int a = 0; a < nodes.dim(); ++a) keep *= 3;
  Stencils out;
  out.offsets.assign(1, 0);
  std::vector<std::pair<double, Index>> by_distance;
  for (Index r = 0; r < stencils.size(); ++r) {
    by_distance.clear();
    for (Index j : stencils.of(r))
      by_distance.emplace_back((nodes.point(j) - nodes.point(rows[r])).squaredNorm(), j);
    const std::size_t k = std::min(keep, by_distance.size());
    std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(k),
                      by_distance.end());
    const std::size_t from = out.indices.size();
    for (std::size_t m = 0; m < k; ++m) out.indices.push_back(by_distance[m].second);
    std::sort(out.indices.begin() + static_cast<std::ptrdiff_t>(from), out.indices.end());
    out.offsets.push_back(static_cast<int>(out.indices.size()));
  }
  return out;
}

long cut_entries(const NodePartition& partition, const Stencils& stencils) {
  long cut = 0;
  for (Index i = 0; i < stencils.size(); ++i) {
    const int oi = partition.owner(partition.new_index[i]);
    for (Index j : stencils.of(i))
      if (partition.owner(partition.new_index[j]) != oi) ++cut;
  }
  return cut;
}

}  // namespace meshfree
