#include "core/flow/steady_flow_system.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/solvers/global_columns.hpp"

namespace meshfree {

namespace {

// Adds scale * (row r of m) to the sink, columns shifted by offset.
template <class Sink>
inline void add_row(Sink& sink, const SparseMatrix& m, Index r, Index offset, double scale) {
  for (SparseMatrix::InnerIterator it(m, r); it; ++it) sink(offset + it.col(), scale * it.value());
}

struct ColumnCollector {
  std::vector<int>* cols;
  void operator()(Index c, double) { cols->push_back(int(c)); }
};

struct ValueAccumulator {
  const int* slot;  // column -> position in the row's values
  double* values;
  void operator()(Index c, double v) { values[slot[c]] += v; }
};

}  // namespace

SteadyFlowSystem::SteadyFlowSystem(const NodeSet& nodes, const Operators& ops,
                                   const std::vector<Index>& walls,
                                   std::function<Eigen::Vector2d(Index)> wall_velocity,
                                   const FlowParams& params, const ActiveScalar* scalar,
                                   const BackgroundFlow* background, const FlowPartition& partition,
                                   const std::vector<Index>& outflow)
    : nodes_(nodes),
      ops_(ops),
      partition_(partition),
      split_(partition.split()),
      fields_(scalar ? 4 : 3),
      has_scalar_(scalar != nullptr),
      has_background_(background != nullptr),
      momentum_walls_(params.wall_pressure == WallPressure::Momentum),
      nu_(params.nu),
      force_(params.body_force) {
  params.validate();
  if (nodes.dim() != 2) throw InputError("SteadyFlowSystem: 2D node sets only");
  if (split_ && partition.group == nullptr)
    throw RunError("SteadyFlowSystem: a split partition needs its process group");
  n_ = split_ ? partition.block->owned_count() : nodes.size();
  ncol_ = split_ ? partition.block->column_count() : n_;
  jcol_ = ncol_;
  // As IncompressibleFlow's projection; an outflow (on any process) fixes the pressure's level
  // instead.
  const bool any_outflow = partition.max(outflow.empty() ? 0.0 : 1.0) > 0.0;
  pin_ = any_outflow ? -1 : pinned_wall(partition, walls);
  kind_.assign(n_, Row::Interior);
  wall_slot_.assign(n_, -1);
  wall_u_ = Eigen::VectorXd::Zero(n_);
  wall_v_ = Eigen::VectorXd::Zero(n_);
  normal_ = Eigen::Matrix<double, Eigen::Dynamic, 2>::Zero(n_, 2);
  std::vector<Index> momentum_rows;
  for (Index i : walls) {
    const BoundaryTag& tag = nodes.tag(i);
    const Eigen::Vector2d w = wall_velocity(i);
    wall_u_[i] = w[0];
    wall_v_[i] = w[1];
    normal_(i, 0) = tag.normal[0];
    normal_(i, 1) = tag.normal[1];
    const bool corner = std::popcount(unsigned(tag.sides)) > 1;
    if (i == pin_)
      kind_[i] = Row::Pin;
    else if (momentum_walls_ && !corner)
      kind_[i] = Row::WallMomentum;
    else
      kind_[i] = Row::Wall;
    if (kind_[i] == Row::WallMomentum) {
      wall_slot_[i] = Index(momentum_rows.size());
      momentum_rows.push_back(i);
    }
  }
  for (Index i : outflow) {
    if (kind_[i] != Row::Interior)
      throw InputError("SteadyFlowSystem: node " + std::to_string(i) + " is a wall and an outflow");
    kind_[i] = Row::Outflow;
    normal_(i, 0) = nodes.tag(i).normal[0];
    normal_(i, 1) = nodes.tag(i).normal[1];
  }
  dx_ = &ops.get(Op::Dx);
  dy_ = &ops.get(Op::Dy);
  lap_ = &ops.get(Op::Laplacian);  // throws now, naming the operator, if it was not built
  for (const SparseMatrix* m : {dx_, dy_, lap_})
    if (m->rows() != n_ || m->cols() != ncol_)
      throw RunError("SteadyFlowSystem: the operators are not the rows' (" + std::to_string(n_) +
                     " x " + std::to_string(ncol_) + ")");
  const SparseMatrix& dx = *dx_;
  const SparseMatrix& dy = *dy_;
  momentum_rows_ = momentum_rows;
  if (split_) {
    wdx_ = select_rows(dx, momentum_rows);
    wdy_ = select_rows(dy, momentum_rows);
    distributed_products({});
  } else {
    const SparseMatrix wdx = select_rows(dx, momentum_rows), wdy = select_rows(dy, momentum_rows);
    wxx_ = wdx * dx;
    wxy_ = wdx * dy;
    wyx_ = wdy * dx;
    wyy_ = wdy * dy;
  }
  if (has_background_) {
    if (background->velocity.rows() != n_ || background->velocity.cols() != 2 ||
        background->gradient.rows() != n_ || background->gradient.cols() != 4)
      throw InputError(
          "SteadyFlowSystem: the background flow must be N x 2 (velocity) and N x 4 (gradient)");
    background_.velocity =
        background->velocity.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
    background_.gradient =
        background->gradient.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
  } else {
    background_.velocity = Fields::Zero(n_, 2);
    background_.gradient = Fields::Zero(n_, 4);
  }
  if (has_scalar_) {
    if (scalar->bc == nullptr)
      throw InputError("SteadyFlowSystem: the active scalar needs its boundary insertion");
    kappa_ = scalar->diffusivity;
    buoyancy_ = scalar->buoyancy;
    t_ref_ = scalar->reference;
    scalar_kind_.assign(n_, ScalarRow::Interior);
    neumann_slot_.assign(n_, -1);
    // The rows' conditions and the Neumann rows' n.grad (owned rows x columns when split).
    for (Index i : scalar->bc->dirichlet()) scalar_kind_[i] = ScalarRow::Dirichlet;
    const std::vector<Index>& neu = scalar->bc->neumann();
    neumann_rows_ = scalar->bc->neumann_rows();
    scalar_value_ = scalar->bc->tag_values();
    for (std::size_t k = 0; k < neu.size(); ++k) {
      scalar_kind_[neu[k]] = ScalarRow::Neumann;
      neumann_slot_[neu[k]] = Index(k);
    }
    if (neumann_rows_.rows() > 0 && neumann_rows_.cols() != ncol_)
      throw RunError("SteadyFlowSystem: the Neumann rows do not have the operators' columns");
  }
  for (Eigen::VectorXd* w :
       {&ut_, &vt_, &gux_, &guy_, &gvx_, &gvy_, &gtx_, &gty_, &lu_, &lv_, &lt_, &px_, &py_})
    *w = Eigen::VectorXd::Zero(n_);
  if (split_) {
    ghosted_state_ = std::make_unique<GhostedFields>(*partition.group, *partition.block, fields_);
    ghosted_vorticity_ = std::make_unique<GhostedFields>(*partition.group, *partition.block, 1);
    for (Eigen::VectorXd* w : {&uc_, &vc_, &pc_, &tc_}) *w = Eigen::VectorXd::Zero(ncol_);
    vort_ = Eigen::VectorXd::Zero(n_);
  }
  build_pattern();
}

void SteadyFlowSystem::distributed_products(const std::vector<Index>& smoothing_rows) {
  // The products of the distributed Dx and Dy at the wall rows (and D.G at the smoothing's rows),
  // in Jacobian node columns: the operators' columns, then the halo's stencil members the
  // products reach.
  GlobalColumns columns(*partition_.group, *partition_.block);
  const PetscMatrix dx = columns.distributed(*dx_), dy = columns.distributed(*dy_);
  const PetscMatrix* factor[2] = {&dx, &dy};
  SparseMatrix* product[2][2] = {{&wxx_, &wxy_}, {&wyx_, &wyy_}};
  std::vector<Eigen::Triplet<double, int>> entries[2][2], dg;
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c)
      product_rows(*factor[a], *factor[c], 1.0, momentum_rows_, columns, entries[a][c]);
  product_rows(dx, dx, 1.0, smoothing_rows, columns, dg);
  product_rows(dy, dy, 1.0, smoothing_rows, columns, dg);
  jcol_ = columns.size();
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      product[a][c]->resize(Index(momentum_rows_.size()), jcol_);
      product[a][c]->setFromTriplets(entries[a][c].begin(), entries[a][c].end());
    }
  if (!smoothing_rows.empty()) {  // D.G - L at the smoothing's rows (rows of the node order)
    for (auto& t : dg)
      t = Eigen::Triplet<double, int>(int(smoothing_rows[t.row()]), t.col(), t.value());
    for (Index i : smoothing_rows)
      for (SparseMatrix::InnerIterator it(*lap_, i); it; ++it)
        dg.emplace_back(int(i), int(it.col()), -it.value());
    smoothing_.resize(n_, jcol_);
    smoothing_.setFromTriplets(dg.begin(), dg.end());
  }
  // The unknowns' global numbering: process r's rows are its nodes' [u; v; p], so field f of
  // global node m (owned by r) is fields * offset[r] + f * count[r] + (m - offset[r]).
  const std::vector<PetscInt>& offset = columns.offsets();
  first_row_ = PetscInt(fields_) * columns.first();
  global_columns_.resize(std::size_t(fields_ * jcol_));
  for (Index c = 0; c < jcol_; ++c) {
    const PetscInt m = columns.global()[c];
    const int r = columns.owner(m);
    const PetscInt count = offset[r + 1] - offset[r];
    for (int f = 0; f < fields_; ++f)
      global_columns_[std::size_t(f * jcol_ + c)] =
          PetscInt(fields_) * offset[r] + f * count + (m - offset[r]);
  }
}

void SteadyFlowSystem::set_pressure_stabilisation(double alpha, double speed, double beta) {
  require_param(alpha >= 0.0 && std::isfinite(alpha), "--pressure-stabilisation", alpha, ">= 0");
  require_param(beta >= 0.0 && std::isfinite(beta), "--wall-pressure-smoothing", beta, ">= 0");
  require_param(speed > 0.0 && std::isfinite(speed), "the stabilisation's reference speed", speed,
                "> 0");
  stab_alpha_ = alpha;
  stab_speed_ = speed;
  wall_smoothing_ = alpha > 0.0 ? beta : 0.0;
  smoothing_.resize(0, 0);
  std::vector<Index> rows;
  for (Index i = 0; i < n_; ++i)
    if (smoothed_row(i)) rows.push_back(i);
  if (split_) {  // collective: every process takes its products, their columns extended
    distributed_products(alpha > 0.0 ? rows : std::vector<Index>{});
    if (alpha > 0.0) {
      ghosted_gradient_ = std::make_unique<GhostedFields>(*partition_.group, *partition_.block, 2);
      smoothed_p_ = Eigen::VectorXd::Zero(n_);
    }
  } else if (alpha > 0.0) {
    const SparseMatrix& dx = *dx_;
    const SparseMatrix& dy = *dy_;
    const SparseMatrix dxx = dx * dx, dyy = dy * dy;
    smoothing_ = dxx + dyy;
    smoothing_ -= *lap_;
    for (Index i = 0; i < n_; ++i)
      if (!smoothed_row(i))
        for (SparseMatrix::InnerIterator it(smoothing_, i); it; ++it) it.valueRef() = 0.0;
    smoothing_.prune(0.0);
    smoothed_p_ = Eigen::VectorXd::Zero(n_);
  }
  update_stabilisation();
  build_pattern();
}

void SteadyFlowSystem::update_stabilisation() {
  if (stab_alpha_ <= 0.0) {
    tau_.resize(0);
    return;
  }
  tau_.resize(n_);
  for (Index i = 0; i < n_; ++i) {
    const double h = nodes_.spacing(i);
    tau_[i] = stab_alpha_ / (2.0 * stab_speed_ / h + 4.0 * nu_ / (h * h));
  }
}

void SteadyFlowSystem::set_residual_scales(double velocity, double momentum, double scalar) {
  require_param(velocity > 0.0 && momentum > 0.0 && scalar > 0.0, "residual scale",
                std::min({velocity, momentum, scalar}), "> 0");
  velocity_scale_ = velocity;
  momentum_scale_ = momentum;
  scalar_scale_ = scalar;
}

Eigen::VectorXd SteadyFlowSystem::pack(const Fields& v, const Eigen::VectorXd& p) const {
  Eigen::VectorXd x(size());
  x.segment(0, n_) = v.col(0);
  x.segment(n_, n_) = v.col(1);
  x.segment(2 * n_, n_) = p;
  if (has_scalar_) x.segment(3 * n_, n_) = v.col(2);
  return x;
}

void SteadyFlowSystem::unpack(const Eigen::VectorXd& x, Fields& v, Eigen::VectorXd& p) const {
  v.resize(n_, has_scalar_ ? 3 : 2);
  v.col(0) = x.segment(0, n_);
  v.col(1) = x.segment(n_, n_);
  p = x.segment(2 * n_, n_);
  if (has_scalar_) v.col(2) = x.segment(3 * n_, n_);
}

void SteadyFlowSystem::gradients(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const SparseMatrix& dx = *dx_;
  const SparseMatrix& dy = *dy_;
  const SparseMatrix& lap = *lap_;
  if (split_) {  // the owned and the halo's values
    const int m = fields_;
    double* local = ghosted_state_->data();
    for (Index i = 0; i < n_; ++i)
      for (int f = 0; f < m; ++f) local[m * i + f] = x[f * n_ + i];
    ghosted_state_->update();
    local = ghosted_state_->data();
    Eigen::VectorXd* column[4] = {&uc_, &vc_, &pc_, &tc_};
    for (Index c = 0; c < ncol_; ++c)
      for (int f = 0; f < m; ++f) (*column[f])[c] = local[m * c + f];
  }
  using Column = Eigen::Ref<const Eigen::VectorXd>;
  const Column u = split_ ? Column(uc_) : Column(x.segment(0, n_));
  const Column v = split_ ? Column(vc_) : Column(x.segment(n_, n_));
  const Column p = split_ ? Column(pc_) : Column(x.segment(2 * n_, n_));
  gux_.noalias() = dx * u;
  guy_.noalias() = dy * u;
  gvx_.noalias() = dx * v;
  gvy_.noalias() = dy * v;
  lu_.noalias() = lap * u;
  lv_.noalias() = lap * v;
  px_.noalias() = dx * p;
  py_.noalias() = dy * p;
  // D.(G p) - L p (read at the smoothed rows only). Split: G p's halo fetched (the products'
  // rows).
  if (tau_.size() > 0 && split_) {
    double* g = ghosted_gradient_->data();
    for (Index i = 0; i < n_; ++i) {
      g[2 * i] = px_[i];
      g[2 * i + 1] = py_[i];
    }
    ghosted_gradient_->update();
    g = ghosted_gradient_->data();
    const Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<2>> gx(g, ncol_),
        gy(g + 1, ncol_);
    smoothed_p_.noalias() = dx * gx;
    smoothed_p_.noalias() += dy * gy;
    smoothed_p_.noalias() -= lap * p;
  } else if (tau_.size() > 0) {
    smoothed_p_.noalias() = smoothing_ * p;
  }
  ut_ = u.head(n_) + background_.velocity.col(0);
  vt_ = v.head(n_) + background_.velocity.col(1);
  if (momentum_walls_ &&
      split_) {  // the owned vorticity, its halo fetched, and its wall-row derivatives
    vort_ = gvx_ - guy_;
    ghosted_vorticity_->assign(vort_.data());
    const Eigen::Map<const Eigen::VectorXd> omega(ghosted_vorticity_->data(), ncol_);
    wl_u_ = -(wdy_ * omega);
    wl_v_ = wdx_ * omega;
  } else if (momentum_walls_) {
    wl_u_ = wyy_ * u - wyx_ * v;  // -(d omega / dy) at the wall rows, omega = v_x - u_y
    wl_v_ = wxx_ * v - wxy_ * u;  //  (d omega / dx)
  }
  if (has_scalar_) {
    const Column t = split_ ? Column(tc_) : Column(x.segment(3 * n_, n_));
    gtx_.noalias() = dx * t;
    gty_.noalias() = dy * t;
    lt_.noalias() = lap * t;
    wn_t_ = neumann_rows_ * t;
  }
}

void SteadyFlowSystem::residual(const Eigen::Ref<const Eigen::VectorXd>& x,
                                Eigen::Ref<Eigen::VectorXd> f) {
  gradients(x);
  const Index n = n_;
  const Fields& bg = background_.gradient;
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
  for (Index i = 0; i < n; ++i) {
    const double t_excess = has_scalar_ ? x[3 * n + i] - t_ref_ : 0.0;
    // The convection (w + V).grad(w + V) at node i.
    const double cu = ut_[i] * (gux_[i] + bg(i, 0)) + vt_[i] * (guy_[i] + bg(i, 1));
    const double cv = ut_[i] * (gvx_[i] + bg(i, 2)) + vt_[i] * (gvy_[i] + bg(i, 3));
    const double bx = buoyancy_[0] * t_excess, by = buoyancy_[1] * t_excess;
    switch (kind_[i]) {
      case Row::Interior:
        f[i] = nu_ * lu_[i] - cu + force_[0] - px_[i] + bx;
        f[n + i] = nu_ * lv_[i] - cv + force_[1] - py_[i] + by;
        f[2 * n + i] = gux_[i] + gvy_[i];
        if (tau_.size() > 0) f[2 * n + i] += tau_[i] * smoothed_p_[i];
        break;
      case Row::Pin:
      case Row::Wall:
      case Row::WallMomentum: {
        f[i] = x[i] - wall_u_[i];
        f[n + i] = x[n + i] - wall_v_[i];
        double r = normal_(i, 0) * px_[i] + normal_(i, 1) * py_[i];
        if (kind_[i] == Row::WallMomentum) {
          const Index k = wall_slot_[i];
          const double ax = nu_ * wl_u_[k] - cu + force_[0] + bx,
                       ay = nu_ * wl_v_[k] - cv + force_[1] + by;
          r -= normal_(i, 0) * ax + normal_(i, 1) * ay;
        }
        if (wall_smoothing_ > 0.0 && kind_[i] != Row::Pin)
          r += wall_smoothing_ * nodes_.spacing(i) * smoothed_p_[i];
        f[2 * n + i] = kind_[i] == Row::Pin ? x[2 * n + i] : r;
        break;
      }
      case Row::Outflow: {
        const double nx = normal_(i, 0), ny = normal_(i, 1), p = x[2 * n + i];
        f[i] = nu_ * (nx * gux_[i] + ny * guy_[i]) - p * nx;
        f[n + i] = nu_ * (nx * gvx_[i] + ny * gvy_[i]) - p * ny;
        f[2 * n + i] = gux_[i] + gvy_[i];
        break;
      }
    }
    if (has_scalar_) {
      switch (scalar_kind_[i]) {
        case ScalarRow::Interior:
          f[3 * n + i] = kappa_ * lt_[i] - (ut_[i] * gtx_[i] + vt_[i] * gty_[i]);
          break;
        case ScalarRow::Dirichlet:
          f[3 * n + i] = x[3 * n + i] - scalar_value_[i];
          break;
        case ScalarRow::Neumann:
          f[3 * n + i] = wn_t_[neumann_slot_[i]] - scalar_value_[i];
          break;
      }
    }
  }
}

template <class Sink>
void SteadyFlowSystem::jacobian_row(Index r, Sink& sink) const {
  // Rows are field * n_ + i, columns field * jcol_ + c (c < n_: the owned node c).
  const Index field = r / n_, i = r % n_, n = jcol_;
  const SparseMatrix& dx = *dx_;
  const SparseMatrix& dy = *dy_;
  const SparseMatrix& lap = *lap_;
  const Fields& bg = background_.gradient;
  const double gu[2] = {gux_[i] + bg(i, 0), guy_[i] + bg(i, 1)};  // grad of the total u
  const double gv[2] = {gvx_[i] + bg(i, 2), gvy_[i] + bg(i, 3)};
  // d/dw of -(w + V).grad(w + V) for the component c: -(u_t Dx + v_t Dy) on c, and
  // -(grad c)_x on u, -(grad c)_y on v (a row of diagonal entries).
  auto convection = [&](Index c_offset, const double* g, double scale) {
    add_row(sink, dx, i, c_offset, -scale * ut_[i]);
    add_row(sink, dy, i, c_offset, -scale * vt_[i]);
    sink(i, -scale * g[0]);
    sink(n + i, -scale * g[1]);
  };
  if (field == 3) {
    switch (scalar_kind_[i]) {
      case ScalarRow::Interior:
        add_row(sink, lap, i, 3 * n, kappa_);
        add_row(sink, dx, i, 3 * n, -ut_[i]);
        add_row(sink, dy, i, 3 * n, -vt_[i]);
        sink(i, -gtx_[i]);
        sink(n + i, -gty_[i]);
        break;
      case ScalarRow::Dirichlet:
        sink(3 * n + i, 1.0);
        break;
      case ScalarRow::Neumann:
        add_row(sink, neumann_rows_, neumann_slot_[i], 3 * n, 1.0);
        break;
    }
    return;
  }
  if (kind_[i] == Row::Outflow) {  // nu n.grad w_field - p n_field, and D.w
    const double nx = normal_(i, 0), ny = normal_(i, 1);
    if (field < 2) {
      add_row(sink, dx, i, field * n, nu_ * nx);
      add_row(sink, dy, i, field * n, nu_ * ny);
      sink(2 * n + i, -(field == 0 ? nx : ny));
    } else {
      add_row(sink, dx, i, 0, 1.0);
      add_row(sink, dy, i, n, 1.0);
    }
    return;
  }
  if (field < 2) {
    if (kind_[i] != Row::Interior) {
      sink(field * n + i, 1.0);
      return;
    }
    add_row(sink, lap, i, field * n, nu_);
    convection(field * n, field == 0 ? gu : gv, 1.0);
    add_row(sink, field == 0 ? dx : dy, i, 2 * n, -1.0);
    if (has_scalar_) sink(3 * n + i, buoyancy_[field]);
    return;
  }
  // field 2: the pressure rows.
  switch (kind_[i]) {
    case Row::Interior:
      add_row(sink, dx, i, 0, 1.0);
      add_row(sink, dy, i, n, 1.0);
      if (tau_.size() > 0) add_row(sink, smoothing_, i, 2 * n, tau_[i]);
      return;
    case Row::Pin:
      sink(2 * n + i, 1.0);
      return;
    case Row::Wall:
    case Row::WallMomentum:
    case Row::Outflow:
      break;
  }
  const double nx = normal_(i, 0), ny = normal_(i, 1);
  add_row(sink, dx, i, 2 * n, nx);
  add_row(sink, dy, i, 2 * n, ny);
  if (wall_smoothing_ > 0.0 && kind_[i] != Row::Outflow)
    add_row(sink, smoothing_, i, 2 * n, wall_smoothing_ * nodes_.spacing(i));
  if (kind_[i] != Row::WallMomentum) return;
  // - n.a with a = (nu (Wyy u - Wyx v) - conv_u, nu (Wxx v - Wxy u) - conv_v) + f + b (T - T_ref).
  const Index k = wall_slot_[i];
  add_row(sink, wyy_, k, 0, -nx * nu_);
  add_row(sink, wyx_, k, n, nx * nu_);
  add_row(sink, wxx_, k, n, -ny * nu_);
  add_row(sink, wxy_, k, 0, ny * nu_);
  convection(0, gu, -nx);
  convection(n, gv, -ny);
  if (has_scalar_) sink(3 * n + i, -(nx * buoyancy_[0] + ny * buoyancy_[1]));
}

void SteadyFlowSystem::build_pattern() {
  const Index m = size(), columns = fields_ * jcol_;
  std::vector<int> outer(m + 1, 0), inner;
  std::vector<int> cols;
  ColumnCollector collect{&cols};
  for (Index r = 0; r < m; ++r) {
    cols.clear();
    jacobian_row(r, collect);
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    inner.insert(inner.end(), cols.begin(), cols.end());
    outer[r + 1] = int(inner.size());
  }
  std::vector<double> zeros(inner.size(), 0.0);
  pattern_ = Eigen::Map<const SparseMatrix>(m, columns, Index(inner.size()), outer.data(),
                                            inner.data(), zeros.data());
  pattern_.makeCompressed();
}

void SteadyFlowSystem::jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, SparseMatrix& j) {
  gradients(x);
  if (j.rows() != pattern_.rows() || j.nonZeros() != pattern_.nonZeros()) j = pattern_;
  const Index m = size();
  const int* outer = j.outerIndexPtr();
  const int* inner = j.innerIndexPtr();
  double* values = j.valuePtr();
#pragma omp parallel if (m >= kParallelRows)
  {
    std::vector<int> slot(std::size_t(j.cols()), -1);
#pragma omp for schedule(static)
    for (Index r = 0; r < m; ++r) {
      for (int k = outer[r]; k < outer[r + 1]; ++k) {
        slot[inner[k]] = k - outer[r];
        values[k] = 0.0;
      }
      ValueAccumulator acc{slot.data(), values + outer[r]};
      jacobian_row(r, acc);
    }
  }
}

double SteadyFlowSystem::residual_measure(const Eigen::Ref<const Eigen::VectorXd>& f) const {
  double worst = 0.0;
  const Index n = n_;
  for (Index i = 0; i < n; ++i) {
    const bool interior = kind_[i] == Row::Interior || kind_[i] == Row::Outflow;
    const double vel = interior ? momentum_scale_ : velocity_scale_;
    worst = std::max({worst, std::abs(f[i]) / vel, std::abs(f[n + i]) / vel,
                      std::abs(f[2 * n + i]) / (interior ? velocity_scale_ : momentum_scale_)});
    if (has_scalar_) worst = std::max(worst, std::abs(f[3 * n + i]) / scalar_scale_);
  }
  return worst;
}

}  // namespace meshfree
