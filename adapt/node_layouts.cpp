#include "adapt/node_layouts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "adapt/spacing_layout.hpp"
#include "core/common/errors.hpp"

namespace meshfree {

NodeLayout node_layout_from_name(const std::string& name) {
  if (name == "grid") return NodeLayout::Grid;
  if (name == "scattered") return NodeLayout::Scattered;
  throw InputError("invalid parameter --layout = " + name + ": must be grid or scattered");
}

std::string node_layout_name(NodeLayout layout) {
  return layout == NodeLayout::Grid ? "grid" : "scattered";
}

double axis_step(Grading g, int n, double x) {
  require_param(n >= 2, "nodes per side", n, ">= 2");
  if (g == Grading::Uniform) return 1.0 / (n - 1);
  // cos(pi/4 + xi pi/2) = (1 - 2x)/sqrt(2), so x'(xi) = (sqrt(2) pi / 4) sin(...).
  const double c = (1.0 - 2.0 * std::clamp(x, 0.0, 1.0)) / std::sqrt(2.0);
  return std::sqrt(2.0) * std::numbers::pi / 4.0 * std::sqrt(std::max(0.0, 1.0 - c * c)) / (n - 1);
}

NodeSet layout_nodes(NodeLayout layout, Grading g, int n) {
  if (layout == NodeLayout::Grid) return graded_grid(g, 2, n);
  return spacing_function_layout(
      [g, n](double x, double y) { return std::min(axis_step(g, n, x), axis_step(g, n, y)); });
}

}  // namespace meshfree
