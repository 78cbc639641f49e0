#include "core/time/steady_state_extrapolation.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"

namespace meshfree {

void ExtrapolationParams::validate() const {
  require_param(interval >= 0.0 && std::isfinite(interval), "--extrapolation-interval", interval,
                ">= 0 (0: off)");
  require_param(window >= 2 && window <= 20, "--extrapolation-window", window,
                "an integer in [2, 20]");
  require_param(max_residual > 0.0 && max_residual < 1.0, "extrapolation max residual",
                max_residual, "in (0, 1)");
  require_param(max_weight > 1.0, "extrapolation max weight", max_weight, "> 1");
}

SteadyStateExtrapolation::SteadyStateExtrapolation(const ExtrapolationParams& params, MPI_Comm comm)
    : params_(params), comm_(comm), next_(params.interval) {
  params_.validate();
}

double SteadyStateExtrapolation::norm(const Eigen::VectorXd& local) const {
  double sq = local.squaredNorm(), total = sq;
  MPI_Allreduce(&sq, &total, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return std::sqrt(total);
}

Eigen::VectorXd SteadyStateExtrapolation::least_squares(const Eigen::MatrixXd& e,
                                                        const Eigen::VectorXd& b) const {
  // Tall-skinny QR: |e h + b|^2 = |R h + Q^T b|^2 + (a constant) with e = Q R on this process's
  // rows, so the stacked [R, Q^T b] of all processes (zero rows where a process has fewer rows
  // than columns) has the whole system's minimiser.
  const Eigen::Index c = e.cols(), rows = std::min(e.rows(), c);
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(c, c + 1);
  if (rows > 0) {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(e);
    block.topLeftCorner(rows, c) = qr.matrixQR().topRows(rows).triangularView<Eigen::Upper>();
    block.col(c).head(rows) = (qr.householderQ().transpose() * b).head(rows);
  }
  int size = 1;
  MPI_Comm_size(comm_, &size);
  const Eigen::MatrixXd mine = block.transpose();  // column r: row r of [R, Q^T b]
  Eigen::MatrixXd gathered(c + 1, c * size);
  MPI_Allgather(mine.data(), int(mine.size()), MPI_DOUBLE, gathered.data(), int(mine.size()),
                MPI_DOUBLE, comm_);
  const Eigen::MatrixXd all = gathered.transpose();  // the processes' blocks, stacked in rank order
  return all.leftCols(c).completeOrthogonalDecomposition().solve(-all.col(c));
}

SteadyStateExtrapolation::State SteadyStateExtrapolation::state() const {
  State s{next_, residual_, rate_at_jump_, jumps_, checking_, off_, {}, before_jump_};
  if (!snapshots_.empty()) {
    s.snapshots.resize(snapshots_.front().size(), static_cast<Eigen::Index>(snapshots_.size()));
    for (std::size_t j = 0; j < snapshots_.size(); ++j)
      s.snapshots.col(static_cast<Eigen::Index>(j)) = snapshots_[j];
  }
  return s;
}

void SteadyStateExtrapolation::set_state(const State& s) {
  next_ = s.next;
  residual_ = s.residual;
  rate_at_jump_ = s.rate_at_jump;
  jumps_ = s.jumps;
  checking_ = s.checking;
  off_ = s.off;
  before_jump_ = s.before_jump;
  snapshots_.clear();
  for (Eigen::Index j = 0; j < s.snapshots.cols(); ++j) snapshots_.push_back(s.snapshots.col(j));
}

SteadyStateExtrapolation::Action SteadyStateExtrapolation::offer(double t, Eigen::VectorXd& state,
                                                                 double rate) {
  next_ = t + params_.interval;
  if (checking_) {
    checking_ = false;
    if (!(rate < rate_at_jump_)) {
      state = before_jump_;
      off_ = true;
      snapshots_.clear();
      return Action::Undone;
    }
  }
  snapshots_.push_back(state);
  const std::size_t k = std::size_t(params_.window);
  if (snapshots_.size() > k + 1) snapshots_.pop_front();
  if (snapshots_.size() < k + 1) return Action::None;
  // d_j = u_(j+1) - u_j, j = 0..k-1; minimise |D g| subject to sum g = 1. With
  // g_(k-1) = 1 - sum of the others: min |d_(k-1) + E h|, E_j = d_j - d_(k-1), solved by a
  // complete orthogonal decomposition of the stacked R (minimum-norm h when the modes are
  // fewer than k - 1).
  const Eigen::Index n = state.size(), kk = Eigen::Index(k);
  Eigen::MatrixXd d(n, kk);
  for (std::size_t j = 0; j < k; ++j) d.col(Eigen::Index(j)) = snapshots_[j + 1] - snapshots_[j];
  const double last = norm(d.col(kk - 1));
  if (!(last > 0.0)) return Action::None;
  const Eigen::MatrixXd e = d.leftCols(kk - 1).colwise() - d.col(kk - 1);
  const Eigen::VectorXd h = least_squares(e, d.col(kk - 1));
  Eigen::VectorXd g(kk);
  g.head(kk - 1) = h;
  g[kk - 1] = 1.0 - h.sum();
  const Eigen::VectorXd dg = d * g;
  residual_ = norm(dg) / last;
  if (!(residual_ <= params_.max_residual) || g.cwiseAbs().sum() > params_.max_weight)
    return Action::None;
  // s = sum_j g_j u_(j+1) = u_0 + sum_j (sum_(i>j) g_i) d_j + D g.
  before_jump_ = state;
  rate_at_jump_ = rate;
  checking_ = true;
  state = snapshots_[0];
  double tail = 1.0;
  for (std::size_t j = 0; j < k; ++j) {
    tail -= g[Eigen::Index(j)];
    state += tail * d.col(Eigen::Index(j));
  }
  state += dg;  // one snapshot further: sum_j g_j u_(j+1)
  ++jumps_;
  snapshots_.clear();
  snapshots_.push_back(state);
  return Action::Jumped;
}

}  // namespace meshfree
