#include "app/time_options.hpp"

#include <cstdio>
#include <cstdlib>

#include "core/common/errors.hpp"

namespace meshfree::cli {

void TimeOptions::add_to(CLI::App& app, TimeLoopParams& p) {
  app.add_option("--scheme", scheme,
                 "Time integrator: euler (the paper's) | rk3 (SSP) | rk4 | imex-ars232 | "
                 "imex-ars343 | imex-ars443 "
                 "(IMEX: diffusion implicit, advection explicit; order 2 | 3 | 3)")
      ->capture_default_str();
  app.add_option(
         "--dt", p.dt,
         "Time step; 0 = from the operators' spectral radii and --safety (IMEX: from the advection "
         "alone; heat has none and needs --dt)")
      ->capture_default_str();
  app.add_option("--safety", p.safety, "Fraction of the stability limit used for the automatic dt")
      ->capture_default_str();
  // Parsed here rather than by CLI11's delimiter, which drops empty entries (0.01,,0.02).
  times = join_times(p.output_times);
  times_option =
      app.add_option("--times", times, "Output times, comma-separated")->capture_default_str();
  app.add_option("--bound", p.bound, "A value beyond this magnitude stops the run as diverged")
      ->capture_default_str();
  app.add_option("--max-steps", p.max_steps, "Stop (as failed) after this many steps")
      ->capture_default_str();
}

void TimeOptions::resolve(TimeLoopParams& p) const {
  p.scheme = time_scheme_from_name(scheme);
  if (times_option && times_option->count() > 0) p.output_times = parse_times(times);
}

std::string join_times(const std::vector<double>& times) {
  std::string s;
  char buf[32];
  for (double t : times) {
    std::snprintf(buf, sizeof buf, "%.12g", t);
    s += (s.empty() ? "" : ",") + std::string(buf);
  }
  return s;
}

std::vector<double> parse_times(const std::string& text) {
  std::vector<double> times;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string entry =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double t = std::strtod(entry.c_str(), &end);
    // One decimal number per entry: no empty entries, no trailing text, no hexadecimal.
    if (entry.empty() || end != entry.c_str() + entry.size() ||
        entry.find_first_of("xXpP") != std::string::npos)
      throw InputError("invalid parameter --times entry '" + entry + "' in '" + text +
                       "': each comma-separated entry must be a decimal number");
    times.push_back(t);
    if (times.size() > 100000)
      throw InputError("invalid parameter --times: at most 100000 output times");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return times;
}

}  // namespace meshfree::cli
