// The nodes of a flow on a domain a user describes, with the rows its [boundary] conditions give
// them (walls and inflows fix the velocity, an outflow is do-nothing; an outflow node on a wall
// or inflow, a corner, is a wall), and what the flow case measures on them: the force on a part
// from the traction, F = sum_i ds_i sigma_i . n_i (sigma = -p I + nu (grad w + grad w^T), unit
// density, n out of the body), and the recirculation length behind a body.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/geometry_file.hpp"
#include "core/nodes/node_set.hpp"
#include "core/operators/operators.hpp"

namespace meshfree {

struct FlowDomain {
  Geometry geometry;
  NodeSet nodes{2};
  std::vector<Index> walls, outflow;
  std::vector<Eigen::Vector2d> wall_velocity;  // per node (zero off the walls)
  double speed = 0.0;                          // the largest prescribed speed
};

// d.nodes tagged with their parts: sets their conditions, walls, outflow and wall velocities.
void apply_flow_conditions(FlowDomain& d);

// The force on a part from the traction: F = sum_i sigma_i . a_i over the part's boundary nodes,
// a_i = the sum of ds n over the node's half-segments on the part. The half-segments run from
// each boundary node half way to its two neighbours along the boundary (the nearest, and the
// nearest at more than 60 degrees from it); one belongs to the part nearest its midpoint and
// integrates with that part's exact normal there, so that corners are split between their sides.
// Built once per node set (the quadrature and the rows of Dx, Dy at its nodes); force() then
// costs those rows' products and allocates nothing.
class PartTraction {
 public:
  PartTraction(const FlowDomain& d, int part, const Operators& ops);
  Eigen::Vector2d force(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                        const Eigen::VectorXd& p, double nu) const;
  Index nodes() const { return Index(nodes_.size()); }

 private:
  std::vector<Index> nodes_;
  Eigen::Matrix<double, Eigen::Dynamic, 2> area_;  // a_i per node of nodes_
  SparseMatrix dx_, dy_;                           // their rows
  mutable Eigen::VectorXd ux_, uy_, vx_, vy_;
};

// The recirculation length along the segment a -> b (axis = a, b): the distance from a to the
// first point where the velocity along the segment turns from backward (< 0) to forward,
// linearly interpolated between 1,000 samples (RBF interpolation); 0 when it is never backward.
// RunError when the backward flow reaches b (the segment is too short).
double recirculation_length(const NodeSet& nodes, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& v, const std::vector<double>& axis);

}  // namespace meshfree
