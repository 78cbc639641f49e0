#include "core/time/time_loop.hpp"

#include <optional>

#include "core/common/progress_display.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"

namespace meshfree {

void TimeLoopParams::validate() const {
  require_param(dt >= 0.0 && std::isfinite(dt), "--dt", dt, ">= 0 (0 = from the stability limit)");
  require_param(safety > 0.0 && safety <= 1.0, "--safety", safety, "in (0, 1]");
  require_param(bound > 0.0, "--bound", bound, "> 0");
  require_param(max_steps >= 1, "--max-steps", max_steps, "an integer >= 1");
  if (output_times.empty())
    throw InputError("invalid parameter --times: give at least one output time");
  double prev = start_time;
  for (double t : output_times) {
    if (!(t > prev && std::isfinite(t))) {
      std::string list;
      char buf[32];
      for (double o : output_times) {
        std::snprintf(buf, sizeof buf, "%.12g", o);
        if (!list.empty()) list += ',';
        list += buf;
      }
      std::snprintf(buf, sizeof buf, "%.12g", t);
      throw InputError("invalid parameter --times = " + list + ": the entry " + buf +
                       " must be finite, > 0 and greater than the one before");
    }
    prev = t;
  }
}

void resume_time_loop(TimeLoopParams& params, double t) {
  const double eps = 1e-12 * std::max(1.0, std::abs(t));
  auto done = [&](double s) { return s <= t + eps; };
  params.output_times.erase(
      std::remove_if(params.output_times.begin(), params.output_times.end(), done),
      params.output_times.end());
  params.sample_times.erase(
      std::remove_if(params.sample_times.begin(), params.sample_times.end(), done),
      params.sample_times.end());
  params.start_time = t;
}

bool holds_time(const std::vector<double>& times, double t) {
  return std::any_of(times.begin(), times.end(), [&](double s) {
    return std::abs(s - t) <= 1e-12 * std::max(1.0, std::abs(t));
  });
}

double stable_time_step(TimeScheme scheme, const StabilityRadii& r, double safety) {
  if (is_imex(scheme)) {
    // Diffusion is implicit (L-stable): only the explicit advection limits the step.
    if (!(r.advection > 0.0))
      throw InputError(
          "invalid parameter --dt = 0 with --scheme = " + time_scheme_name(scheme) +
          ": no explicit term limits the step of this case, so give the step (--dt > 0)");
    // Rounded down to a power of 2^(1/4): a case that re-chooses the step as its velocity
    // changes (the adaptive ones, every segment) then keeps one stage matrix for a while
    // instead of factorising a new one for every slightly different step.
    const double dt = safety * imaginary_axis_limit(scheme) / r.advection;
    return std::exp2(std::floor(4.0 * std::log2(dt)) / 4.0);
  }
  const double re = real_axis_limit(scheme), im = imaginary_axis_limit(scheme);
  if (r.advection > 0.0 && im == 0.0)
    throw InputError(
        "invalid parameter --scheme = euler for an advection term: forward Euler is "
        "unstable on the imaginary axis (SPEC §5); use rk3 or rk4, or give --dt");
  // dt such that (dt * diffusion / re)^2 + (dt * advection / im)^2 <= 1
  const double a = r.diffusion / re, b = im > 0.0 ? r.advection / im : 0.0;
  const double inv = std::sqrt(a * a + b * b);
  if (inv == 0.0) throw RunError("stable_time_step: the operators have no spectrum");
  // RK4's ellipse leaves its stability region between the axes (max |R| = 1.29 on it): the
  // largest scaled copy inside is 0.9289 of it. Only a mixed spectrum meets that part.
  const double fit = scheme == TimeScheme::Rk4 && a > 0.0 && b > 0.0 ? 0.9289 : 1.0;
  return fit * safety / inv;
}

namespace {

// The first value of u that fails ok, as "field <name> at node <i> (x = ...) is <v>"; empty
// where when every value passes (one branch-free pass over u for the common case).
struct BadValue {
  std::string where;
  double value = 0.0;
};
template <class Ok>
BadValue first_bad_value(const Fields& u, const NodeSet& nodes,
                         const std::vector<std::string>& names, Ok ok) {
  const double* d = u.data();
  bool bad = false;
  for (Eigen::Index k = 0; k < u.size(); ++k) bad |= !ok(d[k]);
  if (!bad) return {};
  for (Eigen::Index i = 0; i < u.rows(); ++i)
    for (Eigen::Index c = 0; c < u.cols(); ++c) {
      const double v = u(i, c);
      if (ok(v)) continue;
      std::ostringstream msg;
      msg << "field "
          << (c < static_cast<Eigen::Index>(names.size()) ? names[c] : std::to_string(c))
          << " at node " << i << " (x =";
      for (int a = 0; a < nodes.dim(); ++a) msg << ' ' << nodes.coord(static_cast<Index>(i), a);
      msg << ") is " << v;
      return {msg.str(), v};
    }
  return {};
}

}  // namespace

void check_fields(const Fields& u, const NodeSet& nodes, const std::vector<std::string>& names,
                  long step, double t, double bound, const char* hint) {
  // !(|v| <= bound) catches NaN too.
  const BadValue b =
      first_bad_value(u, nodes, names, [bound](double v) { return std::abs(v) <= bound; });
  if (b.where.empty()) return;
  std::ostringstream msg;
  msg << "run diverged at step " << step << ", t = " << t << ": " << b.where
      << (std::isfinite(b.value) ? " beyond the bound " + std::to_string(bound) : "") << "; "
      << hint;
  throw RunError(msg.str());
}

void check_physical_range(const Fields& u, const NodeSet& nodes,
                          const std::vector<std::string>& names, long step, double t,
                          const TimeLoopParams::Range& range) {
  if (!(range.lo <= range.hi)) return;
  const double margin = 0.25 * (range.hi - range.lo), lo = range.lo - margin,
               hi = range.hi + margin;
  const BadValue b =
      first_bad_value(u, nodes, names, [lo, hi](double v) { return v >= lo && v <= hi; });
  if (b.where.empty()) return;
  std::ostringstream msg;
  msg << "run left the possible range at step " << step << ", t = " << t << ": " << b.where
      << ", outside [" << range.lo << ", " << range.hi << "] by more than a quarter of its width ("
      << range.reason
      << "); the step or the operators are unstable here: reduce --dt (or --safety)";
  throw RunError(msg.str());
}

bool checked_step(const std::function<void()>& check, const std::function<int(int)>& agree,
                  long step, double t) {
  std::optional<RunError> failure;
  try {
    check();
  } catch (const RunError& e) {
    if (!agree) throw;
    failure = e;
  }
  const int mine = failure ? 1 : interrupt_signal() != 0 ? 2 : 0;
  const int status = agree ? agree(mine) : mine;
  if (failure) throw *failure;
  if (status == 1)
    throw RunError("run stopped at step " + std::to_string(step) + ", t = " + std::to_string(t) +
                   ": the fields of another process failed their check (its message says where)");
  return status == 2;
}

TimeLoopStats run_time_loop(
    const TimeLoopParams& params, double dt, TimeStepper& integrator, Fields& u,
    const NodeSet& nodes, const std::vector<std::string>& names,
    const std::function<void(double t, bool is_output, long steps)>& on_stop) {
  params.validate();
  require_param(dt > 0.0, "dt", dt, "> 0");
  // Refuse up front what the step cap would stop anyway (a tiny --dt would run for days).
  const double needed = (params.output_times.back() - params.start_time) / dt;
  if (needed > static_cast<double>(params.max_steps))
    throw InputError("invalid parameter --dt = " + std::to_string(dt) +
                     " (given, or from the stability limit): " + "it needs about " +
                     std::to_string(needed) +
                     " steps to t = " + std::to_string(params.output_times.back()) +
                     ", more than --max-steps = " + std::to_string(params.max_steps) +
                     "; give a larger --dt or raise --max-steps");
  // Output and sample times merged: one stop per distinct time, an output if either says so.
  std::vector<std::pair<double, bool>> stops;
  for (double t : params.output_times) stops.emplace_back(t, true);
  // A stop within rounding of the start (a restart's own checkpoint time, computed anew) would
  // be a step of 1e-17: no stop there.
  const double eps = 1e-12 * std::max(1.0, std::abs(params.start_time));
  for (double t : params.sample_times)
    if (t > params.start_time + eps && t < params.output_times.back()) stops.emplace_back(t, false);
  std::sort(stops.begin(), stops.end());
  std::vector<std::pair<double, bool>> merged;
  for (const auto& st : stops) {
    if (!merged.empty() && st.first - merged.back().first < 1e-12 * std::max(1.0, st.first))
      merged.back().second = merged.back().second || st.second;
    else
      merged.push_back(st);
  }
  TimeLoopStats stats;
  stats.dt = dt;
  double t = params.start_time;
  std::optional<ProgressDisplay> progress;
  if (params.progress) progress.emplace("meshfree", params.start_time, params.output_times.back());
  for (const auto& [target, output] : merged) {
    // IMEX: equal steps from stop to stop (one stage matrix for all intervals of one length);
    // explicit: full steps, the last two split evenly when the stop is near (no sliver step).
    const double interval = target - t;
    const double uniform =
        is_imex(params.scheme) ? interval / std::ceil(interval / dt * (1.0 - 1e-12)) : 0.0;
    while (t < target) {
      const double remaining = target - t;
      double h = dt;
      if (uniform > 0.0)
        h = remaining <= uniform * (1.0 + 1e-9) ? remaining : uniform;
      else if (remaining <= dt * (1.0 + 1e-12))
        h = remaining;
      else if (remaining < 2.0 * dt)
        h = 0.5 * remaining;
      integrator.step(t, h, u);
      t = (h == remaining) ? target : t + h;
      ++stats.steps;
      stats.largest_step = std::max(stats.largest_step, h);
      if (params.agree) {
        // Every process learns the worst status of the step, and all stop together.
        const bool interrupted = checked_step(
            [&] {
              check_fields(u, nodes, names, stats.steps, t, params.bound);
              check_physical_range(u, nodes, names, stats.steps, t, params.physical);
            },
            params.agree, stats.steps, t);
        if (interrupted) {
          if (params.on_interrupt) params.on_interrupt(t, stats.steps);
          const int sig = interrupt_signal() != 0 ? interrupt_signal() : 15;
          throw Interrupted("interrupted by a signal in the time loop at step " +
                                std::to_string(stats.steps) + ", t = " + std::to_string(t),
                            sig);
        }
      } else {
        check_fields(u, nodes, names, stats.steps, t, params.bound);
        check_physical_range(u, nodes, names, stats.steps, t, params.physical);
        if (interrupt_signal() != 0 && params.on_interrupt) params.on_interrupt(t, stats.steps);
        throw_if_interrupted("the time loop", stats.steps, t);
      }
      if (progress) progress->update(t, stats.steps);
      if (stats.steps >= params.max_steps)
        throw RunError("run stopped after --max-steps = " + std::to_string(params.max_steps) +
                       " steps at t = " + std::to_string(t));
    }
    on_stop(target, output, stats.steps);
  }
  stats.t_end = t;
  return stats;
}

}  // namespace meshfree
