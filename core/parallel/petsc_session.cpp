#include "core/parallel/petsc_session.hpp"

#include "core/common/interrupt.hpp"

#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <system_error>
#include <thread>

#include "core/common/errors.hpp"
#include "core/parallel/mpi_start_report.hpp"

namespace meshfree {

namespace {

bool is_petsc_option(const std::string& s) {
  return s.size() > 2 && s[0] == '-' && std::isalpha(static_cast<unsigned char>(s[1]));
}

}  // namespace

SplitArguments split_petsc_arguments(int argc, const char* const* argv) {
  SplitArguments out;
  if (argc > 0) out.ours.emplace_back(argv[0]);
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (!is_petsc_option(a)) {
      out.ours.push_back(a);
      continue;
    }
    out.petsc.push_back(a);
    if (k + 1 < argc) {
      const std::string next = argv[k + 1];
      const bool option_next = next.size() > 1 && next[0] == '-' &&
                               !std::isdigit(static_cast<unsigned char>(next[1])) && next[1] != '.';
      if (!option_next) {
        out.petsc.push_back(next);
        ++k;
      }
    }
  }
  return out;
}

void petsc_check(PetscErrorCode code, const std::string& stage) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw RunError("PETSc failed in " + stage + ": " +
                 (text ? text : "error code " + std::to_string(int(code))));
}

PetscSession::PetscSession(const std::vector<std::string>& petsc_args) {
  // Started without mpirun, the run is an isolated singleton: no daemon to spawn (a tenth of a
  // second of every start) and no PMIx store in files (which a file-size limit, ulimit -f,
  // breaks). Its session directory goes into a folder of its own: isolated singletons of one
  // user otherwise share /tmp/ompi.<host>.<uid>/jf.0/1, which the first of them to end removes
  // while the others use it. An explicit setting in the environment wins. Without a folder (an
  // unusable TMPDIR) Open MPI, which keeps its session files there too, cannot start either and
  // says so (the one line of core/parallel/mpi_start_report).
  if (!launched_by_mpirun()) private_session_start();
  // PETSc keeps pointers into argv for the whole session: hold the strings here.
  std::vector<std::string> args{"meshfree", "-no_signal_handler"};
  args.insert(args.end(), petsc_args.begin(), petsc_args.end());
  argv_storage_ = args;
  argv_.clear();
  for (std::string& s : argv_storage_) argv_.push_back(s.data());
  argv_.push_back(nullptr);
  argc_ = static_cast<int>(argv_storage_.size());
  char** argv = argv_.data();
  PetscErrorCode code = 0;
  {
    // The watcher first: from then on it removes the session folder however the run ends.
    MpiStartReport report(session_folder_);
    // Without mpirun, a signal inside the start-up ends the run at once (MPI's and PETSc's
    // start-up has no check of ours, core/common/interrupt.hpp); under mpirun, which forwards
    // signals to its processes, they keep the flag and stop at their first check, as before.
    std::optional<ImmediateInterrupts> during_start_up;
    if (!launched_by_mpirun()) during_start_up.emplace();
    code = PetscInitialize(&argc_, &argv, nullptr, nullptr);
    report.started();
  }
  if (code != 0)
    throw RunError("PETSc failed to initialise (error code " + std::to_string(int(code)) + ")");
  // Errors return their code to us (petsc_check) instead of printing a traceback.
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  MPI_Comm_dup(PETSC_COMM_WORLD, &meeting_);
}

PetscSession::~PetscSession() {
  if (meeting_ != MPI_COMM_NULL) MPI_Comm_free(&meeting_);
  PetscFinalize();
  if (!session_folder_.empty()) {
    std::error_code ignored;
    std::filesystem::remove_all(session_folder_, ignored);
  }
}

void PetscSession::private_session_start() {
  // One process talks only to itself: ob1 over the self transport. Left to choose, Open MPI
  // first loads the cm layer with its PSM and PSM2 transports (Debian's configuration already
  // excludes UCX and libfabric) and then picks ob1 all the same; those libraries' loading is
  // two thirds of a short run's start.
  setenv("OMPI_MCA_pml", "ob1", 0);
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/meshfree-mpi-XXXXXX";
  if (!::mkdtemp(pattern.data())) return;
  session_folder_ = pattern;
  setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
  setenv("OMPI_MCA_orte_tmpdir_base", session_folder_.c_str(), 0);
}

void PetscSession::end_failed_run(int code, const std::string& why, double seconds) const {
  int size = 1, rank = 0;
  MPI_Comm_size(meeting_, &size);
  MPI_Comm_rank(meeting_, &rank);
  if (size == 1) return;
  MPI_Request meeting;
  MPI_Ibarrier(meeting_, &meeting);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    int all_here = 0;
    MPI_Test(&meeting, &all_here, MPI_STATUS_IGNORE);
    if (all_here) return;
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::fflush(stdout);
  std::fprintf(stderr,
               "meshfree (process %d of %d): %s; the other processes are still inside the run, "
               "stopping them (exit %d)\n",
               rank, size, why.c_str(), code);
  std::fflush(stderr);
  MPI_Abort(PETSC_COMM_WORLD, code);
}

bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

int launcher_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return 0;
}

}  // namespace meshfree
