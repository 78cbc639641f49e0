// Adaptive 2D Burgers front: the CGAL-adapted run against the exact travelling front,
// and against a uniform lattice with four times its largest node count. Measured (nu = 0.01,
// 17^2 lattice, 3 levels, t = 0.25): adaptive 1559 nodes, max error 1.38e-3, area-weighted L1
// 4.2e-5; uniform 79^2 = 6241 nodes, max error 4.66e-3, L1 5.2e-5.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "problems/cases/burgers2d_adaptive.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

Burgers2dResult front(int n0, bool adaptive, const std::string& method = "rbf-fd",
                      int gsph_order = 2, GsphLaplacian laplacian = GsphLaplacian::Auto,
                      KernelType kernel = KernelType::W3) {
  Burgers2dParams p;
  p.method.method = method;
  p.method.gsph.kernel = kernel;
  p.method.gsph.order = gsph_order;
  p.method.gsph.laplacian = laplacian;
  p.nu = 0.01;
  p.n0 = n0;
  p.adaptive = adaptive;
  p.time.output_times = {0.25};
  p.write_vtk = false;
  p.out =
      fs::path(MESHFREE_TEST_SCRATCH) /
      ("burgers2d_" + method + std::to_string(n0) + (adaptive ? "a" : "u") + "_o" +
       std::to_string(gsph_order) + "_" + gsph_laplacian_name(laplacian) + Kernel(kernel).name());
  fs::remove_all(p.out);
  return run_burgers2d_adaptive(p);
}

// The small 3D front of the tests: 9^3 lattice, nu = 0.02, GSPH with W3 unless told.
Burgers2dResult front3d(const std::string& method, int levels, std::vector<double> times,
                        bool incremental, const std::string& name,
                        KernelType kernel = KernelType::W3) {
  Burgers3dAdaptiveParams p;
  p.method.method = method;
  p.method.gsph.kernel = kernel;
  p.nu = 0.02;
  p.n0 = 9;
  p.adapt.max_levels = levels;
  p.time.output_times = std::move(times);
  p.incremental_rebuild = incremental;
  p.write_vtk = false;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / name;
  fs::remove_all(p.out);
  return run_burgers3d_adaptive(p);
}

}  // namespace

TEST_CASE("adaptive 2D Burgers front beats a uniform grid with four times the nodes",
          "[problems][burgers2d]") {
  const Burgers2dResult a = front(17, true);
  REQUIRE(a.snapshots.size() == 2);
  const int n_uniform = static_cast<int>(std::ceil(std::sqrt(4.0 * a.max_nodes)));
  const Burgers2dResult u = front(n_uniform, false);
  INFO("adaptive: " << a.max_nodes << " nodes, max error " << a.max_error << ", L1(area) "
                    << a.snapshots.back().l1_area_error << "; uniform " << n_uniform
                    << "^2: max error " << u.max_error << ", L1(area) "
                    << u.snapshots.back().l1_area_error);
  CHECK(a.inserted > 0);
  CHECK(a.removed > 0);  // the lattice behind the front coarsens again
  CHECK(a.max_nodes < 17 * 17 * 8);
  CHECK(a.max_error < 2e-3);
  CHECK(a.max_error <= u.max_error);
  CHECK(a.snapshots.back().l1_area_error <= u.snapshots.back().l1_area_error);
}

TEST_CASE(
    "adaptive 2D Burgers front with GSPH on the CGAL-adapted nodes, every kernel at its default",
    "[problems][burgers2d][gsph-scattered]") {
  // GSPH runs where the adaptivity goes. Measured (the setting above, each kernel at
  // its 2D default kappa, the positive Laplacian): W3 1578 nodes, max error 1.45e-2,
  // area-weighted L1 1.9e-4; W4 (kappa 1.08) 1671, 1.46e-2, 2.0e-4; W5 (kappa 0.9) 1681, 1.54e-2,
  // 2.3e-4; against RBF-FD's 1.38e-3 and 4.2e-5 (GSPH's second-order gradient against the
  // cubic RBF-FD across a front about ten spacings wide). With the paper's Taylor Laplacian the
  // run leaves the range [0, 1] within the first steps.
  for (KernelType k : {KernelType::W3, KernelType::W4, KernelType::W5}) {
    const Burgers2dResult g = front(17, true, "gsph", 2, GsphLaplacian::Auto, k);
    REQUIRE(g.snapshots.size() == 2);
    INFO("gsph-" << Kernel(k).name() << ": " << g.max_nodes << " nodes, max error " << g.max_error
                 << ", L1(area) " << g.snapshots.back().l1_area_error);
    CHECK(g.inserted > 0);
    CHECK(g.removed > 0);
    CHECK(g.max_nodes < 17 * 17 * 8);
    CHECK(g.max_error < 2e-2);
    CHECK(g.snapshots.back().l1_area_error < 3e-4);
  }
}

TEST_CASE(
    "GSPH's order-3 gradient and quartic Laplacian bring the adapted 2D front to RBF-FD's error",
    "[problems][burgers2d][gsph-scattered][gsph-quartic]") {
  // Measured (the setting above): GSPH-W3 --gsph-order 3 1582 nodes, max error 2.33e-3,
  // area-weighted L1 6.1e-5, against RBF-FD's 1559 nodes, 1.38e-3 and 4.2e-5 (1.7x), where the
  // order-2 gradient gives 1.45e-2 (10.5x): the front's error was the gradient's. Adding
  // --gsph-laplacian quartic: 1578 nodes, 7.5e-4 and 3.3e-5: with the gradient exact on cubics,
  // the order-2 Laplacian's error was what remained.
  const Burgers2dResult g3 = front(17, true, "gsph", 3);
  const Burgers2dResult g2 = front(17, true, "gsph", 2);
  const Burgers2dResult q = front(17, true, "gsph", 3, GsphLaplacian::Quartic);
  const Burgers2dResult r = front(17, true, "rbf-fd");
  INFO("gsph-W3 order 3: " << g3.max_nodes << " nodes, max error " << g3.max_error
                           << "; order 2: " << g2.max_nodes << ", " << g2.max_error
                           << "; order 3 quartic: " << q.max_nodes << ", " << q.max_error
                           << "; rbf-fd: " << r.max_nodes << ", " << r.max_error);
  CHECK(g3.max_nodes < 1.2 * r.max_nodes);
  CHECK(g3.max_error < 3.0 * r.max_error);
  CHECK(g2.max_error > 3.0 * g3.max_error);
  CHECK(g3.snapshots.back().l1_area_error < 2.0 * r.snapshots.back().l1_area_error);
  CHECK(q.max_nodes < 1.1 * r.max_nodes);
  CHECK(q.max_error < 0.7 * r.max_error);
  CHECK(q.max_error < 0.5 * g3.max_error);
  CHECK(q.snapshots.back().l1_area_error < r.snapshots.back().l1_area_error);
}

TEST_CASE("adaptive 3D Burgers front (burgers3d-adaptive) on CGAL 3D insertion and removal",
          "[problems][burgers3d-adaptive]") {
  // Measured (9^3 lattice, 1 level, nu = 0.02, t = 0.2): RBF-FD 1173 nodes, max error
  // 3.29e-2 (2.91e-2 in an earlier version), volume-weighted L1 7.0e-4; GSPH-W3 1440 nodes, 1.26e-1
  // and 1.3e-3. The uniform 17^3 lattice (the finest spacing everywhere, 4913 nodes):
  // RBF-FD 2.79e-2 and 1.9e-4.
  for (const std::string method : {"rbf-fd", "gsph"}) {
    const std::string name = "burgers3d_adaptive_" + method;
    const Burgers2dResult r = front3d(method, 1, {0.1, 0.2}, true, name);
    REQUIRE(r.snapshots.size() == 3);
    INFO(method << ": " << r.max_nodes << " nodes, max error " << r.max_error << ", L1(volume) "
                << r.snapshots.back().l1_area_error);
    CHECK(r.inserted > 0);
    CHECK(r.max_nodes > 9 * 9 * 9);
    CHECK(r.max_nodes < 17 * 17 * 17 / 2);
    CHECK(r.summary["parameters"]["insertion"].get<std::string>().find("triangulation_3") !=
          std::string::npos);
    CHECK(fs::exists(fs::path(MESHFREE_TEST_SCRATCH) / name / "node_count.csv"));
    const bool gsph = method == "gsph";
    CHECK(r.max_error < (gsph ? 0.15 : 0.035));
    CHECK(r.snapshots.back().l1_area_error < (gsph ? 1.5e-3 : 1e-3));
  }
}

TEST_CASE("adaptive 3D Burgers front with GSPH's W4 and W5 at their 3D defaults",
          "[problems][burgers3d-adaptive]") {
  // Measured (the setting above): W4 (kappa 1.05) 1436 nodes, max error 1.17e-1,
  // volume-weighted L1 9.6e-4; W5 (0.95) 1238, 1.61e-1 and 1.1e-3 (W3: 1440, 1.26e-1, 1.3e-3). On
  // the default front (17^3, 2 levels, nu 0.01) W4 left [0, 1] at t = 0.23 before the gradient
  // bound of core/weights/gsph_weights.cpp (its joint rows near-singular at some adapted nodes;
  // tested in test_gsph_scattered.cpp); it now runs it, 8.60e-2 (validation runner).
  for (KernelType k : {KernelType::W4, KernelType::W5}) {
    const Burgers2dResult r =
        front3d("gsph", 1, {0.1, 0.2}, true, "burgers3d_adaptive_gsph_" + Kernel(k).name(), k);
    REQUIRE(r.snapshots.size() == 3);
    INFO(Kernel(k).name() << ": " << r.max_nodes << " nodes, max error " << r.max_error
                          << ", L1(volume) " << r.snapshots.back().l1_area_error);
    CHECK(r.inserted > 0);
    CHECK(r.max_nodes > 9 * 9 * 9);
    CHECK(r.max_error < 0.2);
    CHECK(r.snapshots.back().l1_area_error < 1.5e-3);
  }
}

TEST_CASE(
    "adaptive fronts: the incremental cycle keeps most stencils and rows and gives the full "
    "rebuild's run",
    "[problems][burgers3d-adaptive]") {
  // (cost of a pass proportional to the changed nodes): stencils kept where nothing
  // within their reach changed, GSPH's grad h and rows where h and grad h did not change, the 3D
  // triangulation kept between passes. The run must be the full rebuild's, number for number.
  // Measured (9^3, 2 levels, nu 0.02, t = 0.1; counts over every build, the setup's included):
  // RBF-FD keeps 5648 stencils of 12,859 rows (44 %) and copies 6328 rows (49 %); GSPH-W3 keeps
  // 31,846 of 71,801 (44 %) and copies 31,656 (44 %). A full rebuild keeps and copies none.
  for (const std::string method : {"rbf-fd", "gsph"}) {
    const Burgers2dResult inc =
        front3d(method, 2, {0.05, 0.1}, true, "burgers3d_cycle_" + method + "_i");
    const Burgers2dResult full =
        front3d(method, 2, {0.05, 0.1}, false, "burgers3d_cycle_" + method + "_f");
    const Json& a = inc.summary["metrics"]["adaptation"];
    const Json& b = full.summary["metrics"]["adaptation"];
    const double total_rows = a["rows_copied"].get<double>() + a["rows_computed"].get<double>();
    INFO(method << ": " << a["stencil_rows_kept"] << " stencils kept, " << a["rows_copied"]
                << " rows copied of " << total_rows << "; " << a["phase_seconds"]["changed_nodes"]
                << " nodes changed in " << a["phase_seconds"]["passes"] << " passes");
    REQUIRE(inc.snapshots.size() == full.snapshots.size());
    for (std::size_t k = 0; k < inc.snapshots.size(); ++k) {
      CHECK(inc.snapshots[k].nodes == full.snapshots[k].nodes);
      CHECK(inc.snapshots[k].max_error == full.snapshots[k].max_error);
      CHECK(inc.snapshots[k].l1_area_error == full.snapshots[k].l1_area_error);
    }
    CHECK(a["phase_seconds"]["changed_nodes"].get<long>() > 0);
    CHECK(b["rows_copied"].get<double>() == 0.0);
    CHECK(b["stencil_rows_kept"].get<double>() == 0.0);
    CHECK(a["stencil_rows_kept"].get<double>() > 0.3 * total_rows);
    CHECK(a["rows_copied"].get<double>() > 0.25 * total_rows);
  }
}
