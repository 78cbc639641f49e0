#include "core/common/interrupt.hpp"

#include <csignal>
#include <string>

namespace meshfree {

namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void on_signal(int sig) { received = sig; }

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  // Restarted, not failed: a system call the signal interrupts (inside MPI-IO, PETSc or VTK) goes
  // on, and the run stops at its next check of the flag.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A write beyond the file-size limit (ulimit -f) then fails with EFBIG, which the writers
  // report as a failed run, instead of killing the process with a half-written file.
  signal(SIGXFSZ, SIG_IGN);
}

int interrupt_signal() { return static_cast<int>(received); }

void clear_interrupt() { received = 0; }

void throw_if_interrupted(const char* where, long step, double t) {
  const int sig = interrupt_signal();
  if (sig == 0) return;
  const std::string at =
      step >= 0 ? " at step " + std::to_string(step) + ", t = " + std::to_string(t) : "";
  throw Interrupted(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                        " in " + where + at + "; the frames written before are complete",
                    sig);
}

}  // namespace meshfree
