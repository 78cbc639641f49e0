// Acceleration of a march to steady state by reduced-rank extrapolation (RRE; Mesina 1977,
// Smith, Ford & Sidi 1987, SIAM Rev. 29, 199). Near the steady state u_inf the march is
// linear, u_k - u_inf = sum_m a_m r_m^k phi_m for snapshots u_k taken T apart, so a
// combination s = sum_j g_j u_j with sum_j g_j = 1 that annihilates the differences
// d_j = u_(j+1) - u_j removes the slowest modes: g minimises |sum_j g_j d_j| over the last
// `window` differences (which removes window - 1 modes). The jump is taken only when that
// minimised residual is a small fraction of the latest difference (the modes are captured);
// the march then continues from the extrapolated state, so the steady-state test, and the
// state a run ends on, are unchanged: extrapolation only shortens the way there. A jump after
// which the march's rate of change is higher one interval later than at the jump is undone
// and extrapolation is switched off for the rest of the run. On several processes each holds
// its own rows of the state: the norms are summed over the processes, and the least squares
// are one tall-skinny QR (each process's R of its rows, stacked on every process and solved
// there by the same complete orthogonal decomposition), so every process takes the same jump.
#pragma once

#include <mpi.h>

#include <Eigen/Dense>
#include <deque>

namespace meshfree {

struct ExtrapolationParams {
  double interval = 0.0;       // time between snapshots; 0 = off
  int window = 6;              // differences combined: removes window - 1 slow modes at once
  double max_residual = 0.05;  // accept when |sum g_j d_j| <= this * |d_last|
  double max_weight =
      1e3;  // and sum |g_j| below this (snapshot rounding amplified at most so much)
  void validate() const;
};

class SteadyStateExtrapolation {
 public:
  // comm: the processes that hold the state's rows (each its own); MPI_COMM_SELF for one.
  explicit SteadyStateExtrapolation(const ExtrapolationParams& params,
                                    MPI_Comm comm = MPI_COMM_SELF);

  bool enabled() const { return params_.interval > 0.0 && !off_; }
  // True when t has reached the next snapshot time.
  bool due(double t) const { return enabled() && t >= next_; }
  enum class Action { None, Jumped, Undone };
  // Records the state at time t and the march's current rate of change (call when due; on
  // several processes collective, with this process's rows and the common rate).
  // Jumped: state now holds the extrapolated state (the history restarts from it); Undone:
  // the previous jump made things worse, state holds the state from before it.
  Action offer(double t, Eigen::VectorXd& state, double rate);
  int jumps() const { return jumps_; }
  double last_residual() const { return residual_; }  // |sum g_j d_j| / |d_last| of the last try

  // Everything offer() depends on, for checkpoints: a restored object continues exactly (the
  // snapshots are this process's rows).
  struct State {
    double next = 0.0, residual = 1.0, rate_at_jump = 0.0;
    int jumps = 0;
    bool checking = false, off = false;
    Eigen::MatrixXd snapshots;  // one column per snapshot, oldest first
    Eigen::VectorXd before_jump;
  };
  State state() const;
  void set_state(const State& s);

 private:
  // The global 2-norm of a vector whose rows are spread over the processes.
  double norm(const Eigen::VectorXd& local) const;
  // The h minimising |e h + b| over all processes' rows (e: this process's rows).
  Eigen::VectorXd least_squares(const Eigen::MatrixXd& e, const Eigen::VectorXd& b) const;

  ExtrapolationParams params_;
  MPI_Comm comm_;
  double next_;
  std::deque<Eigen::VectorXd> snapshots_;
  double residual_ = 1.0;
  int jumps_ = 0;
  bool checking_ = false, off_ = false;
  double rate_at_jump_ = 0.0;
  Eigen::VectorXd before_jump_;
};

}  // namespace meshfree
