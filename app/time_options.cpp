#include "app/time_options.hpp"

namespace meshfree::cli {

void TimeOptions::add_to(CLI::App& app, TimeLoopParams& p) {
  app.add_option("--scheme", scheme, "Time integrator: euler (the paper's) | rk3 (SSP) | rk4 | imex-ars232 | imex-ars443 "
                 "(IMEX: diffusion implicit, advection explicit; order 2 | 3)")
      ->capture_default_str();
  app.add_option("--dt", p.dt, "Time step; 0 = from the operators' spectral radii and --safety (IMEX: from the advection "
                 "alone; heat has none and needs --dt)")
      ->capture_default_str();
  app.add_option("--safety", p.safety, "Fraction of the stability limit used for the automatic dt")
      ->capture_default_str();
  app.add_option("--times", p.output_times, "Output times, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--bound", p.bound, "A value beyond this magnitude stops the run as diverged")
      ->capture_default_str();
  app.add_option("--max-steps", p.max_steps, "Stop (as failed) after this many steps")
      ->capture_default_str();
}

void TimeOptions::resolve(TimeLoopParams& p) const { p.scheme = time_scheme_from_name(scheme); }

}  // namespace meshfree::cli
