// PETSc's lifetime in one process and its error codes: main (or the test runner) opens one
// PetscSession with the PETSc options split off the command line (-snes_monitor, -ksp_type
// gmres, ...); petsc_check turns a failing PETSc call into a RunError naming the stage, so a
// PETSc failure is our exit 3 with its reason, never an abort. PETSc's own signal handlers are
// off (a crash stays a crash, sanitizers keep working). Communicators are passed explicitly
// (PETSC_COMM_SELF today).
#pragma once

#include <mpi.h>
#include <petscsys.h>

#include <string>
#include <vector>

namespace meshfree {

class PetscSession {
 public:
  // petsc_args: PETSc options, each option name followed by its value when it has one.
  explicit PetscSession(const std::vector<std::string>& petsc_args);
  ~PetscSession();
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;

  // Ends a run that failed on this process with exit code `code`, on several processes: when
  // every process failed (a collective error: bad input, a diverging solve, a signal seen at
  // the same step) they meet here within `seconds` and the run ends normally with that code;
  // when another process is still inside the run (it waits in a collective operation for this
  // one, which alone saw the error or the signal), MPI's finalisation would wait for it for
  // ever, so the job is aborted with `code` instead (mpirun then stops every process), after
  // one line on stderr with `why` and the process. Returns at once on one process.
  void end_failed_run(int code, const std::string& why, double seconds = 3.0) const;

 private:
  // Without mpirun: an isolated singleton whose session directory is a folder of its own
  // (session_folder_, removed at the end).
  void private_session_start();

  std::string session_folder_;
  MPI_Comm meeting_ = MPI_COMM_NULL;  // end_failed_run's own communicator, no other traffic
  std::vector<std::string> argv_storage_;
  std::vector<char*> argv_;
  int argc_ = 0;
};

// The command line split in two: ours (argv[0] and everything for CLI11) and PETSc's. A PETSc
// option is a token of one dash and a letter followed by at least one more character
// (-snes_monitor, -ksp_rtol); the next token is its value unless it starts with a dash and a
// letter itself. So our own options keep two dashes, and negative numbers stay ours.
struct SplitArguments {
  std::vector<std::string> ours, petsc;
};
SplitArguments split_petsc_arguments(int argc, const char* const* argv);

// This process's rank as the MPI launcher's environment gives it (Open MPI, PMIx, MPICH), 0
// without one: known before MPI starts, so that only the first process reports parse errors.
int launcher_rank();
// True when an MPI launcher (mpirun, mpiexec) started this process.
bool launched_by_mpirun();

// Throws RunError("PETSc failed in <stage>: <PETSc's message>") unless code is 0.
void petsc_check(PetscErrorCode code, const std::string& stage);

}  // namespace meshfree
