// Time integration of du/dt = F(t, u) for nodal fields (SPEC §5). TimeStepper is what the time
// loop drives; ExplicitIntegrator is forward Euler (the paper's), SSP-RK3 (Shu-Osher) or
// classical RK4, with the boundary values re-imposed after every stage; the IMEX schemes
// (diffusion implicit, advection explicit) are core/time/imex_integrator.hpp. Forward Euler's
// stability region misses the imaginary axis, where the first-derivative operators' eigenvalues
// lie, so advection needs RK3 or RK4. Invariant: step() allocates nothing (all stage storage is
// made once).
#pragma once

#include <functional>
#include <string>

#include "core/operators/fields.hpp"

namespace meshfree {

// ImexArs232, ImexArs343 and ImexArs443: Ascher, Ruuth & Spiteri (1997) IMEX Runge-Kutta
// schemes of order 2, 3 and 3, L-stable implicit part.
enum class TimeScheme { Euler, SspRk3, Rk4, ImexArs232, ImexArs443, ImexArs343 };

// euler | rk3 | rk4 | imex-ars232 | imex-ars343 | imex-ars443
TimeScheme time_scheme_from_name(const std::string& name);
std::string time_scheme_name(TimeScheme s);
inline bool is_imex(TimeScheme s) {
  return s == TimeScheme::ImexArs232 || s == TimeScheme::ImexArs343 || s == TimeScheme::ImexArs443;
}
// InputError unless s is explicit (for the drivers that have no implicit path).
void require_explicit_scheme(TimeScheme s, const std::string& case_name);

// Extent of the scheme's stability region along the negative real axis and the imaginary
// axis, in units of dt * |lambda|; for the IMEX schemes, that of their explicit part (the
// implicit part is L-stable).
double real_axis_limit(TimeScheme s);
double imaginary_axis_limit(TimeScheme s);

// One step of a time integrator: advances u from t to t + dt.
class TimeStepper {
 public:
  virtual ~TimeStepper() = default;
  virtual void step(double t, double dt, Fields& u) = 0;
  virtual long evaluations() const = 0;  // right-hand-side evaluations so far
};

class ExplicitIntegrator : public TimeStepper {
 public:
  using Rhs = std::function<void(double t, const Fields& u, Fields& dudt)>;
  using Constrain = std::function<void(double t, Fields& u)>;

  ExplicitIntegrator(TimeScheme scheme, Eigen::Index rows, Eigen::Index cols, Rhs rhs,
                     Constrain constrain);

  // Advances u from t to t + dt.
  void step(double t, double dt, Fields& u) override;
  TimeScheme scheme() const { return scheme_; }
  long evaluations() const override { return evaluations_; }

 private:
  void eval(double t, const Fields& u, Fields& out);
  TimeScheme scheme_;
  Rhs rhs_;
  Constrain constrain_;
  Fields k1_, k2_, k3_, k4_, stage_;
  long evaluations_ = 0;
};

}  // namespace meshfree
