// NodeSet: scattered nodes in 1D/2D/3D with local spacing dx_i (for tensor grids also the step
// along each axis), volume V_i and boundary tags (SPEC §1). Invariant: every mutation bumps
// version(); stencils and operators remember the version they were built for and refuse to be
// used on a changed set.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace meshfree {

using Index = int;  // node index; Eigen's sparse StorageIndex is int as well

enum class BoundaryKind : std::uint8_t { Interior, Dirichlet, Neumann };

// A boundary tag: Dirichlet(value) or Neumann(normal derivative) with the outward unit normal.
struct BoundaryTag {
  BoundaryKind kind = BoundaryKind::Interior;
  double value = 0.0;                                // u for Dirichlet, du/dn for Neumann
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward; unused components are zero
  // Which sides of a box domain the node lies on: bit 2a for the low side of axis a, bit 2a+1
  // for the high side (a corner has several). Zero for nodes of non-box domains.
  std::uint8_t sides = 0;
  // The named boundary part of a user's domain (core/geometry/domain's part index); -1 on boxes.
  int part = -1;
  bool on_side(int axis, bool high) const { return (sides >> (2 * axis + (high ? 1 : 0))) & 1u; }
};

class NodeSet {
 public:
  explicit NodeSet(int dim);

  int dim() const { return dim_; }
  Index size() const { return static_cast<Index>(dx_.size()); }
  std::uint64_t version() const { return version_; }

  // Positions as a dim x N column-major matrix: column i is node i (contiguous for nanoflann).
  Eigen::Map<const Eigen::MatrixXd> positions() const {
    return Eigen::Map<const Eigen::MatrixXd>(x_.data(), dim_, size());
  }
  Eigen::Map<const Eigen::VectorXd> point(Index i) const {
    return Eigen::Map<const Eigen::VectorXd>(x_.data() + static_cast<std::size_t>(i) * dim_, dim_);
  }
  const double* point_data(Index i) const { return x_.data() + static_cast<std::size_t>(i) * dim_; }
  double coord(Index i, int axis) const { return x_[static_cast<std::size_t>(i) * dim_ + axis]; }
  double spacing(Index i) const { return dx_[i]; }
  // Spacing along one axis (the local step of a tensor grid in that direction); equal to
  // spacing(i) unless set, and never larger than it.
  double axis_spacing(Index i, int axis) const {
    return axis_dx_[static_cast<std::size_t>(i) * dim_ + axis];
  }
  // True when some node's axis spacings differ from its spacing (anisotropic cells).
  bool has_anisotropic_spacing() const;
  double volume(Index i) const { return volume_[i]; }
  Eigen::Map<const Eigen::VectorXd> spacings() const {
    return Eigen::Map<const Eigen::VectorXd>(dx_.data(), size());
  }
  Eigen::Map<const Eigen::VectorXd> volumes() const {
    return Eigen::Map<const Eigen::VectorXd>(volume_.data(), size());
  }
  const BoundaryTag& tag(Index i) const { return tags_[i]; }
  bool is_boundary(Index i) const { return tags_[i].kind != BoundaryKind::Interior; }

  // Appends a node; returns its index.
  Index add(const Eigen::Ref<const Eigen::VectorXd>& x, double dx, double volume,
            const BoundaryTag& tag = {});
  void set_tag(Index i, const BoundaryTag& tag);
  void set_point(Index i, const Eigen::Ref<const Eigen::VectorXd>& x);
  void set_spacing(Index i, double dx);  // also resets the axis spacings to dx
  // Sets node i's per-axis spacings; each must be in (0, spacing(i)].
  void set_axis_spacings(Index i, const Eigen::Ref<const Eigen::VectorXd>& dx);
  void reserve(Index n);

  // True for the nodes of a tensor-product grid (uniform or graded, core/nodes/node_generators)
  // until a node is added or moved; engines may choose a form by it (GSPH's Laplacian).
  bool is_tensor_grid() const { return tensor_grid_; }
  void mark_tensor_grid() { tensor_grid_ = true; }

  // Indices of the nodes with a given boundary kind, in increasing order.
  std::vector<Index> nodes_of_kind(BoundaryKind kind) const;
  double min_spacing() const;
  double max_spacing() const;

 private:
  void touch() { ++version_; }

  int dim_;
  std::vector<double> x_;  // dim values per node
  std::vector<double> dx_;
  std::vector<double> axis_dx_;  // dim values per node
  std::vector<double> volume_;
  std::vector<BoundaryTag> tags_;
  std::uint64_t version_ = 0;
  bool tensor_grid_ = false;
};

}  // namespace meshfree
