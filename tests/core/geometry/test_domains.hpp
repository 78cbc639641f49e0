// Domains the geometry and node-generation tests share.
#pragma once

#include "core/geometry/domain.hpp"

namespace meshfree::test {

// The unit disc without the disc of radius 0.4 at (0.1, 0): curved parts, a hole off centre.
inline Domain disc_with_hole() {
  Domain d(2);
  d.add(make_ellipse({0.0, 0.0}, 1.0, 1.0, "outer"), Combine::Union, "outer disc");
  d.add(make_ellipse({0.1, 0.0}, 0.4, 0.4, "hole"), Combine::Difference, "hole");
  return d;
}

}  // namespace meshfree::test
