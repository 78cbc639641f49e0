// Nodes on a piece of a 3D surface at spacing h(x): the advancing-front Poisson-disk fill of
// core/nodes/poisson_fill carried to a surface (Slak & Kosec 2019, §3): each node offers
// candidates on the circle of radius h around it in its tangent plane, each projected onto the
// surface; a projection that lies on the piece and at least zeta h from every node placed so
// far (the piece's edges, the shape's other pieces, this piece's nodes) becomes a node. The
// front starts from seeds: the nodes of the piece's edges, or one point of a closed surface.
#pragma once

#include <functional>
#include <vector>

#include "core/geometry/point_index.hpp"
#include "core/geometry/shapes.hpp"

namespace meshfree {

struct SurfacePiece {
  int piece = 0;
  // The nearest point of the surface the piece lies on (a plane, a sphere, a cylinder's side).
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> project;
  // Whether a point of that surface lies on the piece (within its edges).
  std::function<bool(const Eigen::Vector3d&)> on_piece;
  // The outward unit normal at a point of the piece.
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> normal;
  std::vector<Eigen::Vector3d> seeds;  // where the front starts (need not be new nodes)
};

// Appends the piece's nodes to `out` and to `placed` (which holds every node of the shape so
// far). candidates per node; zeta the accepted separation in units of h. Deterministic.
void fill_surface(const SurfacePiece& piece, const SpacingField& h, PointIndex& placed,
                  std::vector<BoundarySample>& out, int candidates = 12, double zeta = 1.0 - 1e-10);

// Appends the points of the segment a -> b strictly between its ends at spacing h along it
// (core/geometry/curve_sampling), with normal n, to `out` and `placed`: a sharp edge's nodes.
void sample_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& n,
                    int piece, const SpacingField& h, PointIndex& placed,
                    std::vector<BoundarySample>& out);

}  // namespace meshfree
