// The registry of derivative-weight engines: method names (gsph, sph, rbf, rbf-fd) to
// WeightEngine instances with their parameters. Adding a method is one new engine file plus one
// line here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/gsph_weights.hpp"
#include "core/multiquadric_rbf.hpp"
#include "core/rbf_fd_weights.hpp"

namespace meshfree {

struct MethodParams {
  std::string method = "gsph";  // gsph | sph | rbf | rbf-fd
  GsphParams gsph;              // also read by sph (kernel, kappa, grad_h)
  MultiquadricParams mq;
  RbfFdParams rbf_fd;
  void validate() const;
};

std::vector<std::string> method_names();
// An engine for node sets of dimension dim (GSPH's default kappa depends on it).
std::unique_ptr<WeightEngine> make_engine(const MethodParams& params, int dim);

}  // namespace meshfree
