#include "core/nodes/node_generators.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>

#include "core/common/errors.hpp"

namespace meshfree {

std::vector<double> uniform_axis(double lo, double hi, int n) {
  require_param(n >= 2, "n", n, ">= 2");
  require_param(hi > lo, "domain upper bound", hi, "> lower bound");
  std::vector<double> x(n);
  for (int k = 0; k < n; ++k) x[k] = lo + (hi - lo) * k / (n - 1);
  x.back() = hi;
  return x;
}

namespace {

// Local step (largest gap to a neighbour) and half-distance cell width along one axis.
struct AxisCell {
  std::vector<double> step, width;
};

AxisCell axis_cells(const std::vector<double>& x) {
  const int n = static_cast<int>(x.size());
  AxisCell c{std::vector<double>(n), std::vector<double>(n)};
  for (int k = 0; k < n; ++k) {
    const double left = k > 0 ? x[k] - x[k - 1] : 0.0;
    const double right = k + 1 < n ? x[k + 1] - x[k] : 0.0;
    c.step[k] = std::max(left, right);
    // Interior: half-distances to both neighbours; at an end the one-sided gap, so that V = dx^d
    // on a uniform grid (SPEC §1). Half cells at the ends weight boundary nodes half as much in
    // the GSPH moment sums, and that pushed the GSPH Laplacian's spectrum into the right half
    // plane (measured, 17^2 nodes, W3 kappa 1.2: max Re = +0.38/dx^2 with half cells, -0.045/dx^2
    // with full ones).
    c.width[k] = (k > 0 && k + 1 < n) ? 0.5 * (left + right) : std::max(left, right);
  }
  return c;
}

}  // namespace

NodeSet tensor_grid(const std::vector<std::vector<double>>& axes) {
  std::array<int, 3> lo{0, 0, 0}, hi{1, 1, 1};
  for (std::size_t a = 0; a < axes.size() && a < 3; ++a) hi[a] = static_cast<int>(axes[a].size());
  return tensor_grid_box(axes, lo, hi);
}

NodeSet tensor_grid_box(const std::vector<std::vector<double>>& axes, const std::array<int, 3>& lo,
                        const std::array<int, 3>& hi) {
  const int dim = static_cast<int>(axes.size());
  require_param(dim >= 1 && dim <= 3, "dim", dim, "1, 2 or 3");
  std::vector<AxisCell> cells;
  Index total = 1;
  for (int a = 0; a < dim; ++a) {
    const auto& ax = axes[a];
    require_param(ax.size() >= 2, "nodes per axis", ax.size(), ">= 2");
    for (std::size_t k = 1; k < ax.size(); ++k)
      if (!(ax[k] > ax[k - 1])) throw InputError("tensor_grid: axis coordinates must increase");
    if (lo[a] < 0 || hi[a] > static_cast<int>(ax.size()) || lo[a] >= hi[a])
      throw RunError("tensor_grid_box: index range [" + std::to_string(lo[a]) + ", " +
                     std::to_string(hi[a]) + ") outside the axis of " + std::to_string(ax.size()) +
                     " nodes");
    cells.push_back(axis_cells(ax));
    total *= hi[a] - lo[a];
  }
  NodeSet nodes(dim);
  nodes.reserve(total);
  std::vector<int> k(3, 0);
  Eigen::VectorXd x(dim);
  for (Index flat = 0; flat < total; ++flat) {
    Index rest = flat;
    double dx = 0.0, vol = 1.0;
    Eigen::VectorXd axis_dx(dim);
    BoundaryTag tag;
    for (int a = 0; a < dim; ++a) {
      const int n = static_cast<int>(axes[a].size());
      const int width = hi[a] - lo[a];
      k[a] = lo[a] + static_cast<int>(rest % width);
      rest /= width;
      x[a] = axes[a][k[a]];
      axis_dx[a] = cells[a].step[k[a]];
      dx = std::max(dx, axis_dx[a]);
      vol *= cells[a].width[k[a]];
      if (k[a] == 0) {
        tag.sides |= static_cast<std::uint8_t>(1u << (2 * a));
        tag.normal[a] -= 1.0;
      } else if (k[a] == n - 1) {
        tag.sides |= static_cast<std::uint8_t>(1u << (2 * a + 1));
        tag.normal[a] += 1.0;
      }
    }
    if (tag.sides != 0) {
      tag.kind = BoundaryKind::Dirichlet;
      tag.normal.normalize();
    }
    nodes.set_axis_spacings(nodes.add(x, dx, vol, tag), axis_dx);
  }
  nodes.mark_tensor_grid();
  return nodes;
}

NodeSet uniform_grid(int dim, int n, double lo, double hi) {
  require_param(dim >= 1 && dim <= 3, "dim", dim, "1, 2 or 3");
  return tensor_grid(std::vector<std::vector<double>>(dim, uniform_axis(lo, hi, n)));
}

void perturb_interior(NodeSet& nodes, double amplitude, std::uint64_t seed) {
  require_param(amplitude >= 0.0 && amplitude < 0.5, "perturbation amplitude", amplitude,
                "in [0, 0.5) of the spacing");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Index i = 0; i < nodes.size(); ++i) {
    if (nodes.is_boundary(i)) continue;
    Eigen::VectorXd x = nodes.point(i);
    for (int a = 0; a < nodes.dim(); ++a) x[a] += amplitude * nodes.spacing(i) * u(rng);
    nodes.set_point(i, x);
  }
}

}  // namespace meshfree
