#include "problems/common/march_agreement.hpp"

#include <csignal>
#include <string>

#include "core/common/interrupt.hpp"

namespace meshfree {

std::function<int(int)> step_agreement(const ProcessGroup& group) {
  if (group.size == 1) return {};
  return [&group](int status) { return group.max(status); };
}

void throw_interrupted(const char* where, long step, double t) {
  throw_if_interrupted(where, step, t);
  throw Interrupted(std::string("interrupted by a signal to another process in ") + where +
                        " at step " + std::to_string(step) + ", t = " + std::to_string(t),
                    SIGTERM);
}

}  // namespace meshfree
