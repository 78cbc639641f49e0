// Test support: whether node i's stencil is point-symmetric about it, the test that decides where
// GSPH's quartic Laplacian takes its fourth-order rows (core/weights/fourth_order_laplacian.hpp).
#pragma once

#include <Eigen/Core>

#include "core/weights/fourth_order_laplacian.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree::test {

inline bool symmetric_stencil(const NodeSet& nodes, const Stencils& stencils, Index i) {
  const auto s = stencils.of(i);
  Eigen::MatrixXd offsets(nodes.dim(), static_cast<Eigen::Index>(s.size()));
  for (std::size_t k = 0; k < s.size(); ++k)
    for (int a = 0; a < nodes.dim(); ++a)
      offsets(a, static_cast<Eigen::Index>(k)) =
          (nodes.coord(s[k], a) - nodes.coord(i, a)) / nodes.spacing(i);
  return point_symmetric(offsets);
}

}  // namespace meshfree::test
