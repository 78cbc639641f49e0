#include "core/nodes/poisson_fill.hpp"

#include <cmath>
#include <deque>
#include <random>
#include <string>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/geometry/point_index.hpp"

namespace meshfree {

namespace {

void add_node(NodeSet& nodes, const Eigen::Vector3d& x, double h, const BoundaryTag& tag) {
  const int d = nodes.dim();
  nodes.add(x.head(d), h, std::pow(h, d), tag);
}

}  // namespace

NodeSet fill_domain(const Domain& domain, const SpacingField& h, const FillParams& params) {
  const int d = domain.dim();
  if (d != 2) throw InputError("the node fill takes 2D domains");
  if (params.max_nodes <= 0) throw InputError("the node fill needs a bound on its nodes");
  const int candidates = params.candidates > 0 ? params.candidates : 15;
  NodeSet nodes(d);
  PointIndex index(d);
  std::deque<Eigen::Vector3d> front;
  auto place = [&](const Eigen::Vector3d& x, double hx, const BoundaryTag& tag) {
    if (nodes.size() >= params.max_nodes)
      throw InputError("the node fill would place more than " + std::to_string(params.max_nodes) +
                       " nodes (the bound the run's memory sets): a larger spacing helps");
    add_node(nodes, x, hx, tag);
    index.add(x);
    front.push_back(x);
  };
  for (const BoundaryPoint& b : domain.boundary_nodes(h)) {
    BoundaryTag tag;
    tag.kind = BoundaryKind::Dirichlet;
    tag.normal = b.normal;
    tag.part = b.part;
    place(b.x, h(b.x), tag);
  }
  std::mt19937_64 random(params.seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  long offered = 0;
  while (!front.empty()) {
    const Eigen::Vector3d p = front.front();
    front.pop_front();
    const double r = h(p), phi0 = angle(random);
    for (int k = 0; k < candidates; ++k) {
      const double phi = phi0 + 2.0 * M_PI * k / candidates;
      const Eigen::Vector3d c = p + r * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
      if (!domain.contains(c)) continue;
      const double hc = h(c);
      if (index.any_within(c, params.zeta * hc)) continue;
      place(c, hc, BoundaryTag{});
    }
    if (++offered % 1024 == 0) throw_if_interrupted("the node fill", -1, 0.0);
  }
  return nodes;
}

}  // namespace meshfree
