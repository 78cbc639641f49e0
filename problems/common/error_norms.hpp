// Error norms over node subsets: max and RMS of (approx - exact) over all nodes, over interior
// (untagged) nodes and over boundary nodes; the figures every problem reports.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/nodes/node_set.hpp"

namespace meshfree {

struct ErrorNorms {
  double max_all = 0.0, rms_all = 0.0;
  double max_interior = 0.0, rms_interior = 0.0;
  double max_boundary = 0.0, rms_boundary = 0.0;
  double mean_abs_all = 0.0;  // the L1 error of SPEC §6.3
};

ErrorNorms error_norms(const NodeSet& nodes, const Eigen::Ref<const Eigen::VectorXd>& approx,
                       const Eigen::Ref<const Eigen::VectorXd>& exact);

// Least-squares slope of log(error) against log(h): the observed order of convergence.
double observed_order(const std::vector<double>& h, const std::vector<double>& error);

}  // namespace meshfree
