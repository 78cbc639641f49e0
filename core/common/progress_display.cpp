#include "core/common/progress_display.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace meshfree {

namespace {

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 60, s % 60);
  return buf;
}

}  // namespace

double progress_eta(double wall, double t_start, double t, double t_end, double residual,
                    double previous_residual, double interval, double tol) {
  const double done = (t - t_start) / std::max(1e-300, t_end - t_start);
  double eta = done > 0.0 ? wall * (1.0 - done) / done : -1.0;
  if (tol > 0.0 && residual > 0.0 && previous_residual > residual && interval > 0.0) {
    const double decay = std::log(previous_residual / residual) / interval;  // per wall second
    const double to_tol = std::max(0.0, std::log(residual / tol) / decay);
    eta = eta < 0.0 ? to_tol : std::min(eta, to_tol);
  }
  return eta;
}

ProgressDisplay::ProgressDisplay(std::string label, double t_start, double t_end, double steady_tol)
    : label_(std::move(label)),
      t_start_(t_start),
      t_end_(t_end),
      tol_(steady_tol),
      active_(isatty(STDERR_FILENO) == 1),
      start_(clock::now()),
      last_draw_(start_) {}

ProgressDisplay::~ProgressDisplay() { clear(); }

void ProgressDisplay::clear() {
  if (active_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
}

void ProgressDisplay::update(double t, long step, double residual) {
  if (!active_) return;
  const clock::time_point now = clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(500)) return;
  last_draw_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double eta =
      progress_eta(wall, t_start_, t, t_end_, residual, last_residual_, wall - last_wall_, tol_);
  if (residual > 0.0) {
    last_residual_ = residual;
    last_wall_ = wall;
  }
  char res[48] = "";
  if (residual >= 0.0) std::snprintf(res, sizeof res, "  residual %.2e", residual);
  std::fprintf(stderr, "\r\033[K%s: t %.4g / %.4g  step %ld%s  elapsed %s  ETA %s", label_.c_str(),
               t, t_end_, step, res, clock_text(wall).c_str(), clock_text(eta).c_str());
  std::fflush(stderr);
}

}  // namespace meshfree
