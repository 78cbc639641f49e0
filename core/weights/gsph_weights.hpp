// Parameters and building blocks of the kernel-based engines (GSPH, SPEC §3; standard SPH):
// the smoothing-length choice with its stable defaults, the field h(x) with its gradient, and
// the gather-form kernel gradient with the dW/dh * grad h term of paper eq 11.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

#include "core/weights/kernels.hpp"
#include "core/weights/weight_engine.hpp"

namespace meshfree {

enum class GsphForm { Joint, Sequential };
enum class GradHMode { Auto, On, Off };  // Auto: on when h varies over the node set
// The Laplacian row: Taylor, the trace of the GSPH Hessian (paper eqs 1-3); Positive, the
// kernel pair sum tilted to be exact on quadratics with positive weights
// (core/weights/positive_laplacian); Auto, Taylor on tensor grids and in 1D (stable there at the
// default kappa, SPEC §5, and the paper's), Positive on scattered and adapted nodes in 2D and 3D,
// where Taylor's spectrum reaches into the right half plane at every kappa
// (tests/core/operators/test_stability.cpp), and for W4 in 2D on any nodes (its Taylor Laplacian is
// unstable at W4's default kappa, below). Quartic, the positive one made exact on quartics (order
// 4) at nodes whose stencil is point-symmetric (core/weights/fourth_order_laplacian.hpp), and
// positive elsewhere.
enum class GsphLaplacian { Auto, Taylor, Positive, Quartic };
// "auto" | "taylor" | "positive" | "quartic"; throws InputError naming --gsph-laplacian otherwise.
GsphLaplacian gsph_laplacian_from_name(const std::string& name);
std::string gsph_laplacian_name(GsphLaplacian laplacian);
// Isotropic: W(|r|, h_i). Axes: W(|S_i^-1 r|, h_i) with S_i = diag(dx_a,i / dx_i), the kernel
// stretched to the node's cell along each axis (the elliptical kernel of adaptive SPH); the same
// as Isotropic wherever the cell is square.
enum class KernelShape { Isotropic, Axes };
// "isotropic" | "axes"; throws InputError naming --kernel-shape otherwise.
KernelShape kernel_shape_from_name(const std::string& name);
std::string kernel_shape_name(KernelShape shape);

struct GsphParams {
  KernelType kernel = KernelType::W4;
  // Taylor order of the gradient rows at interior nodes: 2, the paper's joint system (exact on
  // quadratics); 3 adds the cubic Taylor terms with the third kernel derivatives as test
  // functions (exact on cubics; on a symmetric stencil its error is O(h^4)). Boundary nodes, and
  // interior ones whose cubic moment matrix is singular, keep order 2; the Hessian and the
  // Laplacian rows are order 2's either way (their stability was measured for them; a fourth-order
  // Laplacian is GsphLaplacian::Quartic).
  int order = 2;
  double kappa = 0.0;  // h = kappa * dx; 0 selects default_kappa(kernel, dim)
  GsphForm form = GsphForm::Joint;
  GradHMode grad_h = GradHMode::Auto;
  KernelShape shape = KernelShape::Axes;
  GsphLaplacian laplacian = GsphLaplacian::Auto;
  // The form Auto stands for on this node set.
  GsphLaplacian laplacian_on(const NodeSet& nodes) const;

  double effective_kappa(int dim) const;
  void validate() const;  // throws InputError naming --kappa
};

// The smoothing-length ratios for which the joint-form GSPH Laplacian with Dirichlet
// boundaries has its whole spectrum in the left half plane on uniform nodes (SPEC §5; checked
// by tests/core/operators/test_stability.cpp). Measured on 9^2..41^2 and 9^3, 11^3 nodes: in 2D W3
// is stable up to kappa 1.2, W4 at 1.0-1.05 and 1.25 (not 1.1-1.2, nor 1.3 on 9^2 and 12^2 nodes),
// W5 up to 1.0; in 3D only W3 1.05, W4 1.0-1.05 and W5 0.95, just above the smallest kappa at
// which corner stencils are solvable. On randomly perturbed nodes no kappa was stable. On the
// eq-12 graded grid the defaults are stable with KernelShape::Axes and not with Isotropic.
// The advection operator -(a . grad) with Dirichlet walls must be stable too (its interior block
// has no eigenvalue with positive real part): in 2D W4 at 1.25 is not (+0.028/dx, a mode along the
// first row beside a wall; +0.003 at 1.2, rising with kappa). The pressure projection must couple
// pressure to velocity (tests/core/operators/test_stability.cpp): W4's interior gradient loses the
// modulated checkerboard at kappa 1.157, and from about 1.095 to 1.2 the pressure matrix of the
// graded cavity is near-singular on some grids (smallest singular values 1e-3..1e-11 on 33^2 to
// 129^2 where W3 has 0.7-0.8), so that the march diverges and Newton fails there. 2D W4 takes
// 1.08: its pressure coupling is 0.10-0.75 on every uniform and graded grid from 17^2 to 129^2,
// its advection spectrum is at rounding on 9^2, 17^2..33^2 (+2e-4 on 12^2, +1e-5 on 41^2), and
// it takes the positive Laplacian (GsphLaplacian::Auto), stable at every kappa, while the Taylor
// one is not at 1.08 (+0.17 on 17^2). W5 at 1.0 is slightly unstable too (+1.4e-4,
// +3.9e-2 at 1.05); 2D W5 takes 0.9, stable for both. 1D keeps W4 1.25 and W5 1.0 (stable there);
// in 3D W4 1.05 (+9e-4 on 9^3) and W5 0.95 (+2e-2) are not. No 3D W4 kappa is clean on every grid
// with solvable corners (1.0 fails at the corners of 7^3, 1.025 gives +4e-5 on 11^3). The 3D
// adaptive front failed with W4 at every kappa tried, from near-singular joint systems at a few
// adapted nodes; the gradient bound of gsph_weights.cpp widens those stencils, and W4 at 1.05
// runs it (docs/methods.md).
double default_kappa(KernelType kernel, int dim);

// h_i (kappa dx_i, per-node where widened) and its gradient computed with the GSPH gradient
// operator itself (without a grad-h term). variable is false when h is constant to rounding.
struct SmoothingLengthField {
  std::uint64_t version = 0;
  Eigen::VectorXd h;
  Eigen::MatrixXd grad;  // dim x N
  bool variable = false;
};
// grad h is computed at the stencils' active rows only (zero at the others). `kept` (if given)
// returns, for a node whose gradient is known already (a rebuild after an adaptation; given h),
// that gradient (dim values), else nullptr.
SmoothingLengthField smoothing_length_field(
    const NodeSet& nodes, const Stencils& stencils, const Kernel& kernel, const Eigen::VectorXd& h,
    const std::function<const double*(Index, const Eigen::VectorXd&)>* kept = nullptr);

// Kernel gradient with respect to x_i of W(x_i - x_j, h_i), gather form, for r = x_j - x_i;
// adds dW/dh * grad_h when grad_h is given (paper eq 11).
void kernel_gradient(const Kernel& kernel, int dim, const double* r, double h, const double* grad_h,
                     double* out);

}  // namespace meshfree
