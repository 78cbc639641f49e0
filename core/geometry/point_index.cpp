#include "core/geometry/point_index.hpp"

#include <cmath>
#include <nanoflann.hpp>

namespace meshfree {

struct PointIndex::Tree {
  using Index =
      nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                                 -1, std::size_t>;
  Index index;
  Tree(int dim, const Cloud& cloud)
      : index(dim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

PointIndex::PointIndex(int dim) : dim_(dim), tree_(std::make_unique<Tree>(dim, cloud_)) {}

PointIndex::~PointIndex() = default;

void PointIndex::add(const Eigen::Vector3d& x) {
  points_.push_back(x);
  tree_->index.addPoints(points_.size() - 1, points_.size() - 1);
}

namespace {

// A nanoflann result set that holds one bit: a point closer than sqrt(r2) was found. Once it
// is, its worst distance is below every distance, so the searches of the remaining subtrees
// (and trees of the forest) stop at once.
struct AnyCloser {
  using DistanceType = double;
  using IndexType = std::size_t;
  double r2;
  bool found = false;
  std::size_t size() const { return found ? 1 : 0; }
  bool full() const { return true; }
  bool addPoint(double d2, std::size_t) {
    if (d2 < r2) found = true;
    return !found;
  }
  double worstDist() const { return found ? -1.0 : r2; }
};

}  // namespace

bool PointIndex::any_within(const Eigen::Vector3d& x, double r) const {
  if (points_.empty()) return false;
  AnyCloser result{r * r};
  tree_->index.findNeighbors(result, x.data(), nanoflann::SearchParams());
  return result.found;
}

}  // namespace meshfree
