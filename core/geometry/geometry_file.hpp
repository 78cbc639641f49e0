// A domain and its spacing from a geometry file (TOML):
//
//   dimension = 2                 # or 3
//   [spacing]
//   h = 0.02                      # the spacing away from refined parts
//   [[spacing.refine]]            # optional, any number: h grows from h_near on a part
//   boundary = "cylinder"
//   h = 0.004
//   growth = 0.1                  # per unit distance from the part
//   [[shape]]                     # in order: each is added to or cut from the ones before
//   type = "rectangle"            # rectangle | disc | ellipse | polygon
//   combine = "union"             # union (the default) | difference
//   lo = [0.0, 0.0]
//   hi = [2.2, 0.41]
//   name = "wall"                 # every piece of its boundary, unless named apart:
//   sides = { left = "inlet", right = "outlet" }
//
// Conditions, optional, one per boundary part by its name (a part without one, or one naming
// no part, is an error):
//   [boundary]
//   inlet = { type = "dirichlet", value = 1.0 }      # a scalar's: dirichlet | neumann
//   wall = { type = "neumann", value = 0.0 }
// or a flow's:
//   inlet = { type = "inflow", profile = "parabolic", from = [0, 0], to = [0, 0.41], max = 0.3 }
//   wall = { type = "wall" }                          # velocity = [u, v] for a moving wall
//   outlet = { type = "outflow" }
//
// A disc takes center and radius; an ellipse center and radii = [a, b]; a polygon vertices =
// [[x, y], ...] or file = "outline.dat" (x y per line, # comments, relative to the geometry
// file) and name, or names = [...] one per edge. With dimension = 3: a box takes lo, hi and
// sides = { xmin, xmax, ymin, ymax, zmin, zmax }; a sphere center and radius; a cylinder
// start, end (its axis' ends), radius and sides = { side, start, end } (its caps); a surface
// file = "body.stl" (a closed triangle surface: OFF, STL, OBJ or PLY, relative to the geometry
// file) and name. Every error (a
// missing or unknown key, a value out of range, a polygon that crosses itself, a shape that adds
// nothing, a spacing larger than the domain) is an InputError naming the file, the shape and the
// key.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/domain.hpp"

namespace meshfree {

struct SpacingRefinement {
  int part = 0;
  double h = 0.0, growth = 0.0;
};

// The condition a [boundary] table attaches to a part by its name: for a scalar, Dirichlet or
// Neumann with a value; for a flow, a wall (no-slip, or moving with `velocity`), an inflow
// (uniform `velocity`, or a parabolic profile of peak `max` along the inward normal, zero at
// the points `from` and `to`), or a do-nothing outflow.
struct PartCondition {
  enum class Type { Dirichlet, Neumann, Wall, Inflow, Outflow };
  Type type = Type::Dirichlet;
  double value = 0.0;  // u, or du/dn along the outward normal
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  bool parabolic = false;
  double max = 0.0;
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  bool is_flow() const {
    return type == Type::Wall || type == Type::Inflow || type == Type::Outflow;
  }
  // The prescribed velocity at a point x of the part with outward normal n (walls, inflows).
  Eigen::Vector3d velocity_at(const Eigen::Vector3d& x, const Eigen::Vector3d& n) const;
};
const char* condition_type_name(PartCondition::Type type);

struct Geometry {
  std::filesystem::path file;
  std::shared_ptr<const Domain> domain;
  double h = 0.0;  // the spacing away from the refined parts
  std::vector<SpacingRefinement> refine;
  // One per part (the domain's part order) when the file has a [boundary] table; empty without.
  std::vector<PartCondition> conditions;
  // h(x) = min(h, min over refinements of h_r + growth_r * distance(x, part_r)).
  SpacingField spacing() const;
  // The smallest spacing anywhere (h, or the smallest refinement's).
  double smallest_spacing() const;
};

Geometry read_geometry(const std::filesystem::path& file);

}  // namespace meshfree
