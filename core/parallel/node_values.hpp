// Values at any nodes of a distributed node set: each process owns its block's rows
// of the fields (core/parallel/distributed_block) and asks for the rows of any node-set indices,
// which come from the processes that own them by two PETSc VecScatters: into a vector in node-set
// order split evenly over the processes, then out to the asking process. No process holds more
// than its own rows, its even share and the rows it asked for. Used where a process needs values
// beyond its halo: grid sequencing moving a coarser level's state (problems/common/steady_solver).
#pragma once

#include <span>

#include "core/operators/fields.hpp"
#include "core/parallel/distributed_block.hpp"

namespace meshfree {

// Rows `nodes` (node-set indices, any order, repeats allowed) of the fields whose owned rows
// (block.owned's nodes, in that order) each process gives. Collective; on one process the
// rows of `owned` itself.
Fields values_at_nodes(const ProcessGroup& group, const DistributedBlock& block,
                       const Fields& owned, std::span<const Index> nodes);

}  // namespace meshfree
