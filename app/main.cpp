// meshfree: GSPH and RBF meshfree solvers, one subcommand per case of SPEC §6.
// Exit codes: 0 success, 2 bad input (the message names the parameter), 3 the run failed,
// 130 / 143 stopped by SIGINT / SIGTERM, 1 MPI could not start (Open MPI ends the process inside
// its start-up; core/parallel/mpi_start_report says why in one line). Under mpirun every process
// exits with the same code;
// a bad input is reported by the first process only, a failure by each process that saw it.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/method_options.hpp"
#include "app/parse_errors.hpp"
#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/parallel/petsc_session.hpp"

namespace {

// The message for a first word that names no case; empty when it names one (or is an option).
std::string unknown_case(CLI::App& app, const std::vector<const char*>& ours) {
  if (ours.size() < 2 || ours[1][0] == '-' ||
      !app.get_subcommands([&](CLI::App* s) { return s->get_name() == ours[1]; }).empty())
    return "";
  std::string names;
  for (const CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + s->get_name();
  return "unknown subcommand '" + std::string(ours[1]) + "'; the cases are " + names +
         " (meshfree --help)";
}

// CLI11's parse of our arguments; a conversion that fails inside CLI11 (std::stoll of a flag's
// value) is bad input like every other.
void parse_line(CLI::App& app, const std::vector<const char*>& ours) {
  try {
    app.parse(int(ours.size()), ours.data());
  } catch (const meshfree::InputError&) {
    throw;
  } catch (const std::logic_error& e) {
    throw meshfree::InputError(
        std::string("invalid value in the options: the parser's conversion (") + e.what() +
        ") failed; a flag takes true, false, on, off, yes, no, 1 or 0, a number must fit its "
        "option");
  }
}

// The refusal of a case that does not run on several processes; empty when it does.
std::string not_distributed(CLI::App& app, int processes) {
  if (processes <= 1) return "";
  const std::string name =
      app.get_subcommands().empty() ? "" : app.get_subcommands()[0]->get_name();
  if (name == "burgers3d" || name == "heat" || name == "cavity" || name == "natconv" ||
      name == "derivative-study" || name == "poiseuille" || name == "flow")
    return "";
  return "meshfree " + name + " on " + std::to_string(processes) +
         " processes: this case does not run distributed yet (burgers3d, heat, poiseuille, "
         "derivative-study, cavity, natconv and the steady flow do); run it as one process, "
         "without mpirun" +
         (name.find("adaptive") != std::string::npos
              ? " (the adaptive cases change their node sets, which the distributed runs do not "
                "split yet)"
              : "");
}

}  // namespace

int main(int argc, char** argv) {
  // PETSc options (one dash: -snes_monitor, -ksp_type gmres) go to PETSc, the rest to us.
  // A signal during the start-up (parsing, MPI) is kept for the run's first check, not fatal;
  // installed again once PETSc has started, in case MPI's start-up replaced them.
  meshfree::install_interrupt_handlers();
  const meshfree::SplitArguments args = meshfree::split_petsc_arguments(argc, argv);
  std::vector<const char*> ours;
  for (const std::string& a : args.ours) ours.push_back(a.c_str());
  CLI::App app{
      "meshfree: generalised SPH and RBF derivative operators on scattered nodes, and the cases "
      "of the paper built on them. Run 'meshfree <case> --help' for a case's options."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print the options of every subcommand");
  app.set_version_flag("--version", "meshfree " MESHFREE_VERSION);
  std::vector<meshfree::cli::Runner> runners = meshfree::cli::add_all_cases(app);
  // A first word that names no case gets its own message (CLI11 would say that a subcommand
  // is required).
  if (const std::string unknown = unknown_case(app, ours); !unknown.empty()) {
    std::fprintf(stderr, "meshfree: error: %s\n", unknown.c_str());
    return 2;
  }
  // Parsing comes before PETSc (an option error costs no MPI start-up); under mpirun every
  // process parses the same line and only the first prints what parsing says (the launcher's
  // rank, from its environment, until MPI is up).
  int rank = meshfree::launcher_rank(), processes = 1;
  if (rank != 0 && !std::freopen("/dev/null", "w", stdout))
    return 3;  // the first process speaks for the run
  auto input_error = [&](const char* what) {
    if (rank == 0) std::fprintf(stderr, "meshfree: error: %s\n", what);
    return 2;
  };
  std::unique_ptr<meshfree::PetscSession> petsc;
  try {
    parse_line(app, ours);
    meshfree::cli::require_config_sections(app);
    for (auto& runner : runners) runner.prepare();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return input_error(meshfree::cli::parse_error_message(e, app).c_str());
  } catch (const meshfree::InputError& e) {
    return input_error(e.what());
  } catch (const std::exception& e) {
    if (rank == 0) std::fprintf(stderr, "meshfree: run failed: %s\n", e.what());
    return 3;
  }
  try {
    petsc = std::make_unique<meshfree::PetscSession>(args.petsc);
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    MPI_Comm_size(PETSC_COMM_WORLD, &processes);
  } catch (const meshfree::InputError& e) {
    return input_error(e.what());
  } catch (const meshfree::Interrupted& e) {  // a signal before MPI's start-up began
    if (rank == 0) std::fprintf(stderr, "meshfree: %s\n", e.what());
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshfree: run failed: %s\n", e.what());
    return 3;
  }
  if (const std::string refusal = not_distributed(app, processes); !refusal.empty())
    return input_error(refusal.c_str());
  const std::string who =
      processes > 1 ? " (process " + std::to_string(rank) + " of " + std::to_string(processes) + ")"
                    : "";
  // A run that fails on one process only must not leave the others waiting for it (see
  // PetscSession::end_failed_run).
  auto failed = [&](int code, const char* why) {
    petsc->end_failed_run(code, why);
    return code;
  };
  try {
    meshfree::install_interrupt_handlers();  // after PETSc, whose own handlers are off
    for (auto& runner : runners) runner.run();
  } catch (const meshfree::InputError& e) {
    return failed(input_error(e.what()), e.what());
  } catch (const meshfree::Interrupted& e) {
    if (rank == 0) std::fprintf(stderr, "meshfree: %s\n", e.what());
    return failed(128 + e.signal(), e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshfree%s: run failed: %s\n", who.c_str(), e.what());
    return failed(3, e.what());
  }
  return 0;
}
