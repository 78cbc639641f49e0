#include "core/time/time_integrator.hpp"

#include <cmath>

#include "core/common/errors.hpp"

namespace meshfree {

TimeScheme time_scheme_from_name(const std::string& name) {
  if (name == "euler") return TimeScheme::Euler;
  if (name == "rk3") return TimeScheme::SspRk3;
  if (name == "rk4") return TimeScheme::Rk4;
  if (name == "imex-ars232") return TimeScheme::ImexArs232;
  if (name == "imex-ars343") return TimeScheme::ImexArs343;
  if (name == "imex-ars443") return TimeScheme::ImexArs443;
  throw InputError("invalid parameter --scheme = " + name +
                   ": must be euler, rk3, rk4, imex-ars232, imex-ars343 or imex-ars443");
}

std::string time_scheme_name(TimeScheme s) {
  switch (s) {
    case TimeScheme::Euler:
      return "euler";
    case TimeScheme::SspRk3:
      return "rk3";
    case TimeScheme::Rk4:
      return "rk4";
    case TimeScheme::ImexArs232:
      return "imex-ars232";
    case TimeScheme::ImexArs343:
      return "imex-ars343";
    case TimeScheme::ImexArs443:
      return "imex-ars443";
  }
  return "?";
}

void require_explicit_scheme(TimeScheme s, const std::string& case_name) {
  if (is_imex(s))
    throw InputError("invalid parameter --scheme = " + time_scheme_name(s) + ": " + case_name +
                     " has no implicit path; use euler, rk3 or rk4");
}

// The IMEX rows: the explicit tableaux' stability polynomials evaluated along the axes
// (tests/core/time/test_imex_integrator.cpp measures them again from the tableaux).
double real_axis_limit(TimeScheme s) {
  switch (s) {
    case TimeScheme::Euler:
      return 2.0;
    case TimeScheme::SspRk3:
      return 2.5127;
    case TimeScheme::Rk4:
      return 2.7853;
    case TimeScheme::ImexArs232:
      return 2.5127;
    case TimeScheme::ImexArs343:
      return 2.7853;  // its explicit part has RK4's polynomial
    case TimeScheme::ImexArs443:
      return 2.1431;
  }
  return 0.0;
}

double imaginary_axis_limit(TimeScheme s) {
  switch (s) {
    case TimeScheme::Euler:
      return 0.0;
    case TimeScheme::SspRk3:
      return std::sqrt(3.0);
    case TimeScheme::Rk4:
      return 2.8284;
    case TimeScheme::ImexArs232:
      return 1.7320;
    case TimeScheme::ImexArs343:
      return 2.8284;
    case TimeScheme::ImexArs443:
      return 1.5698;
  }
  return 0.0;
}

ExplicitIntegrator::ExplicitIntegrator(TimeScheme scheme, Eigen::Index rows, Eigen::Index cols,
                                       Rhs rhs, Constrain constrain)
    : scheme_(scheme),
      rhs_(std::move(rhs)),
      constrain_(std::move(constrain)),
      k1_(rows, cols),
      k2_(rows, cols),
      k3_(rows, cols),
      k4_(rows, cols),
      stage_(rows, cols) {}

void ExplicitIntegrator::eval(double t, const Fields& u, Fields& out) {
  rhs_(t, u, out);
  ++evaluations_;
}

void ExplicitIntegrator::step(double t, double dt, Fields& u) {
  switch (scheme_) {
    case TimeScheme::Euler:
      eval(t, u, k1_);
      u.noalias() += dt * k1_;
      constrain_(t + dt, u);
      return;
    case TimeScheme::SspRk3:
      eval(t, u, k1_);
      stage_.noalias() = u + dt * k1_;
      constrain_(t + dt, stage_);
      eval(t + dt, stage_, k2_);
      stage_ = 0.75 * u + 0.25 * (stage_ + dt * k2_);
      constrain_(t + 0.5 * dt, stage_);
      eval(t + 0.5 * dt, stage_, k3_);
      u = (1.0 / 3.0) * u + (2.0 / 3.0) * (stage_ + dt * k3_);
      constrain_(t + dt, u);
      return;
    case TimeScheme::ImexArs232:
    case TimeScheme::ImexArs343:
    case TimeScheme::ImexArs443:
      throw RunError("ExplicitIntegrator: " + time_scheme_name(scheme_) +
                     " is an IMEX scheme (core/time/imex_integrator)");
    case TimeScheme::Rk4:
      eval(t, u, k1_);
      stage_.noalias() = u + (0.5 * dt) * k1_;
      constrain_(t + 0.5 * dt, stage_);
      eval(t + 0.5 * dt, stage_, k2_);
      stage_.noalias() = u + (0.5 * dt) * k2_;
      constrain_(t + 0.5 * dt, stage_);
      eval(t + 0.5 * dt, stage_, k3_);
      stage_.noalias() = u + dt * k3_;
      constrain_(t + dt, stage_);
      eval(t + dt, stage_, k4_);
      u.noalias() += (dt / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
      constrain_(t + dt, u);
      return;
  }
}

}  // namespace meshfree
