// Stencils: the neighbours of every node within its support radius, found with nanoflann
// (SPEC §1), stored compressed (CSR) with each row's indices ascending. Invariant: the node
// itself is in its stencil, and a stencil belongs to one NodeSet version.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/nodes/neighbour_search.hpp"
#include "core/weights/weight_engine.hpp"

namespace meshfree {

// How a stencil row was searched (build_stencils below).
struct RowSearch {
  double reach = 0.0;    // the distance within which the row's searches looked
  bool tied = false;     // a k-nearest search cut through nodes exactly as far as its k-th
  bool widened = false;  // the engine's radius was not enough (nearest-node fallback or growth)
};

struct Stencils {
  std::uint64_t version = 0;
  std::vector<int> offsets;    // size N + 1
  std::vector<Index> indices;  // ascending within each row
  // Rows [0, active) need weights; the others (a distributed run's outer halo, whose stencils
  // are cut off) only carry positions for their neighbours' rows. -1: every row.
  Index active = -1;
  // How each row was searched (RowSearch below), kept by build_stencils of the whole set so that
  // a rebuild after an adaptation can keep the rows nothing near them changed (rebuild_stencils).
  std::vector<RowSearch> searched;
  Index active_rows() const { return active < 0 ? size() : active; }

  Index size() const { return offsets.empty() ? 0 : static_cast<Index>(offsets.size()) - 1; }
  std::span<const Index> of(Index i) const {
    return {indices.data() + offsets[i], static_cast<std::size_t>(offsets[i + 1] - offsets[i])};
  }
  Index min_size() const;
  Index max_size() const;
  double mean_size() const;
};

// Builds the stencil of every node by the engine's rule (radius, nearest-node fallback), in
// parallel. Throws InputError naming the engine's radius parameter when a stencil has fewer
// nodes than the engine requires.
Stencils build_stencils(const NodeSet& nodes, const NeighbourSearch& search,
                        const WeightEngine& engine);
// The stencils of the listed nodes only (row r is node which[r]'s; members in the node set's
// numbering): what a process of a distributed run needs to find its halo. With `searched`, also
// how each row was searched (below).
// A row that is not tied is the same in any node set that holds every node within its reach,
// e.g. a generated part of a grid (core/parallel/grid_block); a tied one may differ.
Stencils build_stencils(const NodeSet& nodes, const NeighbourSearch& search,
                        const WeightEngine& engine, std::span<const Index> which,
                        std::vector<RowSearch>* searched = nullptr);

// The stencils of every node of a changed node set (after an adaptation pass), equal to
// build_stencils(nodes, search, engine), with the rows of the previous set kept where nothing
// within their reach changed: node i at old node old_of_new[i]'s position (-1: a new node), with
// the same spacings, volume and tag, a row that was not tied, and no node inserted, removed or
// changed within its reach. Only the other rows are searched, so the cost follows the changed
// nodes. `kept` (if given) gets 1 for each kept row, 0 for the others. old_stencils must be a
// whole-set build of `old`.
Stencils rebuild_stencils(const NodeSet& nodes, const NeighbourSearch& search,
                          const WeightEngine& engine, const NodeSet& old,
                          const Stencils& old_stencils, std::span<const Index> old_of_new,
                          std::vector<char>* kept = nullptr);

}  // namespace meshfree
