#include "problems/distributed_limits.hpp"

#include <string>

#include "core/errors.hpp"

namespace meshfree {

void require_distributable(const CheckpointParams& checkpoint, int processes) {
  if (processes <= 1) return;
  const std::string on = " on " + std::to_string(processes) + " processes";
  if (checkpoint.interval > 0.0 || !checkpoint.restart.empty())
    throw InputError("invalid parameter --checkpoint-interval / --restart" + on +
                     ": distributed runs write no checkpoints yet; run without them");
}

}  // namespace meshfree
