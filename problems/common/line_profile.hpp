// Profiles of nodal fields along a grid line of a tensor-product node set (e.g. x = 0.5 in the
// unit square): the nodes on the line, or linear interpolation between the two grid lines that
// bracket it when no line of nodes passes through the value; on scattered nodes, the project's
// local RBF interpolation (core/operators/rbf_interpolation) at evenly spaced points of the line.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "core/nodes/node_set.hpp"

namespace meshfree {

struct LineProfile {
  int axis = 0;           // the fixed coordinate's axis
  double value = 0.0;     // its value
  int along = 1;          // the axis the profile runs along (2D)
  std::vector<double> s;  // coordinate along the line, increasing
  // Interpolation: sample k = (1 - w_k) f[lo_k] + w_k f[hi_k]
  std::vector<Index> lo, hi;
  std::vector<double> w;
  // Scattered nodes: sample = interpolation * f (rows: the points s); empty for a grid line.
  Eigen::SparseMatrix<double, Eigen::RowMajor> interpolation;

  std::vector<double> sample(const Eigen::Ref<const Eigen::VectorXd>& f) const;
};

// The line {x_axis = value} of a 2D tensor grid, running along the other axis. Throws
// InputError when value lies outside the grid.
LineProfile grid_line_profile(const NodeSet& nodes, int axis, double value);

// The line {x_axis = value} of a 2D node set on [lo, hi]^2, at `count` evenly spaced points from lo
// to hi, by local cubic RBF interpolation from the nodes (exact for cubics).
LineProfile scattered_line_profile(const NodeSet& nodes, int axis, double value, int count,
                                   double lo = 0.0, double hi = 1.0);

// Values of a sampled profile (s_k, f_k), s increasing, at the points q by local cubic RBF
// interpolation along the line (the project's own interpolation, core/operators/rbf_interpolation).
std::vector<double> interpolate_profile(const std::vector<double>& s, const std::vector<double>& f,
                                        const std::vector<double>& q);

// Location and value of the largest (or smallest) value of the interpolated profile: the best
// sample, the interpolant on a fine line over its two neighbouring intervals, then the parabola
// through the best fine sample and its neighbours.
struct ProfileExtremum {
  double s = 0.0, value = 0.0;
};
ProfileExtremum profile_extremum(const std::vector<double>& s, const std::vector<double>& f,
                                 bool maximum);

}  // namespace meshfree
