#include "core/parallel/node_values.hpp"

#include <petscvec.h>

#include <vector>

#include "core/common/errors.hpp"
#include "core/parallel/petsc_session.hpp"

namespace meshfree {

namespace {

// One scatter from x (the entries `from` of it) to y (the entries `to`, all of y if empty).
void scatter(Vec x, IS from, Vec y, IS to, const char* stage) {
  VecScatter s = nullptr;
  petsc_check(VecScatterCreate(x, from, y, to, &s), stage);
  petsc_check(VecScatterBegin(s, x, y, INSERT_VALUES, SCATTER_FORWARD), stage);
  petsc_check(VecScatterEnd(s, x, y, INSERT_VALUES, SCATTER_FORWARD), stage);
  VecScatterDestroy(&s);
}

}  // namespace

Fields values_at_nodes(const ProcessGroup& group, const DistributedBlock& block,
                       const Fields& owned, std::span<const Index> nodes) {
  const Index m = owned.cols();
  if (owned.rows() != block.owned_count())
    throw RunError("values_at_nodes: " + std::to_string(owned.rows()) +
                   " rows, not this process's " + std::to_string(block.owned_count()));
  Fields out(static_cast<Index>(nodes.size()), m);
  for (Index i : nodes)
    if (i < 0 || i >= block.global_count)
      throw RunError("values_at_nodes: node " + std::to_string(i) + " outside the node set of " +
                     std::to_string(block.global_count));
  if (!block.split) {
    // One process owns every node, row i node i.
    for (std::size_t k = 0; k < nodes.size(); ++k)
      out.row(static_cast<Index>(k)) = owned.row(nodes[k]);
    return out;
  }
  // The owned rows, then the vector in node-set order (a node's m values together).
  Vec mine = nullptr, natural = nullptr, got = nullptr;
  const PetscInt local = static_cast<PetscInt>(owned.size());
  petsc_check(VecCreateMPIWithArray(group.comm, 1, local, PETSC_DECIDE,
                                    const_cast<double*>(owned.data()), &mine),
              "VecCreateMPIWithArray");
  petsc_check(VecCreateMPI(group.comm, PETSC_DECIDE, static_cast<PetscInt>(block.global_count * m),
                           &natural),
              "VecCreateMPI (node-set order)");
  PetscInt first = 0;
  petsc_check(VecGetOwnershipRange(mine, &first, nullptr), "VecGetOwnershipRange");
  std::vector<PetscInt> place(static_cast<std::size_t>(local));
  for (Index r = 0; r < block.owned_count(); ++r)
    for (Index c = 0; c < m; ++c)
      place[static_cast<std::size_t>(r * m + c)] = static_cast<PetscInt>(block.owned[r]) * m + c;
  IS all_mine = nullptr, at_place = nullptr, wanted = nullptr;
  petsc_check(ISCreateStride(group.comm, local, first, 1, &all_mine), "ISCreateStride");
  petsc_check(ISCreateGeneral(group.comm, local, place.data(), PETSC_USE_POINTER, &at_place),
              "ISCreateGeneral");
  scatter(mine, all_mine, natural, at_place, "VecScatter (owned rows to node-set order)");
  // The asked rows, into this process's vector.
  std::vector<PetscInt> want(static_cast<std::size_t>(out.size()));
  for (std::size_t k = 0; k < nodes.size(); ++k)
    for (Index c = 0; c < m; ++c) want[k * m + c] = static_cast<PetscInt>(nodes[k]) * m + c;
  petsc_check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, static_cast<PetscInt>(out.size()),
                                    out.data(), &got),
              "VecCreateSeqWithArray");
  petsc_check(ISCreateGeneral(PETSC_COMM_SELF, static_cast<PetscInt>(want.size()), want.data(),
                              PETSC_USE_POINTER, &wanted),
              "ISCreateGeneral");
  scatter(natural, wanted, got, nullptr, "VecScatter (node-set order to the asked rows)");
  ISDestroy(&wanted);
  ISDestroy(&at_place);
  ISDestroy(&all_mine);
  VecDestroy(&got);
  VecDestroy(&natural);
  VecDestroy(&mine);
  return out;
}

}  // namespace meshfree
