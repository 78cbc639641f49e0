#include "core/weights/gsph_weights.hpp"
#include "core/weights/gsph_engine.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <array>
#include <cmath>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/weights/fourth_order_laplacian.hpp"
#include "core/weights/positive_laplacian.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree {

double default_kappa(KernelType kernel, int dim) {
  if (dim >= 3) {
    switch (kernel) {
      case KernelType::W3:
        return 1.05;
      case KernelType::W4:
        return 1.05;
      case KernelType::W5:
        return 0.95;
    }
  }
  switch (kernel) {
    case KernelType::W3:
      return 1.1;
    case KernelType::W4:
      return dim == 2 ? 1.08 : 1.25;
    case KernelType::W5:
      return dim == 2 ? 0.9 : 1.0;
  }
  return 1.1;
}

KernelShape kernel_shape_from_name(const std::string& name) {
  if (name == "axes") return KernelShape::Axes;
  if (name == "isotropic") return KernelShape::Isotropic;
  throw InputError("invalid parameter --kernel-shape = " + name + ": must be axes or isotropic");
}

std::string kernel_shape_name(KernelShape shape) {
  return shape == KernelShape::Axes ? "axes" : "isotropic";
}

GsphLaplacian gsph_laplacian_from_name(const std::string& name) {
  if (name == "auto") return GsphLaplacian::Auto;
  if (name == "taylor") return GsphLaplacian::Taylor;
  if (name == "positive") return GsphLaplacian::Positive;
  if (name == "quartic") return GsphLaplacian::Quartic;
  throw InputError("invalid parameter --gsph-laplacian = " + name +
                   ": must be auto, taylor, positive or quartic");
}

std::string gsph_laplacian_name(GsphLaplacian laplacian) {
  switch (laplacian) {
    case GsphLaplacian::Auto:
      return "auto";
    case GsphLaplacian::Taylor:
      return "taylor";
    case GsphLaplacian::Positive:
      return "positive";
    case GsphLaplacian::Quartic:
      return "quartic";
  }
  return "auto";
}

GsphLaplacian GsphParams::laplacian_on(const NodeSet& nodes) const {
  if (laplacian != GsphLaplacian::Auto) return laplacian;
  if (nodes.dim() >= 2 && !nodes.is_tensor_grid()) return GsphLaplacian::Positive;
  // W4 in 2D: its Taylor Laplacian is unstable at the default kappa 1.08 (see default_kappa).
  return nodes.dim() == 2 && kernel == KernelType::W4 ? GsphLaplacian::Positive
                                                      : GsphLaplacian::Taylor;
}

double GsphParams::effective_kappa(int dim) const {
  return kappa > 0.0 ? kappa : default_kappa(kernel, dim);
}

void GsphParams::validate() const {
  require_param(kappa == 0.0 || (kappa > 0.0 && kappa <= 5.0), "--kappa", kappa,
                "in (0, 5] (0 selects the kernel's default)");
  require_param(order == 2 || order == 3, "--gsph-order", order, "2 or 3");
  if (order == 3 && form != GsphForm::Joint)
    throw InputError(
        "invalid parameter --gsph-order = 3: needs --gsph-form joint (the sequential form is order "
        "2)");
}

void kernel_gradient(const Kernel& kernel, int dim, const double* r, double h, const double* grad_h,
                     double* out) {
  double rho2 = 0.0;
  for (int a = 0; a < dim; ++a) rho2 += r[a] * r[a];
  const double rho = std::sqrt(rho2);
  // d/dx_i W(|x_i - x_j|) = W'(rho) (x_i - x_j)/rho = -W'(rho) r/rho.
  const double radial = rho > 0.0 ? -kernel.dw_dr(rho, h, dim) / rho : 0.0;
  const double dh = grad_h ? kernel.dw_dh(rho, h, dim) : 0.0;
  for (int a = 0; a < dim; ++a) out[a] = radial * r[a] + (grad_h ? dh * grad_h[a] : 0.0);
}

namespace {

using Eigen::MatrixXd;

// The cubic moment matrix (in offsets scaled by h) counts as singular below this reciprocal
// condition number; the node then keeps the order-2 gradient.
constexpr double kCubicRcond = 1e-10;

// The largest h_i sum_j |D_ij| a GSPH first-derivative row may have at an interior node of a
// scattered or adapted set. The Liu quartic W4 changes the sign of W' at q = 1.8, so its test
// functions can nearly cancel in the moment matrix: on the 3D front's adapted nodes at t = 0.23
// (11,945 nodes, W4 at 1.05) 32 rows exceeded 20 (up to 1150), and at one of them the frozen
// advection operator had an eigenvalue of +3600, where the run left [0, 1]; W3 and W5 stay
// below 10 there. stencil_acceptable widens a stencil until its joint rows meet the bound (at
// 30 W4's front still failed, at t = 0.37; at 20 and 12 it runs); order-3 rows above it keep
// order 2 (at 40 the 3D front with --gsph-order 3 failed at t = 0.32; at 20 and 12 it runs).
constexpr double kGradientWeightSumBound = 12.0;

// The node's axis scales dx_a,i / dx_i (all 1 for an isotropic kernel or a square cell).
std::array<double, 3> axis_scales(const NodeSet& nodes, Index i, KernelShape shape) {
  std::array<double, 3> s{1.0, 1.0, 1.0};
  if (shape == KernelShape::Axes)
    for (int a = 0; a < nodes.dim(); ++a) s[a] = nodes.axis_spacing(i, a) / nodes.spacing(i);
  return s;
}

// The index triples a <= b <= c of the third derivatives in dim dimensions (4 in 2D, 10 in 3D).
std::vector<std::array<int, 3>> third_derivative_triples(int dim) {
  std::vector<std::array<int, 3>> t;
  for (int a = 0; a < dim; ++a)
    for (int b = a; b < dim; ++b)
      for (int c = b; c < dim; ++c) t.push_back({a, b, c});
  return t;
}

// The local moment systems of node i, in the stretched offsets s = S^-1 r scaled by h:
// psi (m x n): the weighting functions times V_j at each stencil node (zero at the node itself):
// grad W, then the second derivatives of W, then (cubic) its third derivatives;
// basis (n x m): the Taylor monomials s/h, (s_a/h)^2/2, s_a s_b/h^2, then (cubic) the third-order
// terms s_a s_b s_c/h^3 over the multiplicities (1/6 for aaa, 1/2 for aab, 1 for abc).
// least_squares: the test functions are instead the kernel times the monomials, psi_l(r_j) =
// W(|s_j|) V_j basis_l(r_j), so that the moment matrix is the Gram matrix B^T diag(W V) B of a
// kernel-weighted least-squares fit, symmetric positive definite wherever the stencil determines
// the Taylor terms. GSPH takes them at boundary nodes of scattered and adapted node sets, whose
// one-sided stencils made the kernel-derivative system nearly singular for W4 (a Neumann row
// with self weight -0.45/dx against 15.8/dx off the diagonal, `heat --layout scattered --kernel W4
// --n 31`; docs/methods.md).
struct LocalMoments {
  MatrixXd psi, basis;
  Eigen::Index self = -1;
};

LocalMoments local_moments(const NodeSet& nodes, Index i, std::span<const Index> stencil,
                           const Kernel& kernel, double h, const double* grad_h,
                           const std::array<double, 3>& scale, bool cubic = false,
                           bool least_squares = false) {
  const int d = nodes.dim();
  const auto pairs = second_derivative_pairs(d);
  const int p = static_cast<int>(pairs.size());
  const auto triples = cubic ? third_derivative_triples(d) : std::vector<std::array<int, 3>>{};
  const int c3 = static_cast<int>(triples.size());
  const Eigen::Index n = static_cast<Eigen::Index>(stencil.size());
  LocalMoments lm{MatrixXd::Zero(d + p + c3, n), MatrixXd::Zero(n, d + p + c3)};
  double r[3], e[3], g[3];
  for (Eigen::Index k = 0; k < n; ++k) {
    const Index j = stencil[k];
    if (j == i) {
      lm.self = k;
      continue;
    }
    double rho2 = 0.0;
    for (int a = 0; a < d; ++a) {
      r[a] = (nodes.coord(j, a) - nodes.coord(i, a)) / scale[a];
      rho2 += r[a] * r[a];
    }
    const double rho = std::sqrt(rho2);
    for (int a = 0; a < d; ++a) e[a] = r[a] / rho;
    const double vj = nodes.volume(j);
    kernel_gradient(kernel, d, r, h, grad_h, g);
    const double w1 = kernel.dw_dr(rho, h, d), w2 = kernel.d2w_dr2(rho, h, d);
    for (int a = 0; a < d; ++a) {
      lm.psi(a, k) = g[a] * vj;
      lm.basis(k, a) = r[a] / h;
    }
    for (int l = 0; l < p; ++l) {
      const int a = pairs[l][0], b = pairs[l][1];
      // d2/dx_a dx_b W(rho) = W'' e_a e_b + W'/rho (delta_ab - e_a e_b)
      const double delta = a == b ? 1.0 : 0.0;
      lm.psi(d + l, k) = (w2 * e[a] * e[b] + w1 / rho * (delta - e[a] * e[b])) * vj;
      lm.basis(k, d + l) = (a == b ? 0.5 : 1.0) * r[a] * r[b] / (h * h);
    }
    if (c3 > 0) {
      // d3/dx_a dx_b dx_c W(rho) = W''' e_a e_b e_c
      //   + (W'' - W'/rho)/rho (delta_ab e_c + delta_ac e_b + delta_bc e_a - 3 e_a e_b e_c)
      const double w3 = kernel.d3w_dr3(rho, h, d), mixed = (w2 - w1 / rho) / rho;
      for (int l = 0; l < c3; ++l) {
        const int a = triples[l][0], b = triples[l][1], c = triples[l][2];
        const double eee = e[a] * e[b] * e[c];
        const double deltas = (a == b ? e[c] : 0.0) + (a == c ? e[b] : 0.0) + (b == c ? e[a] : 0.0);
        lm.psi(d + p + l, k) = (w3 * eee + mixed * (deltas - 3.0 * eee)) * vj;
        const double multiplicity = a == c ? 1.0 / 6.0 : (a == b || b == c) ? 0.5 : 1.0;
        lm.basis(k, d + p + l) = multiplicity * r[a] * r[b] * r[c] / (h * h * h);
      }
    }
    if (least_squares) lm.psi.col(k) = kernel.w(rho, h, d) * vj * lm.basis.row(k).transpose();
  }
  return lm;
}

// Solves A X = B for a small moment matrix, or throws StencilError.
MatrixXd solve_moments(const MatrixXd& A, const MatrixXd& B, Index node, const char* which) {
  Eigen::PartialPivLU<MatrixXd> lu(A);
  const double rc = lu.rcond();
  if (!(rc > 1e-13)) {
    std::ostringstream msg;
    msg << "GSPH " << which << " moment matrix singular (rcond " << rc << ")";
    throw StencilError{node, msg.str()};
  }
  return lu.solve(B);
}

// Turns weights on delta f_j = f_j - f_i into weights on f: the node's own weight is minus the
// sum of the others.
void close_differences(MatrixXd& w, Eigen::Index self) {
  if (self < 0) return;
  w.col(self).setZero();
  w.col(self) = -w.rowwise().sum();
}

// max over the axes a of h_i sum_j |D^a_ij|, the node's own weight included, for w's first d
// rows (g*h on the differences f_j - f_i, in the stretched frame: D^a = w_a / (h sc_a)).
double closed_gradient_weight_sum(const MatrixXd& w, Eigen::Index self, int d,
                                  const std::array<double, 3>& sc) {
  MatrixXd g = w.topRows(d);
  close_differences(g, self);
  double worst = 0.0;
  for (int a = 0; a < d; ++a) worst = std::max(worst, g.row(a).cwiseAbs().sum() / sc[a]);
  return worst;
}

// Paper eq 1: f_i = sum_j f_j W_ij V_j / sum_j W_ij V_j (the node itself included), in the
// stretched frame (axis scales sc).
template <class Scales>
void kernel_value_row(const NodeSet& nodes, Index i, std::span<const Index> stencil,
                      const Kernel& kernel, double h, const Scales& sc,
                      Eigen::Ref<Eigen::MatrixXd> out) {
  const int d = nodes.dim();
  double wsum = 0.0;
  for (std::size_t k = 0; k < stencil.size(); ++k) {
    double rho2 = 0.0;
    for (int a = 0; a < d; ++a)
      rho2 += std::pow((nodes.coord(stencil[k], a) - nodes.coord(i, a)) / sc[a], 2);
    out(op_index(Op::Value), static_cast<Eigen::Index>(k)) =
        kernel.w(std::sqrt(rho2), h, d) * nodes.volume(stencil[k]);
    wsum += out(op_index(Op::Value), static_cast<Eigen::Index>(k));
  }
  out.row(op_index(Op::Value)) /= wsum;
}

// The derivative rows from the moment solution w (rows of g h, then H h^2), back from the
// stretched frame: d/dx_a = d/ds_a / scale_a.
template <class Scales>
void derivative_rows(const Eigen::MatrixXd& w, double h, const Scales& sc, int d,
                     Eigen::Ref<Eigen::MatrixXd> out) {
  const auto pairs = second_derivative_pairs(d);
  for (int a = 0; a < d; ++a) out.row(op_index(first_derivative(a))) = w.row(a) / (h * sc[a]);
  for (int l = 0; l < static_cast<int>(pairs.size()); ++l) {
    const int a = pairs[l][0], b = pairs[l][1];
    const double f = 1.0 / (h * h * sc[a] * sc[b]);
    out.row(op_index(second_derivative(a, b))) = w.row(d + l) * f;
    if (a == b) out.row(op_index(Op::Laplacian)) += w.row(d + l) * f;
  }
}

}  // namespace

SmoothingLengthField smoothing_length_field(
    const NodeSet& nodes, const Stencils& stencils, const Kernel& kernel, const Eigen::VectorXd& h,
    const std::function<const double*(Index, const Eigen::VectorXd&)>* kept) {
  const Index n = nodes.size();
  const int d = nodes.dim();
  SmoothingLengthField f;
  f.version = nodes.version();
  f.h = h;
  f.grad = MatrixXd::Zero(d, n);
  const double mean = f.h.mean();
  f.variable = n > 0 && (f.h.array() - mean).abs().maxCoeff() > 1e-12 * mean;
  if (!f.variable) return f;
  Index bad = -1;
#pragma omp parallel for schedule(dynamic, 128)
  for (Index i = 0; i < stencils.active_rows(); ++i) {
    const auto st = stencils.of(i);
    if (kept) {
      if (const double* g = (*kept)(i, f.h)) {
        for (int a = 0; a < d; ++a) f.grad(a, i) = g[a];
        continue;
      }
    }
    try {
      LocalMoments lm = local_moments(nodes, i, st, kernel, f.h[i], nullptr,
                                      axis_scales(nodes, i, KernelShape::Isotropic));
      MatrixXd A = lm.psi.topRows(d) * lm.basis.leftCols(d);
      MatrixXd w = solve_moments(A, lm.psi.topRows(d), i, "gradient");
      close_differences(w, lm.self);
      for (std::size_t k = 0; k < st.size(); ++k) f.grad.col(i) += w.col(k) / f.h[i] * f.h[st[k]];
    } catch (const StencilError&) {
#pragma omp critical(grad_h_error)
      bad = i;
    }
  }
  if (bad >= 0) throw StencilError{bad, "GSPH gradient of h: moment matrix singular"};
  return f;
}

std::string GsphWeights::name() const {
  return "gsph-" + kernel().name() + (params().form == GsphForm::Sequential ? "-sequential" : "");
}

StencilRule GsphWeights::stencil_rule(const NodeSet& nodes, Index i) const {
  const int d = nodes.dim();
  const int m = params().form == GsphForm::Joint ? d + d * (d + 1) / 2 : d * (d + 1) / 2;
  // On scattered and adapted nodes a node whose support holds fewer than 2m nodes (3m on the
  // boundary) gets a wider one (per-node h). Interior nodes with 7-8 nodes had no positive
  // Laplacian stencil (W3 at kappa 1.1); side nodes need two rows of interior nodes (with one,
  // y and y^2 are proportional: a singular moment matrix on the paper's scattered layout). On a
  // tensor grid kappa dx_i is kept (symmetric supports; a corner's m + 1 nodes are exact).
  const Index min_nodes = nodes.is_tensor_grid() ? 0 : nodes.is_boundary(i) ? 3 * m : 2 * m;
  return kernel_stencil_rule(nodes, i, min_nodes, m + 1);
}

void GsphWeights::compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
                          Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace&) const {
  const int d = nodes.dim();
  const double h = smoothing_length(nodes, i);
  const auto sc = axis_scales(nodes, i, params().shape);
  // grad h in the stretched frame: d h / d s_a = scale_a d h / d x_a.
  const double* gh = grad_h(nodes, i);
  double gh_s[3];
  if (gh)
    for (int a = 0; a < d; ++a) gh_s[a] = gh[a] * sc[a];
  const bool cubic =
      params().order == 3 && params().form == GsphForm::Joint && !nodes.is_boundary(i);
  const bool least_squares =
      nodes.is_boundary(i) && !nodes.is_tensor_grid() && params().form == GsphForm::Joint;
  const bool bounded = bounded_gradient(nodes, i);
  LocalMoments lm =
      local_moments(nodes, i, stencil, kernel(), h, gh ? gh_s : nullptr, sc, cubic, least_squares);
  const auto pairs = second_derivative_pairs(d);
  const int p = static_cast<int>(pairs.size());
  MatrixXd w;  // (d + p) x n: rows of g*h, then H*h^2
  // Paper eq 2: gradient alone; eq 3: Hessian from the residual delta f - r.g (least squares,
  // minimum norm, when least_squares_hessian).
  auto sequential = [&](bool least_squares_hessian) {
    const auto psi = lm.psi.topRows(d + p);
    const auto basis = lm.basis.leftCols(d + p);
    const MatrixXd g =
        solve_moments(psi.topRows(d) * basis.leftCols(d), psi.topRows(d), i, "gradient");
    const MatrixXd psi2 = psi.bottomRows(p);
    const MatrixXd rhs2 = psi2 - (psi2 * basis.leftCols(d)) * g;
    w.resize(d + p, psi.cols());
    w.topRows(d) = g;
    const MatrixXd a2 = psi2 * basis.rightCols(p);
    w.bottomRows(p) = least_squares_hessian
                          ? MatrixXd(a2.completeOrthogonalDecomposition().solve(rhs2))
                          : solve_moments(a2, rhs2, i, "Hessian");
  };
  auto joint = [&] {
    const auto psi = lm.psi.topRows(d + p);
    return solve_moments(psi * lm.basis.leftCols(d + p), psi, i, "joint gradient-Hessian");
  };
  if (params().form == GsphForm::Joint) {
    try {
      w = joint();
    } catch (const StencilError&) {
      // A boundary node of a scattered layout whose support (beside the wall's own nodes, which
      // the decoupled Neumann stencils drop) holds one row of interior nodes: there r_n and r_n^2
      // are proportional and the joint system is singular, but the gradient (what its Neumann
      // row uses) is determined; its Hessian is the least-squares one.
      if (!nodes.is_boundary(i) || nodes.is_tensor_grid()) throw;
      sequential(true);
    }
    // The stencil was accepted with the kernel gradient alone as test functions (grad h is only
    // known once every stencil is); where the grad-h term makes the gradient rows exceed the
    // bound, the node keeps the kernel gradient. Its rows stay exact on quadratics: the test
    // functions only weight the Taylor residuals.
    if (bounded && gh && closed_gradient_weight_sum(w, lm.self, d, sc) > kGradientWeightSumBound) {
      lm = local_moments(nodes, i, stencil, kernel(), h, nullptr, sc, cubic, least_squares);
      w = joint();
    }
  } else {
    sequential(false);
  }
  if (cubic) {
    // The cubic system's gradient rows replace the joint ones where it is well determined
    // (interior nodes with at least as many independent neighbours as its d + p + c unknowns)
    // and, on scattered and adapted nodes, within the gradient bound.
    // Full pivoting: the partial-pivoting estimate passed a 3D system (22 neighbours, 19
    // unknowns) whose solution was NaN.
    const Eigen::FullPivLU<MatrixXd> lu(lm.psi * lm.basis);
    if (lu.isInvertible() && lu.rcond() > kCubicRcond) {
      const MatrixXd g = lu.solve(lm.psi).topRows(d);
      if (g.allFinite() &&
          (!bounded || closed_gradient_weight_sum(g, lm.self, d, sc) <= kGradientWeightSumBound))
        w.topRows(d) = g;
    }
  }
  close_differences(w, lm.self);
  kernel_value_row(nodes, i, stencil, kernel(), h, sc, out);
  derivative_rows(w, h, sc, d, out);
  if (uses_positive_laplacian(nodes, i)) {
    const auto pw = positive_weights(nodes, i, stencil, h, sc,
                                     params().laplacian_on(nodes) == GsphLaplacian::Quartic);
    if (!pw)
      throw StencilError{i,
                         "no positive Laplacian stencil exact on quadratics (the node is not "
                         "surrounded by its stencil)"};
    Eigen::Index self = -1;
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(stencil.size()); ++k)
      if (stencil[k] == i) self = k;
    if (self < 0) throw StencilError{i, "positive Laplacian: the node is not in its own stencil"};
    auto row = out.row(op_index(Op::Laplacian));
    row = pw->transpose();
    row[self] = -pw->sum();
  }
}

bool GsphWeights::uses_positive_laplacian(const NodeSet& nodes, Index i) const {
  const GsphLaplacian l = params().laplacian_on(nodes);
  return (l == GsphLaplacian::Positive || l == GsphLaplacian::Quartic) && !nodes.is_boundary(i);
}

bool GsphWeights::bounded_gradient(const NodeSet& nodes, Index i) const {
  return !nodes.is_tensor_grid() && !nodes.is_boundary(i) && params().form == GsphForm::Joint;
}

bool GsphWeights::stencil_acceptable(const NodeSet& nodes, Index i,
                                     std::span<const Index> stencil) const {
  const double h = stencil_smoothing_length(nodes, i, stencil);
  const auto sc = axis_scales(nodes, i, params().shape);
  if (bounded_gradient(nodes, i)) {
    const int d = nodes.dim(), m = d + d * (d + 1) / 2;
    const LocalMoments lm = local_moments(nodes, i, stencil, kernel(), h, nullptr, sc);
    const auto psi = lm.psi.topRows(m);
    MatrixXd w;
    try {
      w = solve_moments(psi * lm.basis.leftCols(m), psi, i, "joint gradient-Hessian");
    } catch (const StencilError&) {
      return false;  // singular: a wider stencil may not be
    }
    if (!(closed_gradient_weight_sum(w, lm.self, d, sc) <= kGradientWeightSumBound)) return false;
  }
  if (!uses_positive_laplacian(nodes, i)) return true;
  return positive_weights(nodes, i, stencil, h, sc).has_value();
}

std::optional<Eigen::VectorXd> GsphWeights::positive_weights(const NodeSet& nodes, Index i,
                                                             std::span<const Index> stencil,
                                                             double h,
                                                             const std::array<double, 3>& sc,
                                                             bool quartic) const {
  const int d = nodes.dim();
  const Eigen::Index n = static_cast<Eigen::Index>(stencil.size());
  Eigen::MatrixXd offsets(d, n);
  Eigen::VectorXd prior(n);
  Eigen::Index c = 0;
  std::vector<Eigen::Index> column(n, -1);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Index j = stencil[k];
    if (j == i) continue;
    double rho2 = 0.0;
    for (int a = 0; a < d; ++a) {
      offsets(a, c) = (nodes.coord(j, a) - nodes.coord(i, a)) / h;
      rho2 += std::pow(offsets(a, c) * h / sc[a], 2);
    }
    const double rho = std::sqrt(rho2);
    // psi_j = -2 W'(rho)/rho V_j (the factor 2 is absorbed by the normalisation); nodes outside
    // the kernel's support carry no weight and no moment.
    prior[c] = std::max(0.0, -kernel().dw_dr(rho, h, d) / rho) * nodes.volume(j);
    column[k] = c++;
  }
  auto w = positive_laplacian_weights(offsets.leftCols(c), prior.head(c));
  if (!w) return std::nullopt;
  if (quartic && point_symmetric(offsets.leftCols(c)))
    *w = fourth_order_laplacian_weights(offsets.leftCols(c), *w);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k < n; ++k)
    if (column[k] >= 0) out[k] = (*w)[column[k]] / (h * h);
  return out;
}

}  // namespace meshfree
