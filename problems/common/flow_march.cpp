#include "problems/common/flow_march.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/common/progress_display.hpp"
#include "core/operators/rbf_interpolation.hpp"
#include "core/time/time_loop.hpp"
#include "output/checkpoint.hpp"
#include "problems/common/march_agreement.hpp"

namespace meshfree {

namespace {

void to_state(const IncompressibleFlow& flow, Eigen::VectorXd& x) {
  const Index n = flow.velocity().rows();
  x.segment(0, n) = flow.velocity().col(0);
  x.segment(n, n) = flow.velocity().col(1);
  x.segment(2 * n, n) = flow.pressure();
}

}  // namespace

void disturb_wake(const FlowDomain& d, int part, double length, double amplitude,
                  Eigen::VectorXd& x) {
  const Index n = d.nodes.size();
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  long count = 0;
  for (Index i = 0; i < n; ++i)
    if (d.nodes.tag(i).part == part) {
      centre += d.nodes.point(i);
      ++count;
    }
  if (count == 0 || amplitude == 0.0) return;
  centre /= double(count);
  const Eigen::Vector2d at = centre + Eigen::Vector2d(length, 0.0);
  std::vector<char> fixed(std::size_t(n), 0);
  for (Index i : d.walls) fixed[std::size_t(i)] = 1;
  for (Index i = 0; i < n; ++i)
    if (!fixed[std::size_t(i)])
      x[n + i] += amplitude * d.speed *
                  std::exp(-(d.nodes.point(i) - at).squaredNorm() / (length * length));
}

void march_flow(const FlowDomain& d, const Operators& ops, const FlowMarchParams& p,
                Eigen::VectorXd& x, const FrameWriter& on_frame,
                const CheckpointWriter& on_checkpoint, FlowMarchRecord& r) {
  const Index n = d.nodes.size();
  FlowParams fp;
  fp.nu = p.nu;
  fp.scheme = p.scheme;
  fp.hyperviscosity = p.hyperviscosity;
  fp.hyperviscosity_speed = d.speed;
  fp.projection_wall_smoothing = p.wall_smoothing;
  IncompressibleFlow flow(
      d.nodes, ops, d.walls, [&d](Index i) { return d.wall_velocity[static_cast<std::size_t>(i)]; },
      fp, nullptr, nullptr, {}, d.outflow);
  flow.velocity().col(0) = x.segment(0, n);
  flow.velocity().col(1) = x.segment(n, n);
  flow.pressure() = x.segment(2 * n, n);
  r.limit = flow.stable_dt(1.0, p.speed_bound);
  const double dt0 = p.dt > 0.0 ? p.dt : p.safety * r.limit;
  r.steps = std::max(1L, long(std::ceil(p.t_end / dt0 - 1e-9)));
  r.dt = p.t_end / double(r.steps);
  if (p.first_step > 0 && (p.first_step >= r.steps || std::size_t(p.first_step) != r.t.size() ||
                           r.t.back() != double(p.first_step) * r.dt))
    throw InputError("invalid parameter --restart: its " + std::to_string(p.first_step) +
                     " steps are not the first steps of this run (" + std::to_string(r.steps) +
                     " steps of " + std::to_string(r.dt) + ")");
  if (p.dt > 0.0 && r.dt > r.limit)
    std::printf(
        "flow: --dt %.4g is above the explicit step limit %.4g at speed %.3g (estimated "
        "from the operators' spectral radii); the march may diverge\n",
        r.dt, r.limit, p.speed_bound);
  std::printf("flow: %ld steps of dt = %.6g to t = %.6g (%s; limit %.4g)\n", r.steps, r.dt, p.t_end,
              time_scheme_name(p.scheme).c_str(), r.limit);
  std::fflush(stdout);
  std::optional<PartTraction> traction;
  if (p.force_part >= 0) traction.emplace(d, p.force_part, ops);
  SparseMatrix probes;
  if (p.probes.cols() >= 2) probes = rbf_interpolation_matrix(d.nodes, p.probes.leftCols(2), 3);
  Eigen::VectorXd at(2);
  r.t.reserve(std::size_t(r.steps));
  r.drag.reserve(std::size_t(r.steps));
  r.lift.reserve(std::size_t(r.steps));
  r.delta_p.reserve(std::size_t(r.steps));
  const std::vector<std::string> names{"u", "v"};
  const double bound = 100.0 * std::max(p.speed_bound, 1e-300);
  const long frame_every = p.frames > 0 ? std::max(1L, r.steps / p.frames) : 0;
  CheckpointSchedule checkpoints(p.checkpoint_interval, double(p.first_step) * r.dt, p.t_end);
  ProgressDisplay progress("flow", double(p.first_step) * r.dt, p.t_end);
  long k = p.first_step;
  double t = double(k) * r.dt;
  // Built once: a std::function made per step would allocate its captures.
  const std::function<void()> check = [&] {
    check_fields(flow.velocity(), d.nodes, names, k, t, bound,
                 "lower --dt (or --safety), or refine the nodes");
  };
  const std::function<int(int)> one_process;
  while (k < r.steps) {
    ++k;
    t = double(k) * r.dt;
    flow.step(t - r.dt, r.dt);
    const bool interrupted = checked_step(check, one_process, k, t);
    const Eigen::Vector2d f =
        traction
            ? traction->force(flow.velocity().col(0), flow.velocity().col(1), flow.pressure(), p.nu)
            : Eigen::Vector2d(NAN, NAN);
    double dp = NAN;
    if (probes.rows() == 2) {
      at.noalias() = probes * flow.pressure();
      dp = at[0] - at[1];
    }
    r.t.push_back(t);
    r.drag.push_back(f.x());
    r.lift.push_back(f.y());
    r.delta_p.push_back(dp);
    progress.update(t, k);
    const bool last = k == r.steps;
    if (on_frame && ((frame_every > 0 && k % frame_every == 0) || last || interrupted)) {
      to_state(flow, x);
      on_frame(t, x);
    }
    if (on_checkpoint && !last && (checkpoints.due(t) || interrupted)) {
      to_state(flow, x);
      on_checkpoint(t, k, x, r);
    }
    if (interrupted) throw_interrupted("the flow's time loop", k, t);
  }
  to_state(flow, x);
  r.max_divergence = flow.max_divergence();
  r.timings = flow.timings();
}

}  // namespace meshfree
