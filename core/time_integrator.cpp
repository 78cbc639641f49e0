#include "core/time_integrator.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace meshfree {

TimeScheme time_scheme_from_name(const std::string& name) {
  if (name == "euler") return TimeScheme::Euler;
  if (name == "rk3") return TimeScheme::SspRk3;
  if (name == "rk4") return TimeScheme::Rk4;
  throw InputError("invalid parameter --scheme = " + name + ": must be euler, rk3 or rk4");
}

std::string time_scheme_name(TimeScheme s) {
  return s == TimeScheme::Euler ? "euler" : s == TimeScheme::SspRk3 ? "rk3" : "rk4";
}

double real_axis_limit(TimeScheme s) {
  return s == TimeScheme::Euler ? 2.0 : s == TimeScheme::SspRk3 ? 2.5127 : 2.7853;
}

double imaginary_axis_limit(TimeScheme s) {
  return s == TimeScheme::Euler ? 0.0 : s == TimeScheme::SspRk3 ? std::sqrt(3.0) : 2.8284;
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
