// The stopping times of an adaptive run (SPEC §6.7): the output times and, when adapting, every
// adaptation interval in between; the march runs segment by segment from one stop to the next.
// Invariant: stops are increasing and include every output time; there are at most
// kMaxAdaptiveStops of them (InputError naming --adapt-interval otherwise, before allocating).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/common/errors.hpp"

namespace meshfree {

constexpr double kMaxAdaptiveStops = 1e6;

inline std::vector<double> adaptive_stops(const std::vector<double>& output_times,
                                          double adapt_interval, bool adaptive) {
  std::vector<double> stops = output_times;
  if (adaptive && !output_times.empty()) {
    const double end = output_times.back();
    require_param(adapt_interval > 0.0 && end / adapt_interval <= kMaxAdaptiveStops,
                  "--adapt-interval", adapt_interval,
                  ">= " + std::to_string(end / kMaxAdaptiveStops) +
                      " (at most 1,000,000 adaptation passes to t = " + std::to_string(end) + ")");
    const long count = static_cast<long>(std::ceil(end / adapt_interval));
    for (long k = 1; k <= count; ++k) {
      const double t = k * adapt_interval;
      if (t < end - 1e-12) stops.push_back(t);
    }
  }
  std::sort(stops.begin(), stops.end());
  return stops;
}

inline bool is_output_time(const std::vector<double>& output_times, double t) {
  return std::any_of(output_times.begin(), output_times.end(),
                     [&](double o) { return std::abs(o - t) < 1e-12; });
}

}  // namespace meshfree
