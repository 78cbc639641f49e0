#include "core/geometry/surface_fill.hpp"

#include <cmath>
#include <deque>

#include "core/common/interrupt.hpp"
#include "core/geometry/curve_sampling.hpp"

namespace meshfree {

namespace {

// The point of the surface at distance r from p in the tangent direction t: the projection of
// p + s t, with s found by secant steps on |projection - p| = r (on a curved surface s > r).
// A point farther than r by a rounding error is what the fill's separation test expects.
Eigen::Vector3d candidate(const SurfacePiece& piece, const Eigen::Vector3d& p,
                          const Eigen::Vector3d& t, double r) {
  double s0 = r, s1 = r;
  Eigen::Vector3d c = piece.project(p + s1 * t);
  double f0 = 0.0, f1 = (c - p).norm() - r;
  for (int it = 0; it < 30 && std::abs(f1) > 1e-13 * r; ++it) {
    const double s2 = it == 0 || f1 == f0 ? s1 * r / (f1 + r) : s1 - f1 * (s1 - s0) / (f1 - f0);
    if (!(s2 > 0.0) || !std::isfinite(s2)) break;
    s0 = s1;
    f0 = f1;
    s1 = s2;
    c = piece.project(p + s1 * t);
    f1 = (c - p).norm() - r;
  }
  return c;
}

}  // namespace

void fill_surface(const SurfacePiece& piece, const SpacingField& h, PointIndex& placed,
                  std::vector<BoundarySample>& out, int candidates, double zeta) {
  std::deque<Eigen::Vector3d> front(piece.seeds.begin(), piece.seeds.end());
  long offered = 0;
  while (!front.empty()) {
    const Eigen::Vector3d p = front.front();
    front.pop_front();
    const Eigen::Vector3d n = piece.normal(p);
    // A tangent basis: t1 perpendicular to n along the axis n points least along.
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    Eigen::Index least = 0;
    n.cwiseAbs().minCoeff(&least);
    axis[least] = 1.0;
    const Eigen::Vector3d t1 = n.cross(axis).normalized(), t2 = n.cross(t1);
    const double r = h(p);
    // The front's offsets turn by the golden angle from node to node, so that neighbouring
    // nodes do not offer the same directions (deterministic, unlike a random turn).
    const double phi0 = 2.399963229728653 * static_cast<double>(offered);
    for (int k = 0; k < candidates; ++k) {
      const double phi = phi0 + 2.0 * M_PI * k / candidates;
      const Eigen::Vector3d c = candidate(piece, p, std::cos(phi) * t1 + std::sin(phi) * t2, r);
      if (!piece.on_piece(c)) continue;
      const double hc = h(c);
      if (placed.any_within(c, zeta * hc)) continue;
      placed.add(c);
      out.push_back({c, piece.normal(c), piece.piece});
      front.push_back(c);
    }
    if (++offered % 1024 == 0) throw_if_interrupted("the surface fill", -1, 0.0);
  }
}

void sample_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& n,
                    int piece, const SpacingField& h, PointIndex& placed,
                    std::vector<BoundarySample>& out) {
  const std::vector<double> t =
      arc_length_parameters([&](double s) -> Eigen::Vector3d { return a + s * (b - a); }, h, 1);
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    const Eigen::Vector3d x = a + t[i] * (b - a);
    placed.add(x);
    out.push_back({x, n, piece});
  }
}

}  // namespace meshfree
