// Explicit time integration of du/dt = F(t, u) for nodal fields (SPEC §5): forward Euler (the
// paper's), SSP-RK3 (Shu-Osher) and classical RK4, with the boundary values re-imposed after
// every stage. Forward Euler's stability region misses the imaginary axis, where the
// first-derivative operators' eigenvalues lie, so advection needs RK3 or RK4. Invariant: step()
// allocates nothing (all stage storage is made once).
#pragma once

#include <functional>
#include <string>

#include "core/fields.hpp"

namespace meshfree {

enum class TimeScheme { Euler, SspRk3, Rk4 };

TimeScheme time_scheme_from_name(const std::string& name);  // euler | rk3 | rk4
std::string time_scheme_name(TimeScheme s);

// Extent of the scheme's stability region along the negative real axis and the imaginary
// axis, in units of dt * |lambda|.
double real_axis_limit(TimeScheme s);
double imaginary_axis_limit(TimeScheme s);

class ExplicitIntegrator {
 public:
  using Rhs = std::function<void(double t, const Fields& u, Fields& dudt)>;
  using Constrain = std::function<void(double t, Fields& u)>;

  ExplicitIntegrator(TimeScheme scheme, Eigen::Index rows, Eigen::Index cols, Rhs rhs,
                     Constrain constrain);

  // Advances u from t to t + dt.
  void step(double t, double dt, Fields& u);
  TimeScheme scheme() const { return scheme_; }
  long evaluations() const { return evaluations_; }

 private:
  void eval(double t, const Fields& u, Fields& out);
  TimeScheme scheme_;
  Rhs rhs_;
  Constrain constrain_;
  Fields k1_, k2_, k3_, k4_, stage_;
  long evaluations_ = 0;
};

}  // namespace meshfree
