#include "core/parallel/grid_block.hpp"

#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "core/common/errors.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/parallel/petsc_session.hpp"

namespace meshfree {

Index GridSplit::total() const {
  Index t = 1;
  for (int a = 0; a < dim(); ++a) t *= axis_nodes(a);
  return t;
}

void GridSplit::box(int part, std::array<int, 3>& lo, std::array<int, 3>& hi) const {
  const std::array<int, 3> c{part % procs[0], (part / procs[0]) % procs[1],
                             part / (procs[0] * procs[1])};
  for (int a = 0; a < 3; ++a) {
    lo[a] = a < dim() ? cuts[a][c[a]] : 0;
    hi[a] = a < dim() ? cuts[a][c[a] + 1] : 1;
  }
}

Index GridSplit::box_size(int part) const {
  std::array<int, 3> lo{}, hi{};
  box(part, lo, hi);
  return static_cast<Index>(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

namespace {

// The position of axis indices k in the box [lo, hi), x fastest.
Index index_in_box(const std::array<int, 3>& k, const std::array<int, 3>& lo,
                   const std::array<int, 3>& hi) {
  return (k[0] - lo[0]) +
         static_cast<Index>(hi[0] - lo[0]) * ((k[1] - lo[1]) + (hi[1] - lo[1]) * (k[2] - lo[2]));
}

}  // namespace

Index GridSplit::flat(const std::array<int, 3>& k) const {
  return k[0] + axis_nodes(0) * (k[1] + axis_nodes(1) * k[2]);
}

Index GridSplit::new_index(const std::array<int, 3>& k) const {
  std::array<int, 3> c{0, 0, 0};
  for (int a = 0; a < dim(); ++a)
    c[a] =
        static_cast<int>(std::upper_bound(cuts[a].begin(), cuts[a].end(), k[a]) - cuts[a].begin()) -
        1;
  const int part = c[0] + procs[0] * (c[1] + procs[1] * c[2]);
  std::array<int, 3> lo{}, hi{};
  box(part, lo, hi);
  return offsets[part] + index_in_box(k, lo, hi);
}

GridSplit split_grid(std::vector<std::vector<double>> axes, int parts) {
  GridSplit s;
  s.axes = std::move(axes);
  if (s.dim() < 1 || s.dim() > 3) throw RunError("split_grid: a grid of 1 to 3 axes");
  const long long total = s.total();
  // Every factorisation p0 p1 p2 = parts with p_a <= n_a; the smallest cut area (the faces
  // between boxes, in nodes) wins, then the one that splits the later axes more.
  long long best = std::numeric_limits<long long>::max();
  for (int p0 = 1; p0 <= parts; ++p0) {
    if (parts % p0 != 0) continue;
    for (int p1 = 1; p1 <= parts / p0; ++p1) {
      if ((parts / p0) % p1 != 0) continue;
      const std::array<int, 3> p{p0, p1, parts / p0 / p1};
      long long area = 0;
      bool fits = true;
      for (int a = 0; a < 3; ++a) {
        fits = fits && p[a] <= s.axis_nodes(a);
        area += static_cast<long long>(p[a] - 1) * (total / s.axis_nodes(a));
      }
      if (!fits) continue;
      if (area < best ||
          (area == best && std::tie(p[2], p[1]) > std::tie(s.procs[2], s.procs[1]))) {
        best = area;
        s.procs = p;
      }
    }
  }
  if (parts < 1 || best == std::numeric_limits<long long>::max()) {
    std::string shape;
    for (int a = 0; a < s.dim(); ++a) shape += (a ? " x " : "") + std::to_string(s.axis_nodes(a));
    throw InputError(
        "invalid number of processes " + std::to_string(parts) + " (mpirun -np) for the " + shape +
        " grid split into boxes by index range: it needs p_0 x p_1 x p_2 = " +
        std::to_string(parts) +
        " with at most as many boxes along an axis as it has nodes (or -mat_partitioning_type "
        "ptscotch, which splits the stencil graph instead)");
  }
  for (int a = 0; a < s.dim(); ++a) {
    const long long n = s.axis_nodes(a);
    for (int c = 0; c <= s.procs[a]; ++c) s.cuts[a].push_back(static_cast<int>(c * n / s.procs[a]));
  }
  s.offsets.assign(1, 0);
  for (int p = 0; p < parts; ++p) s.offsets.push_back(s.offsets.back() + s.box_size(p));
  return s;
}

namespace {

// True when every row's search reach (owned rows, then ghosts) ends before the first grid node
// outside the generated box [elo, ehi) along every axis that the box cuts.
bool reaches_inside(const GridSplit& split, const NodeSet& box_nodes, const DistributedBlock& b,
                    const std::vector<RowSearch>& searched, const std::array<int, 3>& elo,
                    const std::array<int, 3>& ehi) {
  for (std::size_t r = 0; r < searched.size(); ++r) {
    const double reach = searched[r].reach;
    const Index e = r < b.owned.size() ? b.owned[r] : b.ghosts[r - b.owned.size()];
    for (int a = 0; a < split.dim(); ++a) {
      const double x = box_nodes.coord(e, a);
      if (elo[a] > 0 && !(reach < x - split.axes[a][elo[a] - 1])) return false;
      if (ehi[a] < split.axis_nodes(a) && !(reach < split.axes[a][ehi[a]] - x)) return false;
    }
  }
  return true;
}

}  // namespace

DistributedBlock grid_block(const GridSplit& split, int part,
                            std::span<const WeightEngine* const> engines, int first_margin,
                            bool* tied) {
  if (engines.empty()) throw RunError("grid_block: no engine");
  if (part < 0 || part >= split.parts())
    throw RunError("grid_block: part " + std::to_string(part) + " of " +
                   std::to_string(split.parts()));
  std::array<int, 3> lo{}, hi{};
  split.box(part, lo, hi);
  int margin = first_margin;
  if (margin <= 0) {  // twice the support radius of the box's first node, in its smallest step
    const NodeSet first = tensor_grid_box(split.axes, lo, {lo[0] + 1, lo[1] + 1, lo[2] + 1});
    double radius = 0.0, step = first.spacing(0);
    for (const WeightEngine* e : engines)
      radius = std::max(radius, e->stencil_rule(first, 0).radius);
    for (int a = 0; a < split.dim(); ++a) step = std::min(step, first.axis_spacing(0, a));
    margin = 1 + static_cast<int>(std::ceil(2.0 * radius / step));
  }
  int largest_axis = 1;
  for (int a = 0; a < split.dim(); ++a) largest_axis = std::max(largest_axis, split.axis_nodes(a));
  for (;; margin *= 2) {
    std::array<int, 3> elo{0, 0, 0}, ehi{1, 1, 1};
    bool whole = true;
    for (int a = 0; a < split.dim(); ++a) {
      elo[a] = std::max(0, lo[a] - margin);
      ehi[a] = std::min(split.axis_nodes(a), hi[a] + margin);
      whole = whole && elo[a] == 0 && ehi[a] == split.axis_nodes(a);
    }
    const NodeSet box_nodes = tensor_grid_box(split.axes, elo, ehi);
    const std::array<int, 3> w{ehi[0] - elo[0], ehi[1] - elo[1], ehi[2] - elo[2]};
    std::vector<Index> owned;
    owned.reserve(static_cast<std::size_t>(split.box_size(part)));
    for (int k2 = lo[2]; k2 < hi[2]; ++k2)
      for (int k1 = lo[1]; k1 < hi[1]; ++k1)
        for (int k0 = lo[0]; k0 < hi[0]; ++k0)
          owned.push_back(index_in_box({k0, k1, k2}, elo, ehi));
    std::vector<RowSearch> searched;
    DistributedBlock b = block_owning(box_nodes, engines, std::move(owned), nullptr, &searched);
    // A margin that every search fits in, or the whole grid (bounded: the margin doubles up to
    // the longest axis).
    if (!whole && margin < largest_axis && !reaches_inside(split, box_nodes, b, searched, elo, ehi))
      continue;
    // A k-nearest cut through equidistant nodes is the tree's pick, and the box's tree is not the
    // whole grid's (the whole grid itself, in its own order, picks as the whole grid does). It
    // matters in an owned row that is not Dirichlet (a Dirichlet row's operator row is replaced
    // by its value, SPEC's direct insertion), and in a ghost's row where an engine's weights read
    // the neighbours' stencils (GSPH's h); elsewhere it changes only which nodes the halo holds.
    if (tied) {
      bool ghost_rows_matter = false;
      for (const WeightEngine* e : engines)
        ghost_rows_matter = ghost_rows_matter || !e->weights_are_local();
      *tied = false;
      for (std::size_t r = 0; r < searched.size() && !whole; ++r)
        if (searched[r].tied &&
            (r < b.owned.size() ? box_nodes.tag(b.owned[r]).kind != BoundaryKind::Dirichlet
                                : ghost_rows_matter))
          *tied = true;
    }
    // The generated box's numbering -> the whole grid's (node-set) and the new indices.
    auto axis_indices = [&](Index e) {
      return std::array<int, 3>{elo[0] + static_cast<int>(e % w[0]),
                                elo[1] + static_cast<int>((e / w[0]) % w[1]),
                                elo[2] + static_cast<int>(e / (static_cast<Index>(w[0]) * w[1]))};
    };
    for (Index& i : b.owned) i = split.flat(axis_indices(i));
    b.ghost_global.reserve(b.ghosts.size());
    for (Index& i : b.ghosts) {
      const std::array<int, 3> k = axis_indices(i);
      b.ghost_global.push_back(static_cast<int>(split.new_index(k)));
      i = split.flat(k);
    }
    b.global_count = split.total();
    b.partitioner = "grid";
    return b;
  }
}

std::optional<DistributedBlock> make_grid_block(const ProcessGroup& group,
                                                std::vector<std::vector<double>> axes,
                                                std::span<const WeightEngine* const> engines) {
  if (group.size < 2) throw RunError("make_grid_block: one process holds the whole grid itself");
  const GridSplit split = split_grid(std::move(axes), group.size);
  bool tied = false;
  DistributedBlock b = grid_block(split, group.rank, engines, 0, &tied);
  if (group.max(tied ? 1 : 0) > 0) return std::nullopt;
  b.owned_counts = group.gather(b.owned_count());
  b.ghost_counts = group.gather(static_cast<long>(b.ghosts.size()));
  return b;
}

bool graph_partitioner_requested() {
  PetscBool has = PETSC_FALSE;
  petsc_check(PetscOptionsHasName(nullptr, nullptr, "-mat_partitioning_type", &has),
              "PetscOptionsHasName");
  return has == PETSC_TRUE;
}

}  // namespace meshfree
