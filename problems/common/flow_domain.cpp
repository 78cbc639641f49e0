#include "problems/common/flow_domain.hpp"

#include <cmath>

#include "core/common/errors.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/nodes/part_conditions.hpp"
#include "core/operators/fields.hpp"
#include "core/operators/rbf_interpolation.hpp"

namespace meshfree {

void apply_flow_conditions(FlowDomain& d) {
  const Geometry& g = d.geometry;
  apply_part_conditions(d.nodes, g.conditions);
  const double eps = 1e-9 * (g.domain->hi() - g.domain->lo()).norm();
  d.walls.clear();
  d.outflow.clear();
  d.speed = 0.0;
  d.wall_velocity.assign(static_cast<std::size_t>(d.nodes.size()), Eigen::Vector2d::Zero());
  for (Index i = 0; i < d.nodes.size(); ++i) {
    const BoundaryTag& tag = d.nodes.tag(i);
    if (tag.part < 0) continue;
    const PartCondition& c = g.conditions[static_cast<std::size_t>(tag.part)];
    const Eigen::Vector3d x(d.nodes.coord(i, 0), d.nodes.coord(i, 1), 0.0);
    int fixed_by = tag.part;  // the condition that fixes the velocity here
    if (c.type == PartCondition::Type::Outflow) {
      fixed_by = -1;
      for (std::size_t k = 0; k < g.conditions.size() && fixed_by < 0; ++k)
        if (g.conditions[k].type != PartCondition::Type::Outflow &&
            g.domain->distance_to_part(static_cast<int>(k), x) < eps)
          fixed_by = static_cast<int>(k);
    }
    if (fixed_by < 0) {
      d.outflow.push_back(i);
      continue;
    }
    d.walls.push_back(i);
    const Eigen::Vector3d w =
        g.conditions[static_cast<std::size_t>(fixed_by)].velocity_at(x, tag.normal);
    d.wall_velocity[static_cast<std::size_t>(i)] = w.head<2>();
    d.speed = std::max(d.speed, w.norm());
  }
}

PartTraction::PartTraction(const FlowDomain& d, int part, const Operators& ops) {
  const Domain& domain = *d.geometry.domain;
  NodeSet boundary(2);
  std::vector<Index> index;
  for (Index i = 0; i < d.nodes.size(); ++i)
    if (d.nodes.tag(i).part >= 0) {
      boundary.add(d.nodes.point(i), d.nodes.spacing(i), d.nodes.volume(i));
      index.push_back(i);
    }
  const NeighbourSearch search(boundary);
  const int parts = static_cast<int>(domain.part_names().size());
  std::vector<Eigen::Vector2d> areas;
  for (Index k = 0; k < boundary.size(); ++k) {
    const Eigen::Vector2d x = boundary.point(k);
    const std::vector<Index> near = search.nearest(boundary.point_data(k), 8);
    std::vector<Eigen::Vector2d> halves;
    for (std::size_t c = 1; c < near.size() && halves.size() < 2; ++c) {
      const Eigen::Vector2d s = 0.5 * (boundary.point(near[c]) - x);
      if (halves.empty() || s.normalized().dot(halves[0].normalized()) < 0.5) halves.push_back(s);
    }
    Eigen::Vector2d a = Eigen::Vector2d::Zero();
    bool on_part = false;
    for (const Eigen::Vector2d& s : halves) {
      const Eigen::Vector3d mid(x.x() + 0.5 * s.x(), x.y() + 0.5 * s.y(), 0.0);
      int nearest = -1;
      double best = INFINITY;
      for (int q = 0; q < parts; ++q)
        if (const double dist = domain.distance_to_part(q, mid); dist < best) {
          best = dist;
          nearest = q;
        }
      if (nearest != part) continue;
      a -= s.norm() * domain.nearest_on_part(part, mid).normal.head<2>();  // n out of the body
      on_part = true;
    }
    if (!on_part) continue;
    nodes_.push_back(index[static_cast<std::size_t>(k)]);
    areas.push_back(a);
  }
  area_.resize(Index(areas.size()), 2);
  for (std::size_t k = 0; k < areas.size(); ++k) area_.row(Index(k)) = areas[k].transpose();
  dx_ = select_rows(ops.get(Op::Dx), nodes_);
  dy_ = select_rows(ops.get(Op::Dy), nodes_);
  ux_.resize(Index(nodes_.size()));
  uy_.resize(ux_.size());
  vx_.resize(ux_.size());
  vy_.resize(ux_.size());
}

Eigen::Vector2d PartTraction::force(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                                    const Eigen::VectorXd& p, double nu) const {
  ux_.noalias() = dx_ * u;
  uy_.noalias() = dy_ * u;
  vx_.noalias() = dx_ * v;
  vy_.noalias() = dy_ * v;
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const Index i = nodes_[k], r = Index(k);
    const double sxx = -p[i] + 2.0 * nu * ux_[r], syy = -p[i] + 2.0 * nu * vy_[r],
                 sxy = nu * (uy_[r] + vx_[r]);
    const double ax = area_(r, 0), ay = area_(r, 1);
    f += Eigen::Vector2d(sxx * ax + sxy * ay, sxy * ax + syy * ay);
  }
  return f;
}

double recirculation_length(const NodeSet& nodes, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& v, const std::vector<double>& axis) {
  constexpr Index samples = 1000;
  const Eigen::Vector2d a(axis[0], axis[1]), b(axis[2], axis[3]);
  const Eigen::Vector2d along = (b - a).normalized();
  Eigen::MatrixXd points(2, samples);
  for (Index k = 0; k < samples; ++k)
    points.col(k) = a + (b - a) * (double(k) / double(samples - 1));
  const SparseMatrix at = rbf_interpolation_matrix(nodes, points, 3);
  const Eigen::VectorXd w = along.x() * (at * u) + along.y() * (at * v);
  bool backward = false;
  for (Index k = 1; k < samples; ++k) {
    if (w[k] < 0.0) backward = true;
    if (backward && w[k] >= 0.0) {
      const double s = w[k - 1] / (w[k - 1] - w[k]);  // the zero between samples k - 1 and k
      return (double(k - 1) + s) / double(samples - 1) * (b - a).norm();
    }
  }
  if (backward)
    throw RunError("--wake-axis: the flow is still backward at its end; give a longer axis");
  return 0.0;
}

}  // namespace meshfree
