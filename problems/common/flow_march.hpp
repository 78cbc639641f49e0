// The unsteady flow on a FlowDomain: core/flow/incompressible_flow's projection march (SPEC §5:
// a Runge-Kutta predictor with hyperviscosity, explicit or IMEX with nu L and the hyperviscosity
// implicit, then the pressure correction by the factorised D.P.G, its wall rows smoothed) with
// the domain's rows — walls and inflows fix the velocity,
// an outflow is a pressure outlet (p = 0) — in equal steps of dt from a given state to t_end. After
// every step: the fields checked (a diverging run stops naming the step), the force on a part
// (PartTraction) and the pressure difference between two probes recorded. Allocates nothing
// per step beyond the records' growth.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/flow/incompressible_flow.hpp"
#include "problems/common/flow_domain.hpp"

namespace meshfree {

struct FlowMarchParams {
  double nu = 1e-3;
  double t_end = 0.0;
  double dt = 0.0;  // 0: safety times the explicit step limit at the speed bound
  double safety = 0.8;
  TimeScheme scheme = TimeScheme::SspRk3;
  int force_part = -1;                 // the part whose force is recorded (-1: none)
  Eigen::Matrix2Xd probes;             // the first two columns: delta_p = p(first) - p(second)
  double hyperviscosity = 1.0 / 16.0;  // FlowParams' c (U: the domain's speed)
  double wall_smoothing = 1.0;         // FlowParams' projection_wall_smoothing
  double speed_bound = 0.0;            // the step limit's speed and the divergence check's scale
  int frames = 0;                      // on_frame calls at equal intervals (and at t_end)
  // A restart: x is the state after this many steps of dt, the record holds them (0: a new run).
  long first_step = 0;
  double checkpoint_interval = 0.0;  // on_checkpoint every interval of t (0: none)
};

// The state as [u; v; p], N each (the steady solver's layout).
using FrameWriter = std::function<void(double t, const Eigen::VectorXd& x)>;
struct FlowMarchRecord;
// A checkpoint of the march after `step` steps: the state and the record so far.
using CheckpointWriter =
    std::function<void(double t, long step, const Eigen::VectorXd& x, const FlowMarchRecord& r)>;

struct FlowMarchRecord {
  std::vector<double> t, drag, lift, delta_p;
  long steps = 0;
  double dt = 0.0, limit = 0.0;  // the step, and the explicit limit at the speed bound
  double max_divergence = 0.0;   // at the last step (non-wall nodes)
  FlowTimings timings;
};

// A steady state behind a symmetric body is a fixed point of the march too (an unstable one
// where the flow sheds vortices): v raised by amplitude times the domain's speed in a Gaussian of
// radius length, one length behind the centre of the part's nodes (off the walls), sets the
// shedding off within a few periods.
void disturb_wake(const FlowDomain& d, int part, double length, double amplitude,
                  Eigen::VectorXd& x);

// Marches x (in: the initial state, out: the state at t_end). Interrupted (SIGINT/SIGTERM)
// after the step under way, after a last frame; RunError when the fields diverge.
// r: in, the record of a restart's first steps (empty for a new run); out, the record so far,
// also when the march throws (a diverged or interrupted run keeps it). The steps are equal,
// t_end / ceil(t_end / dt); on_checkpoint runs at the interval's times and at an interruption,
// before the throw.
void march_flow(const FlowDomain& d, const Operators& ops, const FlowMarchParams& p,
                Eigen::VectorXd& x, const FrameWriter& on_frame,
                const CheckpointWriter& on_checkpoint, FlowMarchRecord& r);

}  // namespace meshfree
