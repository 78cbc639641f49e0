// The CGAL-backed adaptive 2D node set: refinement where the indicator exceeds the threshold,
// removal when it falls, level and grading bounds, no duplicates, boundary tags on the sides,
// dual-area volumes that tile the square, and RBF transfer to the new nodes exact on linears.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>

#include "adapt/delaunay_nodes.hpp"
#include "adapt/solution_transfer.hpp"
#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

namespace {

// Indicator 100 inside a disc of radius r about (0.3, 0.4), 0 elsewhere.
Eigen::VectorXd disc_indicator(const NodeSet& nodes, double r) {
  Eigen::VectorXd ind(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i)
    ind[i] = std::hypot(nodes.coord(i, 0) - 0.3, nodes.coord(i, 1) - 0.4) < r ? 100.0 : 0.0;
  return ind;
}

double min_distance(const NodeSet& nodes) {
  double d = 1e300;
  for (Index i = 0; i < nodes.size(); ++i)
    for (Index j = i + 1; j < nodes.size(); ++j)
      d = std::min(d, (nodes.point(i) - nodes.point(j)).norm());
  return d;
}

// The largest |a_ij - b_ij| of two operators.
double largest_difference(const SparseMatrix& a, const SparseMatrix& b) {
  const SparseMatrix diff = a - b;
  double worst = 0.0;
  for (int k = 0; k < diff.nonZeros(); ++k) worst = std::max(worst, std::abs(diff.valuePtr()[k]));
  return worst;
}

}  // namespace

TEST_CASE("Delaunay node set refines inside the marked disc and coarsens back",
          "[adapt][delaunay][quick]") {
  AdaptParams p;
  p.max_levels = 3;
  DelaunayNodes2d mesh(9, 0.0, 1.0, 3);
  REQUIRE(mesh.size() == 81);
  NodeSet nodes = mesh.node_set();
  CHECK(nodes.volumes().sum() == Approx(1.0).epsilon(1e-12));

  for (int pass = 0; pass < 4; ++pass) mesh.adapt(disc_indicator(nodes = mesh.node_set(), 0.15), p);
  nodes = mesh.node_set();
  const std::vector<int> lv = mesh.levels();
  INFO("nodes after refinement: " << nodes.size());
  CHECK(nodes.size() > 81 + 50);
  // The finest level sits inside the disc (up to the grading halo), none is finer than max_levels.
  int finest_inside = 0;
  for (Index i = 0; i < nodes.size(); ++i) {
    CHECK(lv[i] <= 3);
    const double r = std::hypot(nodes.coord(i, 0) - 0.3, nodes.coord(i, 1) - 0.4);
    if (lv[i] == 3) {
      CHECK(r < 0.15 + 2.0 * mesh.initial_spacing());
      if (r < 0.1) ++finest_inside;
    }
    if (r > 0.15 + 4.0 * mesh.initial_spacing()) CHECK(lv[i] == 0);
  }
  CHECK(finest_inside > 20);
  CHECK(min_distance(nodes) >= mesh.finest_spacing() * (1.0 - 1e-12));
  CHECK(nodes.volumes().sum() == Approx(1.0).epsilon(1e-12));
  // Grading: the lattice levels of triangulation neighbours differ by at most 2 (a coarse
  // lattice node keeps level 0 inside a refined patch; its desired level is graded instead).
  const auto nb = mesh.neighbours();
  for (Index i = 0; i < nodes.size(); ++i)
    for (Index j : nb[i]) {
      const double ratio = nodes.spacing(i) / nodes.spacing(j);
      CHECK(ratio < 4.0);
    }
  // Boundary nodes lie on their sides and carry the outward normal.
  for (Index i = 0; i < nodes.size(); ++i) {
    const BoundaryTag& tag = nodes.tag(i);
    const double x = nodes.coord(i, 0), y = nodes.coord(i, 1);
    const bool on = x == 0.0 || y == 0.0 || x == 1.0 || y == 1.0;
    CHECK((tag.kind == BoundaryKind::Dirichlet) == on);
    if (tag.on_side(0, false)) CHECK(x == 0.0);
    if (tag.on_side(1, true)) CHECK(y == 1.0);
    if (on && tag.sides == 1u) CHECK(tag.normal.x() == -1.0);
  }

  // Transfer to the refined nodes is exact on a linear field.
  const NodeSet coarse = DelaunayNodes2d(9, 0.0, 1.0, 3).node_set();
  Eigen::VectorXd lin(coarse.size());
  for (Index i = 0; i < coarse.size(); ++i)
    lin[i] = 1.0 + 2.0 * coarse.coord(i, 0) - 3.0 * coarse.coord(i, 1);
  const Eigen::VectorXd moved = transfer_field(coarse, lin, nodes);
  double err = 0.0;
  for (Index i = 0; i < nodes.size(); ++i)
    err = std::max(err,
                   std::abs(moved[i] - (1.0 + 2.0 * nodes.coord(i, 0) - 3.0 * nodes.coord(i, 1))));
  CHECK(err < 1e-10);

  // The indicator falls everywhere: one level per pass comes back, ending at the lattice.
  for (int pass = 0; pass < 4; ++pass) {
    const DelaunayNodes2d::Change c = mesh.adapt(Eigen::VectorXd::Zero(mesh.size()), p);
    CHECK(c.inserted == 0);
  }
  CHECK(mesh.size() == 81);
}

TEST_CASE("Delaunay node set respects the level bound of the pass", "[adapt][delaunay][quick]") {
  AdaptParams p;
  p.max_levels = 1;
  DelaunayNodes2d mesh(5, 0.0, 1.0, 4);
  for (int pass = 0; pass < 3; ++pass) mesh.adapt(Eigen::VectorXd::Constant(mesh.size(), 1e3), p);
  // Everywhere marked, one level allowed: the 9 x 9 lattice.
  CHECK(mesh.size() == 81);
  const NodeSet nodes = mesh.node_set();
  for (Index i = 0; i < nodes.size(); ++i)
    if (!nodes.is_boundary(i)) CHECK(nodes.spacing(i) == Approx(0.125).epsilon(1e-12));
  CHECK(nodes.volumes().sum() == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("incremental operator rebuild after a refinement pass equals a full rebuild bit for bit",
          "[adapt][delaunay]") {
  // Bit for bit, so that a restart (which builds every row afresh) continues the run exactly:
  // copied rows need the exact position and spacing, and local weights are computed on the
  // stencil in offset order (core/operators/operator_assembly.cpp).
  const Op want[] = {Op::Dx, Op::Dy, Op::Dxx, Op::Dyy, Op::Dxy, Op::Laplacian};
  for (const std::string method : {"rbf-fd", "rbf", "gsph"}) {
    MethodParams mp;
    mp.method = method;
    DelaunayNodes2d mesh(17, 0.0, 1.0, 2);
    const NodeSet before = mesh.node_set();
    auto old_engine = make_engine(mp, 2), engine = make_engine(mp, 2);
    Stencils old_stencils;
    const Operators old_ops = build_operators(before, *old_engine, want, nullptr, &old_stencils);
    AdaptParams p;
    p.max_levels = 2;
    mesh.adapt(disc_indicator(before, 0.15), p);
    const NodeSet after = mesh.node_set();
    Stencils full_stencils, kept_stencils;
    const Operators full = build_operators(after, *engine, want, nullptr, &full_stencils);
    const PreviousBuild prev{&before, &old_stencils, &old_ops, {}, old_engine.get(), {}};
    ReuseStats reuse;
    const Operators incremental =
        build_operators(after, *engine, want, nullptr, &kept_stencils, &prev, &reuse);
    INFO(method << ": " << reuse.copied << " rows copied, " << reuse.computed << " computed, "
                << reuse.stencils_kept << " stencils kept of " << after.size());
    CHECK(reuse.copied + reuse.computed == after.size());
    // The stencils kept from the previous set (core/weights/stencils.hpp rebuild_stencils) are the
    // ones a search gives, for every engine; a third of the set or more is far from the refined
    // disc.
    CHECK(kept_stencils.offsets == full_stencils.offsets);
    CHECK(kept_stencils.indices == full_stencils.indices);
    CHECK(reuse.stencils_kept > after.size() / 4);
    CHECK(reuse.stencils_kept < after.size());
    // GSPH copies a kept stencil's row where h_i and grad h_i are unchanged (grad h reads the
    // neighbours' h): fewer rows than the local engines, which need only the positions.
    CHECK(reuse.copied > after.size() / (method == "gsph" ? 5 : 4));
    CHECK(reuse.computed > 0);
    for (Op op : want) {
      INFO(op_name(op));
      CHECK(largest_difference(full[op], incremental[op]) == 0.0);
    }
  }
}

TEST_CASE(
    "incremental operator rebuild on a 3D Delaunay node set equals a full rebuild bit for bit",
    "[adapt][delaunay]") {
  // Before the exact criterion, rows were copied where the spacing (from summed dual volumes)
  // had moved in its last bits, and these runs differed by 1e-15 from a full rebuild's. Bit for
  // bit needs exact offsets between stencil members: a dyadic lattice (n0 = 2^k + 1 on [0, 1],
  // the adaptive cases' defaults); on 13^3 (spacing 1/12) translates differ in their last bits.
  const Op want[] = {Op::Dx, Op::Dy, Op::Dz, Op::Laplacian};
  MethodParams mp;
  mp.method = "rbf-fd";
  DelaunayNodes3d mesh(17, 0.0, 1.0, 1);  // dyadic: exact offsets (see the comment above)
  AdaptParams p;
  p.max_levels = 1;
  auto ball = [](const NodeSet& nodes, const Eigen::Vector3d& c, double r) {
    Eigen::VectorXd ind(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) ind[i] = (nodes.point(i) - c).norm() < r ? 100.0 : 0.0;
    return ind;
  };
  mesh.adapt(ball(mesh.node_set(), Eigen::Vector3d(0.3, 0.3, 0.3), 0.2), p);
  const NodeSet before = mesh.node_set();
  auto engine = make_engine(mp, 3);
  Stencils old_stencils;
  const Operators old_ops = build_operators(before, *engine, want, nullptr, &old_stencils);
  mesh.adapt(ball(before, Eigen::Vector3d(0.75, 0.75, 0.75), 0.15), p);
  const NodeSet after = mesh.node_set();
  Stencils full_stencils, kept_stencils;
  const Operators full = build_operators(after, *engine, want, nullptr, &full_stencils);
  const PreviousBuild prev{&before, &old_stencils, &old_ops, {}, nullptr, {}};
  ReuseStats reuse;
  const Operators incremental =
      build_operators(after, *engine, want, nullptr, &kept_stencils, &prev, &reuse);
  INFO(reuse.copied << " rows copied, " << reuse.computed << " computed, " << reuse.stencils_kept
                    << " stencils kept of " << after.size());
  CHECK(reuse.copied > after.size() / 5);
  CHECK(kept_stencils.offsets == full_stencils.offsets);
  CHECK(kept_stencils.indices == full_stencils.indices);
  CHECK(reuse.stencils_kept > after.size() / 5);
  CHECK(reuse.stencils_kept < after.size());
  for (Op op : want) {
    INFO(op_name(op));
    CHECK(largest_difference(full[op], incremental[op]) == 0.0);
  }
}

TEST_CASE("3D Delaunay node set refines inside a marked ball and coarsens back",
          "[adapt][delaunay]") {
  AdaptParams p;
  p.max_levels = 2;
  DelaunayNodes3d mesh(5, 0.0, 1.0, 2);
  REQUIRE(mesh.size() == 125);
  const Eigen::MatrixXd original = mesh.lattice_points();
  auto ball = [](const NodeSet& nodes) {
    Eigen::VectorXd ind(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i)
      ind[i] = (nodes.point(i) - Eigen::Vector3d(0.5, 0.5, 0.25)).norm() < 0.3 ? 100.0 : 0.0;
    return ind;
  };
  NodeSet nodes = mesh.node_set();
  CHECK(nodes.volumes().sum() == Approx(1.0).epsilon(1e-12));
  for (int pass = 0; pass < 3; ++pass) {
    nodes = mesh.node_set();
    mesh.adapt(ball(nodes), p);
  }
  nodes = mesh.node_set();
  const std::vector<int> lv = mesh.levels();
  INFO("nodes after refinement: " << nodes.size());
  CHECK(nodes.size() > 125 + 100);
  int finest = 0;
  for (Index i = 0; i < nodes.size(); ++i) {
    CHECK(lv[i] <= 2);
    const double r = (nodes.point(i) - Eigen::Vector3d(0.5, 0.5, 0.25)).norm();
    if (lv[i] == 2) {
      ++finest;
      CHECK(r < 0.3 + 2.0 * mesh.initial_spacing());
    }
    if (r > 0.3 + 3.0 * mesh.initial_spacing()) CHECK(lv[i] == 0);
    // Tags: on the cube's faces exactly when the node is.
    const bool on = nodes.point(i).minCoeff() == 0.0 || nodes.point(i).maxCoeff() == 1.0;
    CHECK(nodes.is_boundary(i) == on);
  }
  CHECK(finest > 20);
  CHECK(min_distance(nodes) >= mesh.finest_spacing() * (1.0 - 1e-12));
  CHECK(nodes.volumes().sum() == Approx(1.0).epsilon(1e-12));
  // Transfer to the refined nodes is exact on a linear field.
  const NodeSet coarse = DelaunayNodes3d(5, 0.0, 1.0, 2).node_set();
  Eigen::VectorXd lin(coarse.size());
  for (Index i = 0; i < coarse.size(); ++i)
    lin[i] = 1.0 + coarse.coord(i, 0) - 2.0 * coarse.coord(i, 2);
  const Eigen::VectorXd moved = transfer_field(coarse, lin, nodes);
  double err = 0.0;
  for (Index i = 0; i < nodes.size(); ++i)
    err = std::max(err, std::abs(moved[i] - (1.0 + nodes.coord(i, 0) - 2.0 * nodes.coord(i, 2))));
  CHECK(err < 1e-10);
  for (int pass = 0; pass < 3; ++pass)
    CHECK(mesh.adapt(Eigen::VectorXd::Zero(mesh.size()), p).inserted == 0);
  CHECK(mesh.size() == 125);
  // Node conservation: refine-then-coarsen returns the original set, point for point.
  CHECK(mesh.lattice_points() == original);
}

TEST_CASE(
    "direct levels (the scaled indicator's rule): one pass reaches the level the indicator asks "
    "for",
    "[adapt][delaunay][quick]") {
  // with the +-1 rule a node climbs one level per pass; with direct levels the desired
  // level is own + ceil(log4(value / threshold)), so 100 x the threshold asks for 4 levels
  // (clamped to 3) at once, and a zero indicator sends every node back to level 0 in one pass.
  AdaptParams p;
  p.threshold = 1.0;
  p.max_levels = 3;
  for (bool direct : {false, true}) {
    p.direct_levels = direct;
    DelaunayNodes2d mesh(9, 0.0, 1.0, 3);
    const NodeSet nodes = mesh.node_set();
    Eigen::VectorXd ind = Eigen::VectorXd::Zero(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i)
      if (std::hypot(nodes.coord(i, 0) - 0.5, nodes.coord(i, 1) - 0.5) < 0.2) ind[i] = 100.0;
    mesh.adapt(ind, p);
    const std::vector<int> lv = mesh.levels();
    const int finest = *std::max_element(lv.begin(), lv.end());
    INFO((direct ? "direct" : "+-1") << ": " << mesh.size() << " nodes, finest level " << finest);
    CHECK(finest == (direct ? 3 : 1));
    if (direct) {
      const DelaunayNodes2d::Change c = mesh.adapt(Eigen::VectorXd::Zero(mesh.size()), p);
      CHECK(c.removed > 0);
      CHECK(mesh.size() == 81);
    }
  }
}

TEST_CASE(
    "3D Delaunay node set: the triangulation kept through insertions and removals is the one built "
    "afresh",
    "[adapt][delaunay][quick]") {
  // CGAL's 3D insertion and removal break the lattice's co-spherical ties by a symbolic
  // perturbation, so the triangulation is a function of the points alone; DelaunayNodes3d keeps
  // it between passes (no rebuild), and its volumes and simplices must equal a fresh build's.
  AdaptParams p;
  p.max_levels = 2;
  DelaunayNodes3d mesh(5, 0.0, 1.0, 2);
  auto ball = [](const NodeSet& nodes, const Eigen::Vector3d& c, double r) {
    Eigen::VectorXd ind(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) ind[i] = (nodes.point(i) - c).norm() < r ? 100.0 : 0.0;
    return ind;
  };
  // Refine about one centre, then move it: the second centre's passes insert and remove.
  const std::vector<Eigen::Vector3d> centres = {
      {0.3, 0.4, 0.5}, {0.3, 0.4, 0.5}, {0.6, 0.5, 0.4}, {0.7, 0.6, 0.4}, {0.7, 0.6, 0.4}};
  int inserted = 0, removed = 0;
  for (const Eigen::Vector3d& c : centres) {
    const auto change = mesh.adapt(ball(mesh.node_set(), c, 0.3), p);
    inserted += change.inserted;
    removed += change.removed;
    DelaunayNodes3d fresh(5, 0.0, 1.0, 2);
    fresh.restore(mesh.lattice_points());
    REQUIRE(fresh.size() == mesh.size());
    CHECK(fresh.simplices() == mesh.simplices());
    const NodeSet a = mesh.node_set(), b = fresh.node_set();
    CHECK((a.volumes() - b.volumes()).cwiseAbs().maxCoeff() == 0.0);
  }
  INFO("inserted " << inserted << ", removed " << removed);
  CHECK(inserted > 100);
  CHECK(removed > 20);
}
