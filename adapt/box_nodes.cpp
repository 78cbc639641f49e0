#include "adapt/box_nodes.hpp"

#include <cmath>

namespace meshfree {

NodeSet box_node_set(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& areas, double lo,
                     double hi, double side_tolerance) {
  NodeSet nodes(2);
  nodes.reserve(static_cast<Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& p = points[i];
    BoundaryTag tag;
    const bool side[4] = {p.x() - lo <= side_tolerance, hi - p.x() <= side_tolerance, p.y() - lo <= side_tolerance,
                          hi - p.y() <= side_tolerance};
    int count = 0;
    for (int s = 0; s < 4; ++s)
      if (side[s]) {
        tag.sides |= static_cast<std::uint8_t>(1u << s);
        tag.normal[s / 2] += (s % 2 == 0) ? -1.0 : 1.0;
        ++count;
      }
    if (count > 0) {
      tag.kind = BoundaryKind::Dirichlet;
      tag.normal.normalize();
    }
    nodes.add(p, std::sqrt(areas[i] * (count == 0 ? 1.0 : count == 1 ? 2.0 : 4.0)), areas[i], tag);
  }
  return nodes;
}

}  // namespace meshfree
