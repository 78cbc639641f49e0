// SIGINT and SIGTERM end a run cleanly instead of killing it mid-write: the handler only sets a
// flag, and the loops (time steps, steady marches, Newton's residual evaluations) check it and
// throw RunError naming the signal, the step and the time, so the run stops as failed (exit
// 3, summary.json "failed") with its frames so far complete and its temporary files removed.
#pragma once

namespace meshfree {

// Installs the handlers (once, from main).
void install_interrupt_handlers();
// The signal received (SIGINT or SIGTERM), or 0.
int interrupt_signal();
// Throws RunError("interrupted by SIG... in <where> at step, t") when a signal has been
// received (step < 0: no step and time in the message).
void throw_if_interrupted(const char* where, long step, double t);

}  // namespace meshfree
