// The stopping times of an adaptive run (SPEC §6.7): the output times and, when adapting, every
// adaptation interval in between; the march runs segment by segment from one stop to the next.
// Invariant: stops are increasing and include every output time.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace meshfree {

inline std::vector<double> adaptive_stops(const std::vector<double>& output_times, double adapt_interval,
                                          bool adaptive) {
  std::vector<double> stops = output_times;
  if (adaptive && !output_times.empty())
    for (double t = adapt_interval; t < output_times.back() - 1e-12; t += adapt_interval) stops.push_back(t);
  std::sort(stops.begin(), stops.end());
  return stops;
}

inline bool is_output_time(const std::vector<double>& output_times, double t) {
  return std::any_of(output_times.begin(), output_times.end(), [&](double o) { return std::abs(o - t) < 1e-12; });
}

}  // namespace meshfree
