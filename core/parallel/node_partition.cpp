#include "core/parallel/node_partition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>

#include "core/common/errors.hpp"

namespace meshfree {

namespace {

// The coordinate quantised to 21 bits (3 x 21 = 63 bits of Morton key in 3D).
constexpr int kBits = 21;

std::uint64_t spread_bits(std::uint64_t v, int dim) {
  std::uint64_t out = 0;
  for (int b = 0; b < kBits; ++b)
    if (v & (std::uint64_t{1} << b)) out |= std::uint64_t{1} << (b * dim);
  return out;
}

}  // namespace

int NodePartition::owner(Index new_idx) const {
  const auto it = std::upper_bound(offsets.begin(), offsets.end(), new_idx);
  return static_cast<int>(it - offsets.begin()) - 1;
}

void require_part_count(int parts, Index n) {
  if (parts < 1 || parts > n)
    throw InputError("invalid number of parts " + std::to_string(parts) + " for " +
                     std::to_string(n) + " nodes: must be 1 to the node count");
}

NodePartition partition_nodes(const NodeSet& nodes, int parts) {
  const Index n = nodes.size();
  require_part_count(parts, n);
  const int dim = nodes.dim();
  std::vector<double> lo(dim, INFINITY), hi(dim, -INFINITY);
  for (Index i = 0; i < n; ++i)
    for (int a = 0; a < dim; ++a) {
      lo[a] = std::min(lo[a], nodes.coord(i, a));
      hi[a] = std::max(hi[a], nodes.coord(i, a));
    }
  // One scale for every axis, so that the curve's cells are cubes.
  double extent = 0.0;
  for (int a = 0; a < dim; ++a) extent = std::max(extent, hi[a] - lo[a]);
  const double scale = extent > 0.0 ? ((std::uint64_t{1} << kBits) - 1) / extent : 0.0;
  std::vector<std::uint64_t> key(n);
  for (Index i = 0; i < n; ++i) {
    std::uint64_t k = 0;
    for (int a = 0; a < dim; ++a) {
      const auto q = static_cast<std::uint64_t>(std::llround((nodes.coord(i, a) - lo[a]) * scale));
      k |= spread_bits(q, dim) << a;
    }
    key[i] = k;
  }
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return key[a] < key[b]; });
  return partition_nodes_in_order(std::move(order), parts);
}

NodePartition partition_nodes_in_order(std::vector<Index> order, int parts) {
  const Index n = static_cast<Index>(order.size());
  require_part_count(parts, n);
  NodePartition p;
  p.order = std::move(order);
  p.new_index.resize(n);
  for (Index k = 0; k < n; ++k) p.new_index[p.order[k]] = k;
  p.offsets.resize(parts + 1);
  for (int q = 0; q <= parts; ++q)
    p.offsets[q] = static_cast<Index>((static_cast<long long>(n) * q) / parts);
  return p;
}

std::vector<Index> halo_nodes(const NodePartition& partition, const Stencils& stencils, int part) {
  if (part < 0 || part >= partition.parts())
    throw RunError("halo_nodes: part " + std::to_string(part) + " of " +
                   std::to_string(partition.parts()));
  if (stencils.size() != static_cast<Index>(partition.order.size()))
    throw RunError("halo_nodes: the stencils are not of the partitioned node set");
  const Index begin = partition.offsets[part], end = partition.offsets[part + 1];
  std::vector<Index> halo;
  for (Index k = begin; k < end; ++k)
    for (Index j : stencils.of(partition.order[k])) {
      const Index nj = partition.new_index[j];
      if (nj < begin || nj >= end) halo.push_back(j);
    }
  std::sort(halo.begin(), halo.end());
  halo.erase(std::unique(halo.begin(), halo.end()), halo.end());
  return halo;
}

}  // namespace meshfree
