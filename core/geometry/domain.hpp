// A domain a user describes: primitives (core/geometry/shapes) combined in order by union and
// difference, with every piece of their boundaries named. The domain's boundary is where a
// primitive's boundary separates inside from outside of the combination; there its outward
// normal is the primitive's exact normal, turned round on a hole. Boundary parts are the
// distinct names; several pieces (of one or several primitives) may share a name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/geometry/shapes.hpp"

namespace meshfree {

enum class Combine { Union, Difference };

// A node of the domain's boundary: its point, the domain's outward unit normal and its part.
struct BoundaryPoint {
  Eigen::Vector3d x = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  int part = 0;
};

class Domain {
 public:
  explicit Domain(int dim) : dim_(dim) {}
  int dim() const { return dim_; }
  // Adds a primitive; the first must be a union. `label` names it in messages ("shape 2, disc
  // 'cylinder'").
  void add(std::unique_ptr<Shape> shape, Combine how, const std::string& label);

  bool contains(const Eigen::Vector3d& x) const;
  const std::vector<std::string>& part_names() const { return part_names_; }
  int part_index(const std::string& name) const;  // -1 when no part has that name
  // The distance from x to a part (the nearest of its pieces).
  double distance_to_part(int part, const Eigen::Vector3d& x) const;
  // The point of a part nearest x with the domain's outward normal there (the primitive's,
  // turned round where the primitive is cut out).
  BoundaryPoint nearest_on_part(int part, const Eigen::Vector3d& x) const;
  // The bounding box of the union of the primitives.
  Eigen::Vector3d lo() const { return lo_; }
  Eigen::Vector3d hi() const { return hi_; }

  // The boundary nodes at spacing about h: every primitive's samples that lie on the domain's
  // boundary, without the ones closer than h/2 to an earlier one (where primitives meet).
  // Throws InputError when a primitive adds nothing to the boundary or the boundary is empty.
  std::vector<BoundaryPoint> boundary_nodes(const SpacingField& h) const;

 private:
  struct Term {
    std::unique_ptr<Shape> shape;
    Combine how;
    std::string label;
    std::vector<int> part_of_piece;
  };
  // Inside the combination of the first `count` terms.
  bool inside_first(std::size_t count, const Eigen::Vector3d& x) const;
  int dim_;
  std::vector<Term> terms_;
  std::vector<std::string> part_names_;
  Eigen::Vector3d lo_ = Eigen::Vector3d::Constant(INFINITY),
                  hi_ = Eigen::Vector3d::Constant(-INFINITY);
};

}  // namespace meshfree
