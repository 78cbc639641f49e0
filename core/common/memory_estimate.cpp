#include "core/common/memory_estimate.hpp"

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
  return bytes;
}

void require_memory_fits(double nodes, int dim, MemoryModel model, bool high_order_stencils,
                         const std::string& option, const std::string& value) {
  const double need = estimated_run_bytes(nodes, dim, model, high_order_stencils),
               have = machine_memory_bytes();
  if (need <= 0.9 * have) return;
  char msg[512];
  std::snprintf(msg, sizeof msg,
                "invalid parameter %s = %s: the run needs an estimated %.1f GB (%.3g nodes in "
                "%dD), more than 90%% of "
                "this machine's %.1f GB; choose a smaller %s",
                option.c_str(), value.c_str(), need / 1e9, nodes, dim, have / 1e9, option.c_str());
  throw InputError(msg);
}

}  // namespace meshfree
