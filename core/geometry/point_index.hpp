// A set of points that grows one point at a time and answers "is any point within r of x":
// nanoflann's dynamic KD-tree (a forest of static trees merged as it grows, O(log^2 N) per
// insertion amortised). For the node generation's proximity tests.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

namespace meshfree {

class PointIndex {
 public:
  explicit PointIndex(int dim);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  void add(const Eigen::Vector3d& x);
  std::size_t size() const { return points_.size(); }
  // Whether some point lies closer than r to x (the search stops at the first it finds).
  bool any_within(const Eigen::Vector3d& x, double r) const;

 private:
  struct Cloud {
    const std::vector<Eigen::Vector3d>* points;
    std::size_t kdtree_get_point_count() const { return points->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i][d]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  struct Tree;
  int dim_;
  std::vector<Eigen::Vector3d> points_;
  Cloud cloud_{&points_};
  std::unique_ptr<Tree> tree_;
};

}  // namespace meshfree
