// SIGINT and SIGTERM end a run cleanly instead of killing it mid-write: the handler only sets a
// flag, and the loops (time steps, steady marches, Newton's residual evaluations) check it after
// each step and throw Interrupted naming the signal, the step and the time, so the run stops
// with summary.json "interrupted" and exit code 128 + signal (130, 143), its frames so far
// complete and its temporary files removed. Inside MPI's start-up without mpirun (PetscSession) a
// signal ends the process at once with that exit code instead: the start-up has no check of ours,
// and a singleton start-up that spawns a daemon (when the environment asks for one) loses it to
// the same signal and ends the process with its own exit 1; nothing of the run is written by then.
#pragma once

#include "core/common/errors.hpp"

namespace meshfree {

class Interrupted : public RunError {
 public:
  Interrupted(const std::string& what, int signal) : RunError(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Installs the handlers (once, from main).
void install_interrupt_handlers();
// The signal received (SIGINT or SIGTERM), or 0.
int interrupt_signal();
// Forgets the signal received (a test that raised one; a caller that has handled it).
void clear_interrupt();
// While one lives, SIGINT and SIGTERM end the process at once: "meshfree: interrupted by SIGTERM
// during MPI's start-up" on stderr and _exit(128 + signal). Throws Interrupted at construction if
// a signal came before it. SIGPIPE is ignored meanwhile (see the constructor).
class ImmediateInterrupts {
 public:
  ImmediateInterrupts();
  ~ImmediateInterrupts();
  ImmediateInterrupts(const ImmediateInterrupts&) = delete;
  ImmediateInterrupts& operator=(const ImmediateInterrupts&) = delete;

 private:
  void (*previous_pipe_)(int) = nullptr;  // SIGPIPE's disposition before, restored after
};
// Throws Interrupted("interrupted by SIG... in <where> at step, t") when a signal has been
// received (step < 0: no step and time in the message).
void throw_if_interrupted(const char* where, long step, double t);

}  // namespace meshfree
