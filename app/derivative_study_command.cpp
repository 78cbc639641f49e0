// meshfree derivative-study: paper Figure 1. Sample runs:
//   meshfree derivative-study                       (all methods, n = 11,21,41,81)
//   meshfree derivative-study --n 41 --methods gsph-W4,rbf-fd --out runs/ds41
#include <memory>

#include "app/commands.hpp"
#include "app/method_options.hpp"
#include "problems/cases/derivative_study.hpp"

namespace meshfree::cli {

Runner add_derivative_study(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "derivative-study",
      "Errors of du/dx and of the Laplacian of u = sin(x)cos(y^2) on uniform n x n nodes (paper "
      "Figure 1). Writes errors.csv, summary.json and derivative-study.pvd (VTK frame k holds "
      "n = n_k; its time value is n). Runs on P processes under mpirun -np P (each builds its "
      "rows' weights; the VTK frames are then one piece per process with a .pvtu each).");
  struct State {
    DerivativeStudyParams params;
    MethodOptions method;
    CommonOptions common;
  };
  auto st = std::make_shared<State>();
  sub->add_option("--n", st->params.n, "Nodes per side, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--methods", st->params.methods,
                  "Methods, comma-separated: gsph-W3 gsph-W4 gsph-W5 sph-W4 rbf-<s>dx rbf-fd")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_flag("!--no-vtk", st->params.write_vtk, "Do not write the VTK series");
  st->method.add_to(*sub, false);
  add_common_options(*sub, st->params.out, st->common);
  Runner runner;
  runner.prepare = [sub, st]() {
    if (!sub->parsed()) return;
    resolve_common_options(*sub, st->common, st->params);
    st->params.base = st->method.resolve();
    st->params.validate();
  };
  runner.run = [sub, st]() {
    if (sub->parsed()) run_derivative_study(st->params);
  };
  return runner;
}

}  // namespace meshfree::cli
