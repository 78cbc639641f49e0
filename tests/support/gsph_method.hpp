// Test support: GSPH's method parameters for a kernel, a Laplacian and a gradient order, and the
// three kernels the GSPH tests run over.
#pragma once

#include "core/weights/engine_registry.hpp"

namespace meshfree::test {

inline MethodParams gsph_method(KernelType k, GsphLaplacian laplacian = GsphLaplacian::Auto,
                                int order = 2) {
  MethodParams p;
  p.gsph.kernel = k;
  p.gsph.laplacian = laplacian;
  p.gsph.order = order;
  return p;
}

inline constexpr KernelType kGsphKernels[] = {KernelType::W3, KernelType::W4, KernelType::W5};

}  // namespace meshfree::test
