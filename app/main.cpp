// meshfree: GSPH and RBF meshfree solvers, one subcommand per case of SPEC §6.
// Exit codes: 0 success, 2 bad input (the message names the parameter), 3 the run failed.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/petsc_session.hpp"

int main(int argc, char** argv) {
  // PETSc options (one dash: -snes_monitor, -ksp_type gmres) go to PETSc, the rest to us.
  const meshfree::SplitArguments args = meshfree::split_petsc_arguments(argc, argv);
  std::vector<const char*> ours;
  for (const std::string& a : args.ours) ours.push_back(a.c_str());
  CLI::App app{
      "meshfree: generalised SPH and RBF derivative operators on scattered nodes, and the cases "
      "of the paper built on them. Run 'meshfree <case> --help' for a case's options."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print the options of every subcommand");
  std::vector<meshfree::cli::Runner> runners{meshfree::cli::add_derivative_study(app),
                                            meshfree::cli::add_heat(app),
                                            meshfree::cli::add_burgers3d(app),
                                            meshfree::cli::add_burgers1d_adaptive(app),
                                            meshfree::cli::add_burgers2d_adaptive(app),
                                            meshfree::cli::add_poiseuille(app),
                                            meshfree::cli::add_cavity(app),
                                            meshfree::cli::add_natconv(app)};
  std::unique_ptr<meshfree::PetscSession> petsc;
  try {
    app.parse(int(ours.size()), ours.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const meshfree::InputError& e) {
    std::fprintf(stderr, "meshfree: error: %s\n", e.what());
    return 2;
  }
  try {
    petsc = std::make_unique<meshfree::PetscSession>(args.petsc);
    for (auto& run : runners) run();
  } catch (const meshfree::InputError& e) {
    std::fprintf(stderr, "meshfree: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshfree: run failed: %s\n", e.what());
    return 3;
  }
  return 0;
}
