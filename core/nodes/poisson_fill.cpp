#include "core/nodes/poisson_fill.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <random>
#include <string>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/geometry/point_index.hpp"

namespace meshfree {

namespace {

void add_node(NodeSet& nodes, const Eigen::Vector3d& x, double h, const BoundaryTag& tag) {
  const int d = nodes.dim();
  nodes.add(x.head(d), h, std::pow(h, d), tag);
}

// The unit directions a node offers before its random turn: n on the circle in 2D, n nearly
// even on the sphere in 3D (the spherical Fibonacci set).
std::vector<Eigen::Vector3d> candidate_directions(int dim, int n) {
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < n; ++k) {
    if (dim == 2) {
      const double phi = 2.0 * M_PI * k / n;
      out.emplace_back(std::cos(phi), std::sin(phi), 0.0);
    } else {
      const double z = 1.0 - (2.0 * k + 1.0) / n, rho = std::sqrt(1.0 - z * z);
      const double phi = 2.399963229728653 * k;  // the golden angle
      out.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
    }
  }
  return out;
}

// A random rotation: about z by a uniform angle in 2D, uniform over rotations in 3D (a unit
// quaternion of four normal deviates).
Eigen::Matrix3d random_rotation(int dim, std::mt19937_64& random) {
  if (dim == 2) {
    const double phi = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(random);
    return Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(random), normal(random), normal(random), normal(random));
  return q.normalized().toRotationMatrix();
}

}  // namespace

void bound_fill(FillParams& params, long max_nodes, double bytes_per_node) {
  const double memory = machine_memory_bytes();
  const double fitting = memory_share * memory / bytes_per_node;
  params.max_nodes = static_cast<Index>(std::min(double(max_nodes), fitting));
  if (double(max_nodes) <= fitting) {
    params.bound = "--max-nodes";
  } else {
    char gb[32];
    std::snprintf(gb, sizeof gb, "%.1f", memory / 1e9);
    params.bound = "the most whose memory fits in " +
                   std::to_string(static_cast<int>(memory_share * 100)) + "% of the " + gb +
                   " GB this run may use";
  }
}

int default_candidates(int dim) { return dim == 2 ? 15 : 40; }

NodeSet fill_domain(const Domain& domain, const SpacingField& h, const FillParams& params) {
  const int d = domain.dim();
  if (d != 2 && d != 3) throw InputError("the node fill takes 2D and 3D domains");
  if (params.max_nodes <= 0) throw InputError("the node fill needs a bound on its nodes");
  const std::vector<Eigen::Vector3d> directions =
      candidate_directions(d, params.candidates > 0 ? params.candidates : default_candidates(d));
  NodeSet nodes(d);
  PointIndex index(d);
  std::deque<Index> front;
  auto place = [&](const Eigen::Vector3d& x, double hx, const BoundaryTag& tag) {
    if (nodes.size() >= params.max_nodes)
      throw InputError("the node fill would place more than " + std::to_string(params.max_nodes) +
                       " nodes (" + params.bound + "): a larger spacing helps");
    add_node(nodes, x, hx, tag);
    index.add(x);
    front.push_back(nodes.size() - 1);
  };
  for (const BoundaryPoint& b : domain.boundary_nodes(h)) {
    BoundaryTag tag;
    tag.kind = BoundaryKind::Dirichlet;
    tag.normal = b.normal;
    tag.part = b.part;
    place(b.x, h(b.x), tag);
  }
  std::mt19937_64 random(params.seed);
  long offered = 0;
  while (!front.empty()) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    p.head(d) = nodes.point(front.front());
    const double r = nodes.spacing(front.front());
    front.pop_front();
    const Eigen::Matrix3d turn = random_rotation(d, random);
    for (const Eigen::Vector3d& direction : directions) {
      const Eigen::Vector3d c = p + r * (turn * direction);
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
