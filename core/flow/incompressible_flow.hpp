// Incompressible Navier-Stokes on collocated nodes (paper eq 8, SPEC §5) with the shared
// operators of any engine: an explicit Runge-Kutta predictor for advection, diffusion, body
// force and the old pressure gradient (or an IMEX one with the diffusion implicit), then the
// pressure correction (incremental projection, direct sparse solve by default, the paper's
// iteration as the alternative). Pressure is carried as p/rho. Optionally one active scalar
// (temperature) is advected and diffused in the same Runge-Kutta stages and drives a Boussinesq
// body force b (T - T_ref) (paper eqs 9-10). One code path for one and many processes: nodes is
// the partition's local set (the node set on one process), the operators, walls, background and
// state are the owned rows, products read the halo through ghosted vectors when there is one, the
// step limits are the whole operators' (power iterations over the processes) and the scalar's
// insertion is the rows' (core/boundary with the run's exchange). Without a partition the flow is
// one process owning every row. Invariant: after step() the velocity is divergence-free at the
// non-wall nodes (to solver accuracy, or to the iteration's tolerance).
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>

#include "core/boundary/boundary_conditions.hpp"
#include "core/flow/pressure_projection.hpp"
#include "core/time/time_integrator.hpp"
#include "core/time/time_loop.hpp"

namespace meshfree {

enum class PressureMode { Direct, Iterate };
// How a case chooses dt: Local re-chooses it every step from local_radii() (each node's own
// velocity); Bound keeps the case's speed bound in both directions at every node; Auto is
// Local on uniform nodes and Bound on graded ones (measured: on the Chebyshev cavity the
// local step, only 2-10 % above the bound's because the corner solution's rate dominates the
// radius there, settled into a bounded oscillation at the stability edge instead of a steady
// state).
enum class StepLimit { Auto, Local, Bound };
StepLimit step_limit_from_name(const std::string& name, const std::string& bound_name);
std::string step_limit_name(StepLimit s, const std::string& bound_name);
// Whether the limit re-chooses dt from the local velocity on this node set.
inline bool is_local_step_limit(StepLimit s, bool uniform_nodes) {
  return s == StepLimit::Local || (s == StepLimit::Auto && uniform_nodes);
}
// The pressure's wall condition: Zero imposes n.grad p = 0; Momentum imposes the normal
// component of the momentum equation at the wall node, n.grad p = n.(nu lap v - v.grad v + f)
// with the wall's own (one-sided) operators — the condition the exact pressure satisfies.
enum class WallPressure { Zero, Momentum };

struct FlowParams {
  double nu = 1.0;
  Eigen::Vector2d body_force = Eigen::Vector2d::Zero();  // uniform F
  TimeScheme scheme = TimeScheme::SspRk3;
  PressureMode pressure = PressureMode::Direct;
  WallPressure wall_pressure = WallPressure::Momentum;
  double gamma = 0.0;     // iterate: 0 selects dx^2 / (4 dt) (the paper's bound)
  double div_tol = 1e-8;  // iterate: stop when max |div v| falls below
  int max_iterations = 100000;
  // Hyperviscosity (off at 0): the momentum gets - c U h_i^3 (L L v)_i at non-wall nodes, a
  // fourth-order damping of the node-scale modes that RBF-FD advection on scattered nodes lets
  // grow (Fornberg & Flyer 2015, "Solving PDEs with radial basis functions"); it vanishes as
  // h^3 for a smooth flow. U: hyperviscosity_speed. Implicit with nu L in an IMEX scheme.
  double hyperviscosity = 0.0, hyperviscosity_speed = 1.0;
  // The projection's wall rows smoothed (off at 0; PressureProjection's wall_smoothing, the
  // steady rows' --wall-pressure-smoothing): n.G phi + beta h_i (D.G phi - L phi)_i = 0.
  // Direct projection on one process only.
  double projection_wall_smoothing = 0.0;
  // InputError on a value out of range, or on an iteration option set with --pressure direct.
  void validate() const;
};

// An active scalar T carried by the flow: dT/dt + v.grad T = diffusivity lap T, boundary values
// inserted by bc (Dirichlet and Neumann rows from the node tags; a distributed run's insertion
// has the owned rows), and a body force buoyancy (T - reference) on the momentum.
struct ActiveScalar {
  double diffusivity = 1.0;
  Eigen::Vector2d buoyancy = Eigen::Vector2d::Zero();
  double reference = 0.0;
  BoundaryInsertion* bc = nullptr;  // required; must outlive the flow
};

// A steady, divergence-free field V with nu lap V = grad P exactly (a Stokes solution known in
// closed form, e.g. a corner singularity) that the solver's state is measured from: the state
// is w = v - V, the convection uses the whole v = V + w and its gradient (V's exact one plus
// the operators' on w), and the viscous and pressure terms act on w (V balances its own).
// V may be singular at wall nodes (its value there is never used: the wall rows of w are
// imposed).
struct BackgroundFlow {
  Fields velocity;  // N x 2
  Fields gradient;  // N x 4: du/dx, du/dy, dv/dx, dv/dy
};

// Wall time spent in step(): the Runge-Kutta predictor and the pressure projection.
struct FlowTimings {
  double predictor = 0.0, projection = 0.0;  // seconds
};

class IncompressibleFlow {
 public:
  // walls: nodes with prescribed velocity (wall_velocity(i) gives it; used for every stage).
  // scalar: optional active scalar; the state then has a third column T.
  // background: optional; wall_velocity then gives the walls' w = v - V.
  // outflow: nodes of a pressure outflow: p = 0 there (phi = 0 rows), the velocity from the
  // momentum rows on their one-sided stencils and the projection's correction, like the
  // interior's (measured on the DFG channel: n.grad v = 0 inserted there instead diverged within
  // ten steps at any dt); with them no node is pinned, --pressure iterate is refused, and the flow
  // is one process's.
  IncompressibleFlow(const NodeSet& nodes, const Operators& ops, const std::vector<Index>& walls,
                     std::function<Eigen::Vector2d(Index)> wall_velocity, const FlowParams& params,
                     const ActiveScalar* scalar = nullptr,
                     const BackgroundFlow* background = nullptr,
                     const FlowPartition& partition = {}, const std::vector<Index>& outflow = {});

  // One time step; returns the pressure iterations used (0 for the direct solve).
  int step(double t, double dt);
  // The step limit from the operators' spectral radii for velocities up to vmax.
  double stable_dt(double safety, double vmax) const;
  // The spectral radii behind it (diffusion: nu rho(L) or the scalar's; advection: vmax
  // (rho(Dx) + rho(Dy)) plus the background flow's rate).
  StabilityRadii step_radii(double vmax) const;
  // The radii of the current state (the local CFL condition): advection max over non-wall
  // nodes of |u| rho(Dx) + |v| rho(Dy) (with the background flow's velocity added) plus the
  // background's rate, instead of one speed bound taken in both directions at every node.
  StabilityRadii local_radii() const;
  // The step limit of local_radii(), times safety.
  double local_stable_dt(double safety) const;

  // The state: columns u, v and, with an active scalar, T (N x 2 or N x 3); with a background
  // flow, u and v are w = v - V.
  Fields& velocity() { return v_; }
  const Fields& velocity() const { return v_; }
  const Eigen::VectorXd& pressure() const { return p_; }  // p / rho
  Eigen::VectorXd& pressure() { return p_; }
  double max_divergence() const { return projection_.max_divergence(v_); }
  const std::vector<Index>& walls() const { return walls_; }
  const FlowTimings& timings() const { return timings_; }
  // True when Dx, Dy and the Laplacian share a pattern and the predictor applies them in one pass.
  bool fused_predictor() const { return bundle_ != nullptr; }

 private:
  void rhs(const Fields& v, Fields& dvdt);                  // the predictor's right-hand side
  void add_hyperviscosity(const double* vd, Fields& dvdt);  // dvdt's start: - H v, or zero
  // With hyperviscosity: the step limit's radii of the projected operators (rho_dx_, rho_dy_ and
  // rho_projected_diffusion_).
  void projected_radii(const SparseMatrix& lap);
  void impose_walls(Fields& v) const;
  void smoothed_wall_target();  // wall_sp_ = beta h S p_old (and the target without momentum)
  void wall_normal_gradient();  // wall_gn_ from the momentum rows at the wall nodes
  // The values products read: v's (or one field's) owned rows and the halo's (fetched), if any.
  const double* with_halo(const Fields& v) const;
  const double* with_halo(const double* owned) const;
  const NodeSet& nodes_;
  const Operators& ops_;
  // Without a given partition: one process owning every row, no halo (the trivial case of the
  // one code path).
  ProcessGroup own_group_;
  DistributedBlock own_block_;
  FlowPartition partition_;
  std::unique_ptr<GhostedFields> ghosted_v_, ghosted_f_;  // when the rows read a halo
  std::vector<Index> walls_;
  std::vector<Index> interior_;  // the non-wall nodes
  std::function<Eigen::Vector2d(Index)> wall_velocity_;
  FlowParams params_;
  bool has_scalar_ = false;
  ActiveScalar scalar_;
  bool has_background_ = false;
  BackgroundFlow background_;
  PressureProjection projection_;
  std::unique_ptr<TimeStepper> integrator_;
  std::unique_ptr<OperatorBundle> bundle_;  // Dx, Dy, Laplacian when they share a pattern
  Fields v_, gx_, gy_, lap_;
  Eigen::VectorXd p_, px_, py_;
  SparseMatrix wall_dx_, wall_dy_;  // the gradient's rows at the wall nodes
  Fields wall_gx_, wall_gy_;
  Eigen::VectorXd vort_, wall_vx_, wall_vy_, wall_gn_;
  // The projection's wall smoothing rows times p_old (empty: no smoothing), which the wall rows'
  // target takes so that the new p meets the smoothed row (n.G p + beta h S p = n.a), not only
  // its increment.
  Eigen::VectorXd wall_sp_;
  FlowTimings timings_;
  // Hyperviscosity: c U h^3 per node (zero at walls; empty: off) and its products' work.
  Eigen::VectorXd hyper_scale_;
  SparseMatrix hyper_;  // IMEX: diag(c U h^3) L L off the walls
  double rho_projected_diffusion_ = 0.0;
  Fields hyper_lap_, hyper_work_;
  double background_rate_ = 0.0;  // max |grad V| (Frobenius) over non-wall nodes
  double rho_lap_ = 0.0, rho_scalar_ = 0.0, rho_dx_ = 0.0, rho_dy_ = 0.0, rho_div_grad_ = 0.0,
         min_dx_ = 0.0;
};

}  // namespace meshfree
