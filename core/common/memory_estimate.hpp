// Up-front memory estimates: a run whose node count will not fit in this machine's memory is
// refused before it allocates (exit 2, naming the option, the estimate and the memory there
// is), rather than growing for minutes until the system kills it. The per-node figures are
// peak resident sizes measured on this project's runs (docs/methods.md, "Memory"), with a
// margin; sparse LU fill grows faster than the node count and is modelled as N^1.25.
#pragma once

#include <string>

namespace meshfree {

enum class MemoryModel {
  Explicit,      // operators and fields only (explicit steps, IMEX with iterative stage solves)
  Projection,    // plus a sparse LU of one scalar Poisson operator (the flow march)
  SteadyNewton,  // plus a sparse LU of the coupled (u, v, p[, T]) Jacobian
  Adaptive       // an adapted node set: its triangulation and the old and new operators at once
};

// Estimated peak bytes of a run with nodes nodes in dim dimensions; high_order_stencils for
// RBF-FD (its stencils are 2-3x wider than the kernel methods').
double estimated_run_bytes(double nodes, int dim, MemoryModel model, bool high_order_stencils);

// Physical memory of this machine in bytes (sysconf), capped by a cgroup limit and by the
// address-space limit (ulimit -v) when they are set.
double machine_memory_bytes();

// The share of machine_memory_bytes() a run may plan to use.
inline constexpr double memory_share = 0.9;

// The largest node count whose estimate fits in memory_share of machine_memory_bytes() (the
// bound an adaptive run refines up to; 0 when not even one node fits).
double max_nodes_fitting(int dim, MemoryModel model, bool high_order_stencils);

// InputError naming option = value when the estimate exceeds memory_share of
// machine_memory_bytes().
void require_memory_fits(double nodes, int dim, MemoryModel model, bool high_order_stencils,
                         const std::string& option, const std::string& value);

}  // namespace meshfree
