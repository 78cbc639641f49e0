// A distributed run's generated part of a tensor grid (core/parallel/grid_block): the boxes cover
// every grid node exactly once, each box's new indices are one contiguous block, the process
// grid is the factorisation with the smallest cut, and a box's block generated from the box and
// a margin (started too small, so that it must grow) equals, node for node and stencil for
// stencil, the block that block_owning builds on the whole grid for the same owned nodes, for
// RBF-FD (stencils capped at the nearest nodes, whose ties the search ranks by index) and GSPH,
// in 2D and 3D, unless its KD-tree had to pick among equidistant nodes (a tie, reported: none
// on these 3D grids, some on the 2D one); the operator rows built on it are the whole grid block's
// rows exactly and the whole operator's to rounding.
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/common/errors.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/parallel/grid_block.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

TEST_CASE("the process grid of a grid split has the smallest cut and covers every node once",
          "[core][partition][quick]") {
  const std::vector<double> x = uniform_axis(0.0, 1.0, 9);
  CHECK(split_grid({x, x, x}, 2).procs ==
        std::array<int, 3>{1, 1, 2});  // along z: the serial numbering
  CHECK(split_grid({x, x, x}, 8).procs == std::array<int, 3>{2, 2, 2});
  CHECK(split_grid({x, x, x}, 12).procs == std::array<int, 3>{2, 2, 3});
  CHECK(split_grid({uniform_axis(0.0, 4.0, 33), x}, 4).procs ==
        std::array<int, 3>{4, 1, 1});                   // the long axis
  CHECK_THROWS_AS(split_grid({x, x}, 97), InputError);  // 97 boxes along one axis of 9 nodes
  const GridSplit s = split_grid({x, x, x}, 12);
  std::vector<int> owners(static_cast<std::size_t>(s.total()), 0);
  for (int p = 0; p < s.parts(); ++p) {
    std::array<int, 3> lo{}, hi{};
    s.box(p, lo, hi);
    // Each axis range holds floor or ceil of n / p_a nodes (9 = 4 + 5 in x and y, 3 + 3 + 3 in z).
    for (int a = 0; a < 3; ++a) {
      CHECK(hi[a] - lo[a] >= 9 / s.procs[a]);
      CHECK(hi[a] - lo[a] <= (9 + s.procs[a] - 1) / s.procs[a]);
    }
    CHECK(s.box_size(p) == (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]));
    for (int k2 = lo[2]; k2 < hi[2]; ++k2)
      for (int k1 = lo[1]; k1 < hi[1]; ++k1)
        for (int k0 = lo[0]; k0 < hi[0]; ++k0) {
          const Index g = s.new_index({k0, k1, k2});
          CHECK(g >= s.offsets[p]);
          CHECK(g < s.offsets[p + 1]);
          ++owners[s.flat({k0, k1, k2})];
        }
  }
  CHECK(std::all_of(owners.begin(), owners.end(), [](int c) { return c == 1; }));
  CHECK(s.offsets.back() == s.total());
}

TEST_CASE("a generated box's block equals the whole grid's block for its nodes",
          "[core][partition]") {
  struct Case {
    int dim, n, parts;
  };
  int tied_3d = 0, tied_2d = 0, same_blocks = 0;
  for (const Case c : {Case{3, 11, 2}, Case{3, 11, 4}, Case{3, 12, 8}, Case{3, 21, 2},
                       Case{2, 23, 3}, Case{2, 23, 6}}) {
    const std::vector<double> axis = uniform_axis(0.0, 1.0, c.n);
    const GridSplit split = split_grid(std::vector<std::vector<double>>(c.dim, axis), c.parts);
    const NodeSet whole = uniform_grid(c.dim, c.n);
    std::vector<Index> new_index(static_cast<std::size_t>(whole.size()));
    for (int k2 = 0; k2 < (c.dim == 3 ? c.n : 1); ++k2)
      for (int k1 = 0; k1 < c.n; ++k1)
        for (int k0 = 0; k0 < c.n; ++k0)
          new_index[split.flat({k0, k1, k2})] = split.new_index({k0, k1, k2});
    for (const char* name : {"rbf-fd", "gsph"}) {
      MethodParams method;
      method.method = name;
      method.gsph.kernel = KernelType::W3;
      const auto engine = make_engine(method, c.dim);
      const WeightEngine* engines[] = {engine.get()};
      const Op ops[] = {Op::Dx, Op::Laplacian};
      const Operators full = build_operators(whole, *engine, ops);
      for (int part = 0; part < c.parts; ++part) {
        INFO(c.dim << "D, " << c.n << " nodes an axis, part " << part << " of " << c.parts << ", "
                   << name);
        bool tied = false;
        const DistributedBlock g =
            grid_block(split, part, engines, 1, &tied);  // a margin of 1 node must grow
        if (tied) {  // the box's KD-tree picked among equidistant nodes in a row that matters
          ++(c.dim == 3 ? tied_3d : tied_2d);
          continue;
        }
        std::vector<Index> owned(g.owned.begin(), g.owned.end());
        for (std::size_t r = 0; r < owned.size(); ++r)
          REQUIRE(new_index[owned[r]] == split.offsets[part] + Index(r));
        const DistributedBlock w = block_owning(whole, engines, owned, &new_index);
        CHECK(g.partitioner == "grid");
        CHECK(g.global_count == whole.size());
        CHECK(!g.ghosts.empty());
        // Every row that is not Dirichlet has the whole grid's stencil, and its operator rows are
        // the whole operator's to rounding (the local systems list the members in another order;
        // RBF-FD's are ill-conditioned).
        auto members = [](const DistributedBlock& b, Index r) {
          std::vector<Index> m;
          for (Index j : b.local_stencils[0].of(r)) m.push_back(column_node(b, j));
          std::sort(m.begin(), m.end());
          return m;
        };
        const std::vector<SparseMatrix> rows = owned_row_operators(g, g.local, *engine, ops);
        bool same_stencils = true;
        double worst = 0.0;
        for (Index r = 0; r < g.owned_count(); ++r) {
          if (whole.tag(g.owned[r]).kind == BoundaryKind::Dirichlet) continue;
          same_stencils = same_stencils && members(g, r) == members(w, r);
          for (int o = 0; o < 2; ++o)
            for (SparseMatrix::InnerIterator it(rows[o], r); it; ++it)
              worst = std::max(
                  worst,
                  std::abs(it.value() - full[ops[o]].coeff(g.owned[r], column_node(g, it.col()))) /
                      std::max(1.0, std::abs(it.value())));
        }
        CHECK(same_stencils);
        INFO("largest relative difference from the whole operator " << worst);
        CHECK(worst < 1e-9);
        // Without a tie in a Dirichlet row either, the blocks are the same, node for node and
        // stencil for stencil, and so are their operators, bit for bit.
        if (g.ghosts != w.ghosts || g.local_stencils[0].offsets != w.local_stencils[0].offsets ||
            g.local_stencils[0].indices != w.local_stencils[0].indices)
          continue;
        ++same_blocks;
        CHECK(g.ghost_global == w.ghost_global);
        REQUIRE(g.local.size() == w.local.size());
        bool same_nodes = true;
        for (Index i = 0; i < g.local.size(); ++i)
          same_nodes = same_nodes && g.local.point(i) == w.local.point(i) &&
                       g.local.spacing(i) == w.local.spacing(i) &&
                       g.local.volume(i) == w.local.volume(i) &&
                       g.local.tag(i).kind == w.local.tag(i).kind;
        CHECK(same_nodes);
        CHECK(g.local_stencils[0].active == w.local_stencils[0].active);
        const std::vector<SparseMatrix> same = owned_row_operators(w, w.local, *engine, ops);
        for (int o = 0; o < 2; ++o) CHECK((rows[o] - same[o]).norm() == 0.0);
      }
    }
  }
  // No tie that matters on these 3D grids (burgers3d's); the 2D grid of 23 has them (its RBF-FD
  // rows take the 30 nearest, cutting a shell of 8 equidistant nodes).
  CHECK(tied_3d == 0);
  CHECK(tied_2d > 0);
  CHECK(same_blocks >= 10);
}
