// What a case run on more than one process (issue 15, core/distributed_block) cannot do yet:
// checkpoints (each process holds only its rows; the checkpoint format is one file of all). The refusal is an InputError, raised on every process, so every one exits 2.
#pragma once

#include "output/checkpoint.hpp"

namespace meshfree {

void require_distributable(const CheckpointParams& checkpoint, int processes);

}  // namespace meshfree
