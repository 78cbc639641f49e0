#include "core/common/memory_estimate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/common/errors.hpp"

namespace meshfree {

double estimated_run_bytes(double nodes, int dim, MemoryModel model, bool high_order_stencils) {
  // Measured peaks (KB per node beyond the ~60 MB the libraries take): heat 2D RBF-FD 1.5,
  // burgers3d RBF-FD 14.5 and GSPH 5; cavity Newton at 65^2 GSPH 20 and RBF-FD 36, and RBF-FD
  // 67 at 257^2 (4.44 GB). Margin 1.25x.
  const double kb = 1024.0;
  double per_node = dim <= 1   ? 1.0 * kb
                    : dim == 2 ? (high_order_stencils ? 2.0 : 1.0) * kb
                               : (high_order_stencils ? 15.0 : 5.0) * kb;
  // Adaptive fronts, all nodes refined (burgers2d/3d-adaptive --threshold 1e-300): 2D GSPH 2.4 and
  // RBF-FD 4.8 KB a node at 66049 nodes (4.9 at 263169), 3D GSPH 8.1 and RBF-FD 23.6 at 35937.
  if (model == MemoryModel::Adaptive)
    per_node = dim <= 1   ? 1.0 * kb
               : dim == 2 ? (high_order_stencils ? 5.0 : 2.5) * kb
                          : (high_order_stencils ? 24.0 : 8.5) * kb;
  if (model == MemoryModel::Projection)
    per_node += (dim == 3 ? 40.0 : 8.0) * kb * std::pow(std::max(1.0, nodes / 4225.0), 0.25);
  if (model == MemoryModel::SteadyNewton)
    per_node += (high_order_stencils ? 36.0 : 20.0) * (dim == 3 ? 8.0 : 1.0) * kb *
                std::pow(std::max(1.0, nodes / 4225.0), 0.25);
  return 1.25 * (64.0 * kb * kb + nodes * per_node);
}

double machine_memory_bytes() {
  double bytes =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");  // cgroup v2; "max" when unlimited
  double limit = 0.0;
  if (cgroup >> limit && limit > 0.0) bytes = std::min(bytes, limit);
  struct rlimit as {};  // ulimit -v: the address space is at least the resident size
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
    bytes = std::min(bytes, static_cast<double>(as.rlim_cur));
  return bytes;
}

double max_nodes_fitting(int dim, MemoryModel model, bool high_order_stencils) {
  const double have = memory_share * machine_memory_bytes();
  if (estimated_run_bytes(1.0, dim, model, high_order_stencils) > have) return 0.0;
  double lo = 1.0, hi = 2.0;  // the estimate grows with the node count: bisect on it
  while (estimated_run_bytes(hi, dim, model, high_order_stencils) <= have && hi < 1e15) hi *= 2.0;
  for (int k = 0; k < 60 && hi - lo > 1.0; ++k) {
    const double mid = 0.5 * (lo + hi);
    (estimated_run_bytes(mid, dim, model, high_order_stencils) <= have ? lo : hi) = mid;
  }
  return std::floor(lo);
}

void require_memory_fits(double nodes, int dim, MemoryModel model, bool high_order_stencils,
                         const std::string& option, const std::string& value) {
  const double need = estimated_run_bytes(nodes, dim, model, high_order_stencils),
               have = machine_memory_bytes();
  if (need <= memory_share * have) return;
  char msg[512];
  std::snprintf(msg, sizeof msg,
                "invalid parameter %s = %s: the run needs an estimated %.1f GB (%.3g nodes in "
                "%dD), more than 90%% of "
                "this machine's %.1f GB; choose a smaller %s",
                option.c_str(), value.c_str(), need / 1e9, nodes, dim, have / 1e9, option.c_str());
  throw InputError(msg);
}

}  // namespace meshfree
