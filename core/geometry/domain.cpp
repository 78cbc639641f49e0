#include "core/geometry/domain.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/geometry/point_index.hpp"

namespace meshfree {

void Domain::add(std::unique_ptr<Shape> shape, Combine how, const std::string& label) {
  if (shape->dim() != dim_)
    throw InputError(label + " is " + std::to_string(shape->dim()) + "D in a " +
                     std::to_string(dim_) + "D domain");
  if (terms_.empty() && how != Combine::Union)
    throw InputError(label + ": the first shape of a domain must be added, not subtracted");
  Term t{std::move(shape), how, label, {}};
  for (int k = 0; k < t.shape->piece_count(); ++k) {
    const std::string& name = t.shape->piece_name(k);
    if (name.empty()) throw InputError(label + ": every part of its boundary needs a name");
    int part = part_index(name);
    if (part < 0) {
      part = static_cast<int>(part_names_.size());
      part_names_.push_back(name);
    }
    t.part_of_piece.push_back(part);
  }
  if (how == Combine::Union) {
    lo_ = lo_.cwiseMin(t.shape->lo());
    hi_ = hi_.cwiseMax(t.shape->hi());
  }
  terms_.push_back(std::move(t));
}

bool Domain::inside_first(std::size_t count, const Eigen::Vector3d& x) const {
  bool in = false;
  for (std::size_t k = 0; k < count; ++k) {
    const Term& t = terms_[k];
    if (t.how == Combine::Union)
      in = in || t.shape->contains(x);
    else
      in = in && !t.shape->contains(x);
  }
  return in;
}

bool Domain::contains(const Eigen::Vector3d& x) const { return inside_first(terms_.size(), x); }

int Domain::part_index(const std::string& name) const {
  const auto at = std::find(part_names_.begin(), part_names_.end(), name);
  return at == part_names_.end() ? -1 : static_cast<int>(at - part_names_.begin());
}

double Domain::distance_to_part(int part, const Eigen::Vector3d& x) const {
  double d = INFINITY;
  for (const Term& t : terms_)
    for (int k = 0; k < t.shape->piece_count(); ++k)
      if (t.part_of_piece[k] == part) d = std::min(d, t.shape->distance(k, x));
  return d;
}

BoundaryPoint Domain::nearest_on_part(int part, const Eigen::Vector3d& x) const {
  BoundaryPoint best;
  double d = INFINITY;
  for (const Term& t : terms_)
    for (int k = 0; k < t.shape->piece_count(); ++k) {
      if (t.part_of_piece[static_cast<std::size_t>(k)] != part) continue;
      const BoundarySample s = t.shape->nearest(k, x);
      if ((s.x - x).norm() >= d) continue;
      d = (s.x - x).norm();
      best = {s.x, t.how == Combine::Union ? s.normal : Eigen::Vector3d(-s.normal), part};
    }
  return best;
}

std::vector<BoundaryPoint> Domain::boundary_nodes(const SpacingField& h) const {
  const double eps = 1e-9 * (hi_ - lo_).norm();
  std::vector<BoundaryPoint> out;
  PointIndex earlier(dim_);  // the nodes of the primitives before this one
  for (const Term& t : terms_) {
    const std::size_t first = out.size();
    for (const BoundarySample& s : t.shape->sample(h)) {
      // The domain's boundary: inside on one side of the primitive's boundary, outside on the
      // other. A corner's bisector normal may not point across an edge of another primitive,
      // so both sides are tested along it.
      const bool in_minus = contains(s.x - eps * s.normal),
                 in_plus = contains(s.x + eps * s.normal);
      if (in_minus == in_plus) continue;
      if (earlier.any_within(s.x, 0.5 * h(s.x))) continue;  // where primitives meet
      out.push_back({s.x, in_minus ? s.normal : Eigen::Vector3d(-s.normal),
                     t.part_of_piece[static_cast<std::size_t>(s.piece)]});
    }
    for (std::size_t k = first; k < out.size(); ++k) earlier.add(out[k].x);
    if (out.size() == first)
      throw InputError(t.label + " adds nothing to the domain's boundary (it lies inside " +
                       (t.how == Combine::Union ? "the shapes before it" : "no shape before it") +
                       " or outside the domain)");
  }
  if (out.empty()) throw InputError("the domain is empty");
  return out;
}

}  // namespace meshfree
