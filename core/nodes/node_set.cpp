#include "core/nodes/node_set.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"

namespace meshfree {

NodeSet::NodeSet(int dim) : dim_(dim) {
  require_param(dim >= 1 && dim <= 3, "dim", dim, "1, 2 or 3");
}

Index NodeSet::add(const Eigen::Ref<const Eigen::VectorXd>& x, double dx, double volume,
                   const BoundaryTag& tag) {
  if (x.size() != dim_) throw InputError("NodeSet::add: point has the wrong dimension");
  require_param(dx > 0.0, "node spacing dx", dx, "> 0");
  require_param(volume > 0.0, "node volume", volume, "> 0");
  const Index n = size();
  tensor_grid_ = false;
  for (int a = 0; a < dim_; ++a) x_.push_back(x[a]);
  dx_.push_back(dx);
  for (int a = 0; a < dim_; ++a) axis_dx_.push_back(dx);
  volume_.push_back(volume);
  tags_.push_back(tag);
  touch();
  return n;
}

void NodeSet::reserve(Index n) {
  x_.reserve(static_cast<std::size_t>(n) * dim_);
  dx_.reserve(n);
  axis_dx_.reserve(static_cast<std::size_t>(n) * dim_);
  volume_.reserve(n);
  tags_.reserve(n);
}

void NodeSet::set_tag(Index i, const BoundaryTag& tag) {
  tags_.at(i) = tag;
  touch();
}

void NodeSet::set_point(Index i, const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != dim_) throw InputError("NodeSet::set_point: point has the wrong dimension");
  for (int a = 0; a < dim_; ++a) x_[static_cast<std::size_t>(i) * dim_ + a] = x[a];
  tensor_grid_ = false;
  touch();
}

void NodeSet::set_spacing(Index i, double dx) {
  require_param(dx > 0.0, "node spacing dx", dx, "> 0");
  dx_[i] = dx;
  for (int a = 0; a < dim_; ++a) axis_dx_[static_cast<std::size_t>(i) * dim_ + a] = dx;
  touch();
}

void NodeSet::set_axis_spacings(Index i, const Eigen::Ref<const Eigen::VectorXd>& dx) {
  if (dx.size() != dim_) throw InputError("NodeSet::set_axis_spacings: wrong dimension");
  for (int a = 0; a < dim_; ++a) {
    require_param(dx[a] > 0.0 && dx[a] <= dx_[i] * (1.0 + 1e-12), "axis spacing", dx[a],
                  "in (0, dx] of the node");
    axis_dx_[static_cast<std::size_t>(i) * dim_ + a] = dx[a];
  }
  touch();
}

bool NodeSet::has_anisotropic_spacing() const {
  for (std::size_t k = 0; k < axis_dx_.size(); ++k)
    if (std::abs(axis_dx_[k] - dx_[k / dim_]) > 1e-12 * dx_[k / dim_]) return true;
  return false;
}

std::vector<Index> NodeSet::nodes_of_kind(BoundaryKind kind) const {
  std::vector<Index> out;
  for (Index i = 0; i < size(); ++i)
    if (tags_[i].kind == kind) out.push_back(i);
  return out;
}

double NodeSet::min_spacing() const {
  return dx_.empty() ? 0.0 : *std::min_element(dx_.begin(), dx_.end());
}
double NodeSet::max_spacing() const {
  return dx_.empty() ? 0.0 : *std::max_element(dx_.begin(), dx_.end());
}

}  // namespace meshfree
