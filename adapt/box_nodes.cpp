#include "adapt/box_nodes.hpp"

#include <cmath>

namespace meshfree {

NodeSet box_node_set(const Eigen::Ref<const Eigen::MatrixXd>& points,
                     const std::vector<double>& volumes, double lo, double hi,
                     double side_tolerance) {
  const int dim = static_cast<int>(points.rows());
  NodeSet nodes(dim);
  nodes.reserve(static_cast<Index>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    BoundaryTag tag;
    int count = 0;
    for (int a = 0; a < dim; ++a)
      for (int high = 0; high < 2; ++high) {
        const double gap = high ? hi - points(a, i) : points(a, i) - lo;
        if (gap <= side_tolerance) {
          tag.sides |= static_cast<std::uint8_t>(1u << (2 * a + high));
          tag.normal[a] += high ? 1.0 : -1.0;
          ++count;
        }
      }
    if (count > 0) {
      tag.kind = BoundaryKind::Dirichlet;
      tag.normal.normalize();
    }
    const double v = volumes[static_cast<std::size_t>(i)];
    nodes.add(points.col(i), std::pow(v * static_cast<double>(1 << count), 1.0 / dim), v, tag);
  }
  return nodes;
}

}  // namespace meshfree
