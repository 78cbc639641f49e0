// What the cases' own march loops (cavity, natconv, poiseuille) and the time loop's users share
// in a distributed run: the step agreement core/time/time_loop's checked_step takes (every
// process's status, its maximum on all), and the stop once a signal was seen on any process.
#pragma once

#include <functional>

#include "core/parallel/distributed_block.hpp"

namespace meshfree {

// The largest status over the group's processes (collective); empty on one process.
std::function<int(int)> step_agreement(const ProcessGroup& group);

// After checked_step reported a signal: throws Interrupted for this process's signal (as
// throw_if_interrupted, naming where, the step and t), or for the other process's (SIGTERM).
[[noreturn]] void throw_interrupted(const char* where, long step, double t);

}  // namespace meshfree
