#include "problems/common/method_label.hpp"

#include <cstdlib>

#include "core/common/errors.hpp"

namespace meshfree {

MethodParams parse_method_label(const std::string& label, MethodParams base) {
  auto bad = [&]() {
    return InputError("invalid parameter --methods entry " + label +
                      ": must be gsph-W3|gsph-W4|gsph-W5, sph-W3|sph-W4|sph-W5, rbf-<s>dx "
                      "(s = support radius in units of dx, e.g. rbf-3dx) or rbf-fd");
  };
  if (label == "rbf-fd") {
    base.method = "rbf-fd";
  } else if (label.rfind("gsph-", 0) == 0 || label.rfind("sph-", 0) == 0) {
    const auto dash = label.find('-');
    base.method = label.substr(0, dash);
    const std::string k = label.substr(dash + 1);
    if (k != "W3" && k != "W4" && k != "W5") throw bad();
    base.gsph.kernel = Kernel::from_name(k).type();
  } else if (label.rfind("rbf-", 0) == 0 && label.size() > 6 &&
             label.compare(label.size() - 2, 2, "dx") == 0) {
    const std::string num = label.substr(4, label.size() - 6);
    char* end = nullptr;
    const double s = std::strtod(num.c_str(), &end);
    if (end == num.c_str() || *end != '\0') throw bad();
    base.method = "rbf";
    base.mq.support_factor = s;
  } else {
    throw bad();
  }
  base.validate();
  return base;
}

}  // namespace meshfree
