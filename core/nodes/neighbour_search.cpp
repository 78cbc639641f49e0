#include "core/nodes/neighbour_search.hpp"

#include <nanoflann.hpp>

#include "core/common/errors.hpp"

namespace meshfree {

namespace {

// nanoflann's dataset adaptor: the three methods it needs, reading NodeSet's storage in place.
struct NodeSetAdaptor {
  const NodeSet& nodes;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(nodes.size()); }
  double kdtree_get_pt(std::size_t i, std::size_t axis) const {
    return nodes.coord(static_cast<Index>(i), static_cast<int>(axis));
  }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, NodeSetAdaptor>,
                                        NodeSetAdaptor, -1, Index>;

}  // namespace

struct NeighbourSearch::Tree {
  NodeSetAdaptor adaptor;
  KdTree index;
  explicit Tree(const NodeSet& nodes)
      : adaptor{nodes}, index(nodes.dim(), adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    index.buildIndex();
  }
};

NeighbourSearch::NeighbourSearch(const NodeSet& nodes)
    : nodes_(nodes), version_(nodes.version()), tree_(std::make_unique<Tree>(nodes)) {}

NeighbourSearch::~NeighbourSearch() = default;

void NeighbourSearch::check_version() const {
  if (nodes_.version() != version_)
    throw RunError("NeighbourSearch used after its node set changed: rebuild the index");
}

std::vector<Index> NeighbourSearch::within(const double* query, double radius) const {
  check_version();
  std::vector<std::pair<Index, double>> found;
  // nanoflann keeps distances strictly below the bound; widen it by a relative 1e-9 so that
  // nodes exactly on the support radius of a regular grid are found on every platform.
  const double r2 = radius * radius * (1.0 + 1e-9);
  tree_->index.radiusSearch(query, r2, found, nanoflann::SearchParams(32, 0.0f, true));
  std::vector<Index> out(found.size());
  for (std::size_t k = 0; k < found.size(); ++k) out[k] = found[k].first;
  return out;
}

std::vector<Index> NeighbourSearch::nearest(const double* query, Index k, bool* tied) const {
  check_version();
  k = std::min(k, nodes_.size());
  // With `tied`, one node more: is it exactly as far as the k-th?
  const std::size_t ask = static_cast<std::size_t>(tied && k < nodes_.size() ? k + 1 : k);
  std::vector<Index> idx(ask);
  std::vector<double> d2(ask);
  const auto n = tree_->index.knnSearch(query, ask, idx.data(), d2.data());
  if (tied) *tied = k > 0 && n == static_cast<std::size_t>(k) + 1 && d2[k] == d2[k - 1];
  idx.resize(std::min<std::size_t>(n, static_cast<std::size_t>(k)));
  return idx;
}

}  // namespace meshfree
