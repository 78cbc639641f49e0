// Adaptive 2D and 3D Burgers (the analogues of paper Figure 8): v_t + (v.grad) v = nu lap v
// on the unit square with the exact travelling front u = v = 1/(1 + exp((x + y - t)/(2 nu))) as
// initial and Dirichlet data (substituting u = v = f(x + y - c t) gives c = 1). The nodes live in
// a CGAL Delaunay triangulation (adapt/delaunay_nodes.hpp): refined where max |second
// derivative of u| exceeds the threshold and coarsened behind the front; after every change the
// operators are rebuilt and (u, v) move to the new nodes by local RBF interpolation.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "adapt/dyadic_line.hpp"
#include "core/time/time_loop.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/run_output.hpp"

namespace meshfree {

struct Burgers2dParams : RunOutput {
  int dim = 2;  // 3: burgers3d-adaptive (Burgers3dAdaptiveParams)
  double nu = 0.005;
  int n0 = 33;        // initial lattice n0 x n0
  AdaptParams adapt;  // threshold 5, coarsen below 0.25, 3 levels (finest h0/8)
  // The paper's |d2u| (second-derivative), or scaled-second-derivative with the levels it asks for
  // directly (AdaptParams::direct_levels).
  std::string indicator = "second-derivative";
  double adapt_interval = 0.01;     // time between adaptation passes
  bool adaptive = true;             // false: the uniform n0 x n0 lattice throughout
  bool incremental_rebuild = true;  // copy the operator rows whose stencils did not change
  MethodParams method;              // RBF-FD, >= 25 nodes (GSPH: its positive Laplacian; 10-14x the
                                    // error, 1.7-3.1x with --gsph-order 3)
  TimeLoopParams time;              // output times default to 0.25, 0.5, ..., 1.5
  CheckpointParams checkpoint;      // --checkpoint-interval, --restart
  Burgers2dParams();
  void validate() const;
};

// burgers3d-adaptive: the same front in 3D, u = v = w = 1/(1 + exp((x + y + z -
// 1.5 t)/(2 nu))) (SPEC §6.3), on CGAL 3D Delaunay insertion and removal; nu 0.01, 17^3 lattice,
// 2 levels, output at t = 0.2 and 0.4.
struct Burgers3dAdaptiveParams : Burgers2dParams {
  Burgers3dAdaptiveParams();
};

struct Burgers2dExact {
  static double velocity(double x, double y, double t, double nu);  // u = v
};

struct Burgers2dSnapshot {
  // Over both components: max over the nodes, mean over the nodes, and the area-weighted mean
  // sum V_i |e_i| / sum V_i (the node mean weights refined regions by their node count).
  double t, max_error, l1_error, l1_area_error;
  Index nodes;
};

struct Burgers2dResult {
  std::vector<Burgers2dSnapshot> snapshots;  // at t = 0 and the output times
  Index max_nodes = 0;
  double max_error = 0.0;  // over the output times
  int inserted = 0, removed = 0;
  Index rows_copied = 0, rows_computed = 0;  // over every operator build of the run
  Json summary;
};

Burgers2dResult run_burgers2d_adaptive(const Burgers2dParams& params);
Burgers2dResult run_burgers3d_adaptive(const Burgers2dParams& params);  // params.dim == 3

}  // namespace meshfree
