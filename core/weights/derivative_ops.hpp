// The operator set every weight engine produces: first derivatives, the d(d+1)/2
// second derivatives and the Laplacian, identified by Op. Second derivatives are ordered as
// the GSPH unknowns of SPEC §3: the d diagonal ones, then xy, xz, yz.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace meshfree {

// Value is the method's estimate of f itself (GSPH eq 1, SPH interpolation; the identity for
// the interpolating RBF methods); it is built only when asked for.
enum class Op : int { Dx, Dy, Dz, Dxx, Dyy, Dzz, Dxy, Dxz, Dyz, Laplacian, Value, Count };
constexpr int kOpCount = static_cast<int>(Op::Count);

inline int op_index(Op op) { return static_cast<int>(op); }

// Op of the first derivative along axis a.
inline Op first_derivative(int a) { return static_cast<Op>(a); }

// Axis pairs of the second derivatives in GSPH-unknown order for dimension dim.
std::vector<std::array<int, 2>> second_derivative_pairs(int dim);
// Op of the second derivative d^2/dx_a dx_b.
Op second_derivative(int a, int b);

// Every derivative operator that exists in dimension dim (2D: Dx Dy Dxx Dyy Dxy Laplacian).
std::vector<Op> ops_for_dim(int dim);
std::string op_name(Op op);  // "dx", "dxx", "laplacian", ...

}  // namespace meshfree
