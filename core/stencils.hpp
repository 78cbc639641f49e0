// Stencils: the neighbours of every node within its support radius, found with nanoflann
// (SPEC §1), stored compressed (CSR) with each row's indices ascending. Invariant: the node
// itself is in its stencil, and a stencil belongs to one NodeSet version.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/neighbour_search.hpp"
#include "core/weight_engine.hpp"

namespace meshfree {

struct Stencils {
  std::uint64_t version = 0;
  std::vector<int> offsets;    // size N + 1
  std::vector<Index> indices;  // ascending within each row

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

}  // namespace meshfree
