#include "core/flow/pressure_projection.hpp"

#include <cmath>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/parallel/petsc_session.hpp"
#include "core/solvers/global_columns.hpp"

namespace meshfree {

SparseMatrix wall_smoothing_rows(const NodeSet& nodes, const Operators& ops,
                                 const std::vector<Index>& walls, double beta) {
  if (beta <= 0.0) return {};
  const SparseMatrix& gx = ops.get(Op::Dx);
  const SparseMatrix& gy = ops.get(Op::Dy);
  SparseMatrix s =
      SparseMatrix(select_rows(gx, walls) * gx) + SparseMatrix(select_rows(gy, walls) * gy);
  s -= select_rows(ops.get(Op::Laplacian), walls);
  for (std::size_t k = 0; k < walls.size(); ++k)
    for (SparseMatrix::InnerIterator it(s, Index(k)); it; ++it)
      it.valueRef() *= beta * nodes.spacing(walls[k]);
  return s;
}

Eigen::SparseMatrix<double> pressure_matrix(const NodeSet& nodes, const Operators& ops,
                                            const std::vector<Index>& walls, Index pin,
                                            const std::vector<Index>& outflow,
                                            const SparseMatrix& wall_smoothing) {
  const SparseMatrix& gx = ops.get(Op::Dx);
  const SparseMatrix& gy = ops.get(Op::Dy);
  std::vector<Index> wall_slot(std::size_t(nodes.size()), -1);  // node -> its wall row
  for (std::size_t k = 0; k < walls.size(); ++k) wall_slot[std::size_t(walls[k])] = Index(k);
  std::vector<char> fixed(nodes.size(), 0);
  for (Index o : outflow) fixed[o] = 1;
  // P G: gradient rows kept at non-wall nodes only.
  SparseMatrix pgx = gx, pgy = gy;
  for (Index i = 0; i < nodes.size(); ++i)
    if (wall_slot[std::size_t(i)] >= 0) {
      for (SparseMatrix::InnerIterator it(pgx, i); it; ++it) it.valueRef() = 0.0;
      for (SparseMatrix::InnerIterator it(pgy, i); it; ++it) it.valueRef() = 0.0;
    }
  const SparseMatrix a = SparseMatrix(gx * pgx) + SparseMatrix(gy * pgy);
  std::vector<Eigen::Triplet<double>> t;
  for (Index i = 0; i < a.rows(); ++i) {
    if (i == pin || fixed[i]) {
      t.emplace_back(i, i, 1.0);
    } else if (wall_slot[std::size_t(i)] >= 0) {
      const Eigen::Vector3d& n = nodes.tag(i).normal;
      for (SparseMatrix::InnerIterator it(gx, i); it; ++it)
        t.emplace_back(i, it.col(), n[0] * it.value());
      for (SparseMatrix::InnerIterator it(gy, i); it; ++it)
        t.emplace_back(i, it.col(), n[1] * it.value());
      if (wall_smoothing.rows() > 0)
        for (SparseMatrix::InnerIterator it(wall_smoothing, wall_slot[std::size_t(i)]); it; ++it)
          t.emplace_back(i, it.col(), it.value());
    } else {
      for (SparseMatrix::InnerIterator it(a, i); it; ++it) t.emplace_back(i, it.col(), it.value());
    }
  }
  Eigen::SparseMatrix<double> m(a.rows(), a.cols());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

PressureProjection::PressureProjection(const NodeSet& nodes, const Operators& ops,
                                       const std::vector<Index>& walls, Index pin,
                                       const FlowPartition& partition,
                                       const std::vector<Index>& outflow, double wall_smoothing)
    : ops_(ops),
      partition_(partition),
      n_(ops.get(Op::Dx).rows()),  // the rows: every node, or the owned ones
      wall_(n_, 0),
      outflow_(n_, 0),
      pin_(outflow.empty() ? pin : -1),
      walls_(walls),
      has_outflow_(!outflow.empty()) {
  if (nodes.dim() != 2) throw InputError("PressureProjection: 2D node sets only");
  require_param(wall_smoothing >= 0.0 && std::isfinite(wall_smoothing),
                "the projection's wall smoothing", wall_smoothing, ">= 0");
  if (wall_smoothing > 0.0 && partition.split())
    throw InputError("PressureProjection: the smoothed wall rows run on one process only (yet)");
  wall_smoothing_ = wall_smoothing_rows(nodes, ops, walls, wall_smoothing);
  for (Index w : walls) wall_[w] = 1;
  for (Index o : outflow) {
    if (wall_[o]) throw InputError("PressureProjection: an outflow node is also a wall node");
    outflow_[o] = 1;
  }
  nodes_ = &nodes;
  if (partition_.has_halo()) {  // the divergence and the gradient read it
    ghosted_v_ = std::make_unique<GhostedFields>(*partition_.group, *partition_.block, 2);
    ghosted_f_ = std::make_unique<GhostedFields>(*partition_.group, *partition_.block, 1);
  }
  velocity_.resize(n_, 2);
  // The direct solve's factorisation and the iteration's wall rows: Eigen's sparse LU on one
  // process, PETSc's (MUMPS) and the gathered wall system when the rows are split.
  if (partition_.split()) {
    build_distributed();
    return;
  }
  const SparseMatrix& gx = ops.get(Op::Dx);
  const SparseMatrix& gy = ops.get(Op::Dy);
  Eigen::SparseMatrix<double> m =
      pressure_matrix(nodes, ops, walls, pin_, outflow, wall_smoothing_);
  if (!has_outflow_) {
    // The wall rows split into the wall-wall block (pin row: identity), factorised for the
    // iteration's exact elimination of the wall values, and the wall-to-interior part.
    std::vector<Index> slot(nodes.size(), -1);
    for (std::size_t k = 0; k < walls_.size(); ++k) slot[walls_[k]] = Index(k);
    std::vector<Eigen::Triplet<double>> ww, wi;
    for (std::size_t k = 0; k < walls_.size(); ++k) {
      const Index i = walls_[k];
      if (i == pin) {
        ww.emplace_back(Index(k), Index(k), 1.0);
        continue;
      }
      const Eigen::Vector3d& n = nodes.tag(i).normal;
      for (int c = 0; c < 2; ++c)
        for (SparseMatrix::InnerIterator it(c == 0 ? gx : gy, i); it; ++it) {
          if (slot[it.col()] >= 0)
            ww.emplace_back(Index(k), slot[it.col()], n[c] * it.value());
          else
            wi.emplace_back(Index(k), it.col(), n[c] * it.value());
        }
    }
    Eigen::SparseMatrix<double> mww(Index(walls_.size()), Index(walls_.size()));
    mww.setFromTriplets(ww.begin(), ww.end());
    mww.makeCompressed();
    wall_lu_.compute(mww);
    if (wall_lu_.info() != Eigen::Success)
      throw RunError("PressureProjection: the wall rows' block is singular");
    wall_rows_.resize(Index(walls_.size()), m.cols());
    wall_rows_.setFromTriplets(wi.begin(), wi.end());
    wall_rhs_.resize(Index(walls_.size()));
  }
  m.makeCompressed();
  lu_.analyzePattern(m);
  lu_.factorize(m);
  if (lu_.info() != Eigen::Success)
    throw RunError("PressureProjection: the pressure matrix D.P.G is singular (" +
                   lu_.lastErrorMessage() + ")");
  div_.resize(nodes.size());
  gx_.resize(nodes.size());
  gy_.resize(nodes.size());
}

PressureProjection::~PressureProjection() {
  if (ksp_) KSPDestroy(&ksp_);
}

void PressureProjection::build_distributed() {
  div_.resize(n_);
  gx_.resize(n_);
  gy_.resize(n_);
}

void PressureProjection::factorise_distributed() {
  const ProcessGroup& group = *partition_.group;
  const NodeSet& nodes = *nodes_;
  const SparseMatrix& gx = ops_.get(Op::Dx);
  const SparseMatrix& gy = ops_.get(Op::Dy);
  SparseMatrix pgx = gx, pgy = gy;  // P G: the gradient's rows at non-wall nodes only
  for (Index i : walls_) {
    for (SparseMatrix::InnerIterator it(pgx, i); it; ++it) it.valueRef() = 0.0;
    for (SparseMatrix::InnerIterator it(pgy, i); it; ++it) it.valueRef() = 0.0;
  }
  GlobalColumns columns(group, *partition_.block);
  std::vector<Index> interior;
  for (Index i = 0; i < n_; ++i)
    if (!wall_[i] && !outflow_[i] && i != pin_) interior.push_back(i);
  std::vector<Eigen::Triplet<double, int>> products, t;
  product_rows(columns.distributed(gx), columns.distributed(pgx), 1.0, interior, columns, products);
  product_rows(columns.distributed(gy), columns.distributed(pgy), 1.0, interior, columns, products);
  for (const auto& e : products) t.emplace_back(int(interior[e.row()]), e.col(), e.value());
  for (Index i = 0; i < n_; ++i)
    if (outflow_[i]) t.emplace_back(int(i), int(i), 1.0);
  for (Index i : walls_) {
    if (i == pin_) {
      t.emplace_back(int(i), int(i), 1.0);
      continue;
    }
    const Eigen::Vector3d& nrm = nodes.tag(i).normal;
    for (SparseMatrix::InnerIterator it(gx, i); it; ++it)
      t.emplace_back(int(i), it.col(), nrm[0] * it.value());
    for (SparseMatrix::InnerIterator it(gy, i); it; ++it)
      t.emplace_back(int(i), it.col(), nrm[1] * it.value());
  }
  SparseMatrix m(n_, columns.size());
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  a_ = std::make_unique<PetscMatrix>(group.comm, m, columns.first(), columns.global());
  rhs_ = std::make_unique<PetscVector>(group.comm, n_);
  sol_ = std::make_unique<PetscVector>(group.comm, n_);
  // A direct solve: MUMPS's parallel LU, factorised once here (-pressure_ options apply).
  PC pc = nullptr;
  petsc_check(KSPCreate(group.comm, &ksp_), "KSPCreate");
  petsc_check(KSPSetOptionsPrefix(ksp_, "pressure_"), "KSPSetOptionsPrefix");
  petsc_check(KSPSetOperators(ksp_, a_->mat(), a_->mat()), "KSPSetOperators");
  petsc_check(KSPSetType(ksp_, KSPPREONLY), "KSPSetType");
  petsc_check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  petsc_check(PCSetType(pc, PCLU), "PCSetType");
  petsc_check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
  petsc_check(KSPSetFromOptions(ksp_), "KSPSetFromOptions (-pressure_ options)");
  petsc_check(KSPSetUp(ksp_), "KSPSetUp (the pressure matrix D.P.G's factorisation)");
}

void PressureProjection::distributed_wall_insertion() {
  // The wall rows n.G phi = target as Neumann rows, the pinned node as phi = 0: the owned rows'
  // tags say so in a copy of the rows' node set.
  wall_nodes_ = std::make_unique<NodeSet>(*nodes_);
  NodeSet& tagged = *wall_nodes_;
  for (Index i = 0; i < n_; ++i) {
    BoundaryTag t = tagged.tag(i);
    t.kind = !wall_[i]   ? BoundaryKind::Interior
             : i == pin_ ? BoundaryKind::Dirichlet
                         : BoundaryKind::Neumann;
    t.value = 0.0;
    tagged.set_tag(i, t);
  }
  const SparseMatrix grad[] = {ops_.get(Op::Dx), ops_.get(Op::Dy)};
  wall_insertion_ = std::make_unique<BoundaryInsertion>(
      tagged, grad, block_exchange(*partition_.group, *partition_.block));
  phi_column_.resize(n_, 1);
  wall_data_ = Eigen::VectorXd::Zero(n_);
}

void PressureProjection::divergence_of(const Fields& v, Eigen::VectorXd& div) const {
  const double* vd = v.data();
  if (v.cols() != 2) {  // u, v of a state with a scalar column
    velocity_ = v.leftCols(2);
    vd = velocity_.data();
  }
  if (ghosted_v_) {
    ghosted_v_->assign(vd);
    vd = ghosted_v_->data();
  }
  div.resize(ops_.get(Op::Dx).rows());
  apply_component(ops_.get(Op::Dx), vd, 2, 0, div.data(), false);
  apply_component(ops_.get(Op::Dy), vd, 2, 1, div.data(), true);
}

void PressureProjection::gradient(const Eigen::VectorXd& f, Eigen::VectorXd& fx,
                                  Eigen::VectorXd& fy) const {
  const double* fd = f.data();
  if (ghosted_f_) {
    ghosted_f_->assign(fd);
    fd = ghosted_f_->data();
  }
  const Eigen::Map<const Eigen::VectorXd> all(fd, ops_.get(Op::Dx).cols());
  fx.noalias() = ops_.get(Op::Dx) * all;
  fy.noalias() = ops_.get(Op::Dy) * all;
}

void PressureProjection::divergence(const Fields& v) { divergence_of(v, div_); }

double PressureProjection::max_divergence(const Fields& v) const {
  Eigen::VectorXd d;
  divergence_of(v, d);
  double m = 0.0;
  for (Index i = 0; i < d.size(); ++i)
    if (!wall_[i] && !outflow_[i]) m = std::max(m, std::abs(d[i]));
  return partition_.max(m);
}

void PressureProjection::correct_velocity(Fields& v, double dt) {
  gradient(phi_, gx_, gy_);
  for (Index i = 0; i < div_.size(); ++i)
    if (!wall_[i]) {
      v(i, 0) -= dt * gx_[i];
      v(i, 1) -= dt * gy_[i];
    }
}

const Eigen::VectorXd& PressureProjection::project(Fields& v, double dt,
                                                   const Eigen::VectorXd* wall_normal_gradient) {
  divergence(v);
  for (Index i = 0; i < div_.size(); ++i) {
    if (i == pin_ || outflow_[i])
      div_[i] = 0.0;
    else if (wall_[i])
      div_[i] = wall_normal_gradient ? (*wall_normal_gradient)[i] : 0.0;
    else
      div_[i] /= dt;
  }
  if (partition_.split()) {
    if (!ksp_) factorise_distributed();
    rhs_->copy_from(div_);
    petsc_check(KSPSolve(ksp_, rhs_->vec(), sol_->vec()), "KSPSolve (the pressure projection)");
    phi_.resize(n_);
    sol_->copy_to(phi_);
  } else {
    phi_ = lu_.solve(div_);
  }
  correct_velocity(v, dt);
  return phi_;
}

void PressureProjection::wall_values(const Eigen::VectorXd* target) {
  if (partition_.split()) {
    if (!wall_insertion_) distributed_wall_insertion();
    for (Index i : walls_) wall_data_[i] = target && i != pin_ ? (*target)[i] : 0.0;
    phi_column_.col(0) = phi_;
    wall_insertion_->apply(phi_column_.col(0), wall_data_);
    phi_ = phi_column_.col(0);
    return;
  }
  wall_rhs_.noalias() = -(wall_rows_ * phi_);
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    const Index i = walls_[k];
    if (i == pin_)
      wall_rhs_[Index(k)] = 0.0;
    else if (target)
      wall_rhs_[Index(k)] += (*target)[i];
  }
  wall_phi_ = wall_lu_.solve(wall_rhs_);
  for (std::size_t k = 0; k < walls_.size(); ++k) phi_[walls_[k]] = wall_phi_[Index(k)];
}

int PressureProjection::iterate(Fields& v, Eigen::VectorXd& p, double dt, double gamma, double tol,
                                int max_iterations, const Eigen::VectorXd* wall_normal_gradient) {
  if (has_outflow_)
    throw InputError("the pressure iteration has no outflow rows: use --pressure direct");
  if (wall_smoothing_.rows() > 0)
    throw InputError("the pressure iteration has no smoothed wall rows: use --pressure direct");
  for (int k = 0; k < max_iterations; ++k) {
    divergence(v);
    double m = 0.0;
    for (Index i = 0; i < div_.size(); ++i) {
      if (wall_[i]) div_[i] = 0.0;
      m = std::max(m, std::abs(div_[i]));
    }
    m = partition_.max(m);
    if (m < tol) return k;

    // dp = -gamma div;  u <- u - dt grad(dp);  p <- p + dp  (SPEC §5: minus sign in step 2)
    phi_ = -gamma * div_;
    wall_values(k == 0 ? wall_normal_gradient : nullptr);
    correct_velocity(v, dt);
    p += phi_;
  }
  std::ostringstream msg;
  msg << "pressure iteration did not reach max|div v| < " << tol << " in " << max_iterations
      << " iterations (gamma = " << gamma << "); lower --gamma or raise --div-tol";
  throw RunError(msg.str());
}

}  // namespace meshfree
