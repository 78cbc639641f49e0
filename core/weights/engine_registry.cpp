#include "core/weights/engine_registry.hpp"

#include <algorithm>
#include <functional>
#include <utility>

#include "core/common/errors.hpp"
#include "core/weights/sph_weights.hpp"

namespace meshfree {

namespace {

using Factory = std::function<std::unique_ptr<WeightEngine>(const MethodParams&, int)>;

const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> entries = {
      {"gsph",
       [](const MethodParams& p, int d) { return std::make_unique<GsphWeights>(p.gsph, d); }},
      {"sph", [](const MethodParams& p, int d) { return std::make_unique<SphWeights>(p.gsph, d); }},
      {"rbf", [](const MethodParams& p, int) { return std::make_unique<MultiquadricRbf>(p.mq); }},
      {"rbf-fd",
       [](const MethodParams& p, int) { return std::make_unique<RbfFdWeights>(p.rbf_fd); }},
  };
  return entries;
}

}  // namespace

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const auto& e : registry()) names.push_back(e.first);
  return names;
}

MethodParams neumann_row_method(const MethodParams& p) {
  MethodParams q = p;
  if (q.method == "rbf-fd") q.rbf_fd.poly_degree = std::min(q.rbf_fd.poly_degree, 2);
  return q;
}

void MethodParams::validate() const {
  for (const auto& e : registry())
    if (e.first == method) {
      gsph.validate();
      mq.validate();
      rbf_fd.validate();
      return;
    }
  std::string valid;
  for (const auto& n : method_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("invalid parameter --method = " + method + ": must be one of " + valid);
}

std::unique_ptr<WeightEngine> make_engine(const MethodParams& params, int dim) {
  params.validate();
  require_param(dim >= 1 && dim <= 3, "dim", dim, "1, 2 or 3");
  for (const auto& e : registry())
    if (e.first == params.method) return e.second(params, dim);
  throw InputError("invalid parameter --method = " + params.method);
}

}  // namespace meshfree
