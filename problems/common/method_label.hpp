// Method labels of the derivative study (paper Figure 1): "gsph-W3", "gsph-W4", "gsph-W5",
// "sph-W4", "rbf-2dx", "rbf-3dx" (MQ-RBF with that support radius), "rbf-fd". A label fixes the
// method and its kernel or support; every other parameter comes from the base parameters.
#pragma once

#include <string>

#include "core/weights/engine_registry.hpp"

namespace meshfree {

MethodParams parse_method_label(const std::string& label, MethodParams base);

}  // namespace meshfree
