// SPH kernels W3 (cubic spline, Monaghan 1992), W4 (quartic, Liu, Liu & Lam 2003) and W5
// (quintic spline, Morris et al. 1997) of SPEC §2: W(r, h) = C_d / h^d * f(r/h). Each is a
// stateless value type taking h per call, so a variable h(x) costs nothing extra. Invariant:
// the integral of W over R^d is 1 for every h and d = 1, 2, 3.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "core/common/errors.hpp"

namespace meshfree {

// Shared form of all kernels: W, dW/dr, d2W/dr2, d3W/dr3 and dW/dh from the shape f(q) and the
// normalisation C_d of the kernel type K.
template <class K>
struct KernelFunctions {
  static double alpha(double h, int dim) { return K::norm(dim) / std::pow(h, dim); }
  static double w(double r, double h, int dim) { return alpha(h, dim) * K::f(r / h); }
  static double dw_dr(double r, double h, int dim) { return alpha(h, dim) * K::df(r / h) / h; }
  static double d2w_dr2(double r, double h, int dim) {
    return alpha(h, dim) * K::d2f(r / h) / (h * h);
  }
  static double d3w_dr3(double r, double h, int dim) {
    return alpha(h, dim) * K::d3f(r / h) / (h * h * h);
  }
  // dW/dh at fixed r: d/dh [C h^-d f(r/h)] = -(C / h^(d+1)) (d f(q) + q f'(q)).
  static double dw_dh(double r, double h, int dim) {
    const double q = r / h;
    return -alpha(h, dim) / h * (dim * K::f(q) + q * K::df(q));
  }
};

struct KernelW3 : KernelFunctions<KernelW3> {
  static constexpr const char* name = "W3";
  static constexpr double support = 2.0;
  static double norm(int dim) {
    constexpr double pi = std::numbers::pi;
    return dim == 1 ? 2.0 / 3.0 : dim == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi;
  }
  static double f(double q) {
    if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0) return 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
    return 0.0;
  }
  static double df(double q) {
    if (q < 1.0) return -3.0 * q + 2.25 * q * q;
    if (q < 2.0) return -0.75 * (2.0 - q) * (2.0 - q);
    return 0.0;
  }
  static double d2f(double q) {
    if (q < 1.0) return -3.0 + 4.5 * q;
    if (q < 2.0) return 1.5 * (2.0 - q);
    return 0.0;
  }
  static double d3f(double q) {
    if (q < 1.0) return 4.5;
    if (q < 2.0) return -1.5;
    return 0.0;
  }
};

struct KernelW4 : KernelFunctions<KernelW4> {
  static constexpr const char* name = "W4";
  static constexpr double support = 2.0;
  static double norm(int dim) {
    constexpr double pi = std::numbers::pi;
    return dim == 1 ? 1.0 : dim == 2 ? 15.0 / (7.0 * pi) : 315.0 / (208.0 * pi);
  }
  static double f(double q) {
    if (q > 2.0) return 0.0;
    return 2.0 / 3.0 - 9.0 / 8.0 * q * q + 19.0 / 24.0 * q * q * q - 5.0 / 32.0 * q * q * q * q;
  }
  static double df(double q) {
    if (q > 2.0) return 0.0;
    return -9.0 / 4.0 * q + 19.0 / 8.0 * q * q - 5.0 / 8.0 * q * q * q;
  }
  static double d2f(double q) {
    if (q > 2.0) return 0.0;
    return -9.0 / 4.0 + 19.0 / 4.0 * q - 15.0 / 8.0 * q * q;
  }
  static double d3f(double q) {
    if (q > 2.0) return 0.0;
    return 19.0 / 4.0 - 15.0 / 4.0 * q;
  }
};

struct KernelW5 : KernelFunctions<KernelW5> {
  static constexpr const char* name = "W5";
  static constexpr double support = 3.0;
  static double norm(int dim) {
    constexpr double pi = std::numbers::pi;
    // 3D: 1/(120 pi). SPEC §2 (after Liu & Liu) gives 3/(359 pi), which integrates to 1.0028,
    // not 1 (tests/core/weights/test_kernels.cpp); 4 pi * int_0^3 q^2 f(q) dq = 120 pi exactly.
    return dim == 1 ? 1.0 / 120.0 : dim == 2 ? 7.0 / (478.0 * pi) : 1.0 / (120.0 * pi);
  }
  // f = sum_k c_k (s_k - q)_+^5 with (s, c) = (3, 1), (2, -6), (1, 15).
  static double f(double q) { return sum(q, 5, 1.0); }
  static double df(double q) { return sum(q, 4, -5.0); }
  static double d2f(double q) { return sum(q, 3, 20.0); }
  static double d3f(double q) { return sum(q, 2, -60.0); }

 private:
  static double sum(double q, int power, double factor) {
    constexpr double s[3] = {3.0, 2.0, 1.0};
    constexpr double c[3] = {1.0, -6.0, 15.0};
    double total = 0.0;
    for (int k = 0; k < 3; ++k)
      if (q < s[k]) total += c[k] * std::pow(s[k] - q, power);
    return factor * total;
  }
};

enum class KernelType { W3, W4, W5 };

// Runtime choice of kernel for the engines; dispatches to the value types above.
class Kernel {
 public:
  explicit Kernel(KernelType type) : type_(type) {}
  static Kernel from_name(const std::string& name);  // "W3", "W4", "W5"; InputError otherwise

  KernelType type() const { return type_; }
  std::string name() const;
  double support() const;  // support radius in units of h
  double w(double r, double h, int dim) const { return call<W>(r, h, dim); }
  double dw_dr(double r, double h, int dim) const { return call<DW>(r, h, dim); }
  double d2w_dr2(double r, double h, int dim) const { return call<D2W>(r, h, dim); }
  double d3w_dr3(double r, double h, int dim) const { return call<D3W>(r, h, dim); }
  double dw_dh(double r, double h, int dim) const { return call<DWH>(r, h, dim); }

 private:
  enum Which { W, DW, D2W, D3W, DWH };
  template <Which which, class K>
  static double eval(double r, double h, int dim) {
    if constexpr (which == W) return K::w(r, h, dim);
    if constexpr (which == DW) return K::dw_dr(r, h, dim);
    if constexpr (which == D2W) return K::d2w_dr2(r, h, dim);
    if constexpr (which == D3W) return K::d3w_dr3(r, h, dim);
    if constexpr (which == DWH) return K::dw_dh(r, h, dim);
  }
  template <Which which>
  double call(double r, double h, int dim) const {
    switch (type_) {
      case KernelType::W3:
        return eval<which, KernelW3>(r, h, dim);
      case KernelType::W4:
        return eval<which, KernelW4>(r, h, dim);
      case KernelType::W5:
        return eval<which, KernelW5>(r, h, dim);
    }
    return 0.0;
  }
  KernelType type_;
};

inline Kernel Kernel::from_name(const std::string& name) {
  if (name == "W3") return Kernel(KernelType::W3);
  if (name == "W4") return Kernel(KernelType::W4);
  if (name == "W5") return Kernel(KernelType::W5);
  throw InputError("invalid parameter --kernel = " + name + ": must be one of W3, W4, W5");
}

inline std::string Kernel::name() const {
  return type_ == KernelType::W3 ? "W3" : type_ == KernelType::W4 ? "W4" : "W5";
}

inline double Kernel::support() const {
  return type_ == KernelType::W5 ? KernelW5::support : KernelW3::support;
}

}  // namespace meshfree
