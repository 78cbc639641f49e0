// One line instead of Open MPI's report when MPI cannot start in a run without mpirun.
// Open MPI ends a failed MPI_Init with _exit(1) after some 28 lines on stderr, so nothing of
// ours runs after it. A watcher process forked before the start-up reads what the start-up
// writes to stderr. If the run dies inside the start-up having said something, the watcher
// prints "meshfree: MPI could not start (exit 1): Open MPI says <why>" (the whole
// report with MESHFREE_MPI_REPORT=1). Once the start-up has returned, the watcher passes the
// text on unchanged and relays what processes started inside it write (a singleton daemon,
// when the environment asks for one), until they end; with the run's private session folder it
// then waits for the run's end and removes the folder.
#pragma once

#include <sys/types.h>

#include <string>

namespace meshfree {

// What Open MPI's report of a failed start-up says in one sentence: the first sentence of its
// first help block that names a cause (the blocks arrive in either order), else its generic
// "MPI_INIT failed" block's sentence with the details it lists, else its first "***" line,
// else its first line.
std::string mpi_start_reason(const std::string& report);

class MpiStartReport {
 public:
  // Starts the watcher and sends stderr to it; does nothing under mpirun or if a pipe or
  // process cannot be made (the start-up then reports as Open MPI does). A session_folder
  // (the run's private MPI session directory) is removed by the watcher when the run ends,
  // however it ends (a kill -9 of the run alone included).
  explicit MpiStartReport(const std::string& session_folder);
  // Called once the start-up returned: stderr back to where it was, the watcher told.
  void started();
  ~MpiStartReport();
  MpiStartReport(const MpiStartReport&) = delete;
  MpiStartReport& operator=(const MpiStartReport&) = delete;

 private:
  int saved_stderr_ = -1;
  int text_write_ = -1;  // the start-up's stderr
  int life_write_ = -1;  // held by this process alone: its end tells the watcher it died
  pid_t watcher_ = -1;
  bool keep_life_ = false;  // the life pipe open until the process ends
};

}  // namespace meshfree
