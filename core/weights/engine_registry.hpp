// The registry of derivative-weight engines: method names (gsph, sph, rbf, rbf-fd) to
// WeightEngine instances with their parameters. Adding a method is one new engine file plus one
// line here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/weights/gsph_engine.hpp"
#include "core/weights/multiquadric_rbf.hpp"
#include "core/weights/rbf_fd_weights.hpp"

namespace meshfree {

struct MethodParams {
  std::string method = "gsph";  // gsph | sph | rbf | rbf-fd
  GsphParams gsph;              // also read by sph (kernel, kappa, grad_h)
  MultiquadricParams mq;
  RbfFdParams rbf_fd;
  void validate() const;
};

std::vector<std::string> method_names();

// The method for the normal-derivative rows of Neumann nodes under explicit insertion: the
// same method, except that RBF-FD drops to quadratic polynomials. Measured (13^2-31^2 nodes,
// Neumann on one side): cubic RBF-FD Neumann rows made the heat operator unstable
// (max Re lambda = +2.0/dx^2 at 13^2, +3.9/dx^2 at 21^2), quadratic ones kept it stable with
// the cubic Laplacian inside.
MethodParams neumann_row_method(const MethodParams& p);
// An engine for node sets of dimension dim (GSPH's default kappa depends on it).
std::unique_ptr<WeightEngine> make_engine(const MethodParams& params, int dim);

}  // namespace meshfree
