#include "core/common/interrupt.hpp"

#include <unistd.h>

#include <csignal>
#include <string>

namespace meshfree {

namespace {

volatile std::sig_atomic_t received = 0;
volatile std::sig_atomic_t immediate = 0;

extern "C" void on_signal(int sig) {
  received = sig;
  if (immediate) {  // only async-signal-safe calls here
    const char* text = sig == SIGINT ? "meshfree: interrupted by SIGINT during MPI's start-up\n"
                                     : "meshfree: interrupted by SIGTERM during MPI's start-up\n";
    std::size_t n = 0;
    while (text[n] != '\0') ++n;
    [[maybe_unused]] const ssize_t w = ::write(STDERR_FILENO, text, n);
    ::_exit(128 + sig);
  }
}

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

ImmediateInterrupts::ImmediateInterrupts() {
  if (const int sig = interrupt_signal(); sig != 0)
    throw Interrupted(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                          " before MPI's start-up; nothing was run",
                      sig);
  immediate = 1;
  // A SIGTERM to the process group also ends the start-up's daemon, and a write to it then
  // raises SIGPIPE, which the kernel delivers before the pending SIGTERM (the lower number
  // first): ignored here, so that the write fails and the SIGTERM ends the run as it should.
  previous_pipe_ = std::signal(SIGPIPE, SIG_IGN);
}

ImmediateInterrupts::~ImmediateInterrupts() {
  immediate = 0;
  std::signal(SIGPIPE, previous_pipe_ == SIG_ERR ? SIG_DFL : previous_pipe_);
}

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
