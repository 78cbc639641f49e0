// The row exchange of a boundary insertion (core/boundary/boundary_conditions) in a distributed
// run (core/parallel/distributed_block): the columns numbered by node (owned rows, then the
// halo), the Neumann nodes and the joint system's entries gathered from every process, the halo's
// values fetched through a ghosted vector and the joint right-hand sides summed over the
// processes. On one process, or a block without a split, there is nothing to exchange: the
// default RowExchange.
#pragma once

#include "core/boundary/boundary_conditions.hpp"
#include "core/parallel/distributed_block.hpp"

namespace meshfree {

// The exchange of this process's block; group and block must outlive the insertion.
RowExchange block_exchange(const ProcessGroup& group, const DistributedBlock& block);

}  // namespace meshfree
