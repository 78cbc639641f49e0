#include "core/geometry/geometry_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml.hpp>

#include "core/common/errors.hpp"

namespace meshfree {

namespace {

using Table = toml::value;

// Messages: "geometry dfg.toml, shape 2 (disc): radius = -1: must be positive".
struct Where {
  std::string prefix;
  [[noreturn]] void fail(const std::string& what) const { throw InputError(prefix + ": " + what); }
};

void only_keys(const Table& t, const std::set<std::string>& allowed, const Where& w) {
  for (const auto& [key, value] : t.as_table())
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      w.fail("unknown key '" + key + "' (the keys here are " + list + ")");
    }
}

double number(const Table& t, const std::string& key, const Where& w) {
  if (!t.contains(key)) w.fail("'" + key + "' is missing");
  const Table& v = t.at(key);
  double x = 0.0;
  if (v.is_integer())
    x = static_cast<double>(v.as_integer());
  else if (v.is_floating())
    x = v.as_floating();
  else
    w.fail("'" + key + "' must be a number");
  if (!std::isfinite(x)) w.fail(key + " = " + std::to_string(x) + ": must be finite");
  return x;
}

double positive(const Table& t, const std::string& key, const Where& w) {
  const double x = number(t, key, w);
  if (!(x > 0.0)) {
    std::ostringstream s;
    s << key << " = " << x << ": must be positive";
    w.fail(s.str());
  }
  return x;
}

std::string text(const Table& t, const std::string& key, const Where& w) {
  if (!t.contains(key)) w.fail("'" + key + "' is missing");
  if (!t.at(key).is_string()) w.fail("'" + key + "' must be a string");
  return std::string(t.at(key).as_string());
}

// [x, y] (dim 2) or [x, y, z] (dim 3), z = 0 in 2D.
Eigen::Vector3d point(const Table& v, int dim, const std::string& what, const Where& w) {
  if (!v.is_array() || static_cast<int>(v.as_array().size()) != dim)
    w.fail(what + (dim == 2 ? " must be [x, y]" : " must be [x, y, z]"));
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int a = 0; a < dim; ++a) {
    const Table& c = v.as_array()[static_cast<std::size_t>(a)];
    if (c.is_integer())
      p[a] = static_cast<double>(c.as_integer());
    else if (c.is_floating())
      p[a] = c.as_floating();
    else
      w.fail(what + " must hold numbers");
  }
  if (!p.allFinite()) w.fail(what + " must be finite");
  return p;
}

Eigen::Vector2d point(const Table& v, const std::string& what, const Where& w) {
  return point(v, 2, what, w).head<2>();
}

Eigen::Vector3d point_key(const Table& t, int dim, const std::string& key, const Where& w) {
  if (!t.contains(key)) w.fail("'" + key + "' is missing");
  return point(t.at(key), dim, key, w);
}

Eigen::Vector2d point_key(const Table& t, const std::string& key, const Where& w) {
  return point_key(t, 2, key, w).head<2>();
}

// The names of a shape's pieces: `name` for all, and the table `sides` naming pieces apart
// (the pieces called by `keys`: left, right, ... for a rectangle).
std::vector<std::string> piece_names(const Table& t, const std::vector<std::string>& keys,
                                     const Where& w) {
  std::vector<std::string> names(keys.size(), t.contains("name") ? text(t, "name", w) : "");
  if (t.contains("sides")) {
    const Table& s = t.at("sides");
    if (!s.is_table()) w.fail("'sides' must be a table {" + keys[0] + " = ..., ...}");
    only_keys(s, {keys.begin(), keys.end()}, {w.prefix + ", sides"});
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (s.contains(keys[k])) names[k] = text(s, keys[k], {w.prefix + ", sides"});
  }
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (names[k].empty()) w.fail("the " + keys[k] + " side has no name (give name or sides)");
  return names;
}

std::vector<Eigen::Vector2d> polygon_vertices(const Table& t, const std::filesystem::path& dir,
                                              const Where& w) {
  std::vector<Eigen::Vector2d> v;
  if (t.contains("vertices") == t.contains("file")) w.fail("give either vertices or file");
  if (t.contains("vertices")) {
    if (!t.at("vertices").is_array()) w.fail("'vertices' must be [[x, y], ...]");
    for (const Table& p : t.at("vertices").as_array()) v.push_back(point(p, "a vertex", w));
    return v;
  }
  const std::filesystem::path path = dir / text(t, "file", w);
  std::ifstream in(path);
  if (!in) w.fail("file = " + path.string() + ": cannot be read");
  std::string line;
  for (int number_of_line = 1; std::getline(in, line); ++number_of_line) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream s(line);
    double x = 0.0, y = 0.0;
    std::string rest;
    if (!(s >> x)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      w.fail(path.string() + " line " + std::to_string(number_of_line) + ": not 'x y'");
    }
    if (!(s >> y) || (s >> rest) || !std::isfinite(x) || !std::isfinite(y))
      w.fail(path.string() + " line " + std::to_string(number_of_line) + ": not 'x y'");
    v.emplace_back(x, y);
  }
  return v;
}

std::set<std::string> keys(std::set<std::string> more) {
  more.insert({"type", "combine", "name"});
  return more;
}

std::unique_ptr<Shape> read_shape_3d(const Table& t, const std::filesystem::path& dir,
                                     const Where& w) {
  const std::string type = text(t, "type", w);
  if (type == "box") {
    only_keys(t, keys({"lo", "hi", "sides"}), w);
    const Eigen::Vector3d lo = point_key(t, 3, "lo", w), hi = point_key(t, 3, "hi", w);
    if (!(lo.array() < hi.array()).all()) w.fail("lo must be below hi in x, y and z");
    return make_box(lo, hi, piece_names(t, {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}, w));
  }
  if (type == "sphere") {
    only_keys(t, keys({"center", "radius"}), w);
    return make_sphere(point_key(t, 3, "center", w), positive(t, "radius", w), text(t, "name", w));
  }
  if (type == "cylinder") {
    only_keys(t, keys({"start", "end", "radius", "sides"}), w);
    const Eigen::Vector3d a = point_key(t, 3, "start", w), b = point_key(t, 3, "end", w);
    if (!((b - a).norm() > 0.0)) w.fail("start and end must be distinct points");
    return make_cylinder(a, b, positive(t, "radius", w),
                         piece_names(t, {"side", "start", "end"}, w));
  }
  if (type == "surface") {
    only_keys(t, keys({"file"}), w);
    const std::string name = text(t, "name", w);
    try {
      return make_triangle_surface(dir / text(t, "file", w), name);
    } catch (const InputError& e) {
      w.fail(e.what());
    }
  }
  w.fail("type = " + type + ": must be box, sphere, cylinder or surface in 3D");
}

std::unique_ptr<Shape> read_shape(const Table& t, int dim, const std::filesystem::path& dir,
                                  const Where& w) {
  if (dim == 3) return read_shape_3d(t, dir, w);
  const std::string type = text(t, "type", w);
  if (type == "rectangle") {
    only_keys(t, keys({"lo", "hi", "sides"}), w);
    const Eigen::Vector2d lo = point_key(t, "lo", w), hi = point_key(t, "hi", w);
    if (!(lo.array() < hi.array()).all()) w.fail("lo must be below hi in x and in y");
    return make_rectangle(lo, hi, piece_names(t, {"left", "right", "bottom", "top"}, w));
  }
  if (type == "disc" || type == "ellipse") {
    const bool disc = type == "disc";
    only_keys(t, keys({"center", disc ? "radius" : "radii"}), w);
    const Eigen::Vector2d c = point_key(t, "center", w);
    double a = 0.0, b = 0.0;
    if (disc) {
      a = b = positive(t, "radius", w);
    } else {
      const Eigen::Vector2d r = point_key(t, "radii", w);
      if (!(r.array() > 0.0).all()) w.fail("radii must be positive");
      a = r.x();
      b = r.y();
    }
    return make_ellipse(c, a, b, text(t, "name", w));
  }
  if (type == "polygon") {
    only_keys(t, keys({"vertices", "file", "names"}), w);
    std::vector<std::string> names;
    if (t.contains("names")) {
      if (t.contains("name")) w.fail("give name or names, not both");
      if (!t.at("names").is_array()) w.fail("'names' must be an array of strings");
      for (const Table& n : t.at("names").as_array()) {
        if (!n.is_string()) w.fail("'names' must be an array of strings");
        names.push_back(std::string(n.as_string()));
      }
    } else {
      names = {text(t, "name", w)};
    }
    try {
      return make_polygon(polygon_vertices(t, dir, w), names);
    } catch (const InputError& e) {
      w.fail(e.what());
    }
  }
  w.fail("type = " + type + ": must be rectangle, disc, ellipse or polygon in 2D");
}

PartCondition read_condition(const Table& t, int dim, const Where& w) {
  PartCondition c;
  const std::string type = text(t, "type", w);
  if (type == "dirichlet" || type == "neumann") {
    only_keys(t, {"type", "value"}, w);
    c.type = type == "dirichlet" ? PartCondition::Type::Dirichlet : PartCondition::Type::Neumann;
    c.value = t.contains("value") ? number(t, "value", w) : 0.0;
  } else if (type == "wall") {
    only_keys(t, {"type", "velocity"}, w);
    c.type = PartCondition::Type::Wall;
    if (t.contains("velocity")) c.velocity = point_key(t, dim, "velocity", w);
  } else if (type == "inflow") {
    c.type = PartCondition::Type::Inflow;
    if (t.contains("profile")) {
      only_keys(t, {"type", "profile", "from", "to", "max"}, w);
      const std::string profile = text(t, "profile", w);
      if (profile != "parabolic") w.fail("profile = " + profile + ": must be parabolic");
      c.parabolic = true;
      c.from = point_key(t, dim, "from", w);
      c.to = point_key(t, dim, "to", w);
      if (!((c.to - c.from).norm() > 0.0)) w.fail("from and to must be distinct points");
      c.max = number(t, "max", w);
    } else {
      only_keys(t, {"type", "velocity"}, w);
      c.velocity = point_key(t, dim, "velocity", w);
    }
  } else if (type == "outflow") {
    only_keys(t, {"type"}, w);
    c.type = PartCondition::Type::Outflow;
  } else {
    w.fail("type = " + type +
           ": must be dirichlet or neumann (a scalar's), or wall, inflow or "
           "outflow (a flow's)");
  }
  return c;
}

// The [boundary] table: one condition per part, each naming a part.
std::vector<PartCondition> read_conditions(const Table& b, const Domain& domain, const Where& top) {
  const Where w{top.prefix + ", [boundary]"};
  if (!b.is_table()) w.fail("must be a table of parts: inlet = { type = \"dirichlet\", ... }");
  const std::vector<std::string>& parts = domain.part_names();
  std::string list;
  for (const std::string& p : parts) list += (list.empty() ? "" : ", ") + p;
  std::vector<PartCondition> out(parts.size());
  std::vector<bool> given(parts.size(), false);
  for (const auto& [name, t] : b.as_table()) {
    const Where wc{w.prefix + ", " + name};
    const int part = domain.part_index(name);
    if (part < 0) wc.fail("no part of the domain has that name (the parts are " + list + ")");
    if (!t.is_table()) wc.fail("must be a table { type = ..., ... }");
    out[static_cast<std::size_t>(part)] = read_condition(t, domain.dim(), wc);
    given[static_cast<std::size_t>(part)] = true;
  }
  for (std::size_t k = 0; k < parts.size(); ++k)
    if (!given[k]) w.fail("the part '" + parts[k] + "' has no condition (every part needs one)");
  return out;
}

}  // namespace

Eigen::Vector3d PartCondition::velocity_at(const Eigen::Vector3d& x,
                                           const Eigen::Vector3d& n) const {
  if (type == Type::Wall || (type == Type::Inflow && !parabolic)) return velocity;
  if (type != Type::Inflow) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d d = to - from;
  const double s = std::clamp((x - from).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return -4.0 * max * s * (1.0 - s) * n;
}

const char* condition_type_name(PartCondition::Type type) {
  switch (type) {
    case PartCondition::Type::Dirichlet:
      return "dirichlet";
    case PartCondition::Type::Neumann:
      return "neumann";
    case PartCondition::Type::Wall:
      return "wall";
    case PartCondition::Type::Inflow:
      return "inflow";
    case PartCondition::Type::Outflow:
      return "outflow";
  }
  return "?";
}

SpacingField Geometry::spacing() const {
  return [h0 = h, refine = refine, domain = domain](const Eigen::Vector3d& x) {
    double hx = h0;
    for (const SpacingRefinement& r : refine)
      hx = std::min(hx, r.h + r.growth * domain->distance_to_part(r.part, x));
    return hx;
  };
}

double Geometry::smallest_spacing() const {
  double s = h;
  for (const SpacingRefinement& r : refine) s = std::min(s, r.h);
  return s;
}

Geometry read_geometry(const std::filesystem::path& file) {
  const Where top{"geometry " + file.string()};
  Table root;
  try {
    root = toml::parse(file.string());
  } catch (const std::exception& e) {
    top.fail(std::string("not a TOML file: ") + e.what());
  }
  only_keys(root, {"dimension", "spacing", "shape", "boundary"}, top);
  const double dimension = number(root, "dimension", top);
  if (dimension != 2 && dimension != 3)
    top.fail("dimension = " + std::to_string(dimension) + ": must be 2 or 3");
  const int dim = static_cast<int>(dimension);
  auto domain = std::make_shared<Domain>(dim);
  if (!root.contains("shape") || !root.at("shape").is_array() ||
      root.at("shape").as_array().empty())
    top.fail("no [[shape]]: a domain needs at least one");
  int k = 0;
  for (const Table& t : root.at("shape").as_array()) {
    ++k;
    Where w{top.prefix + ", shape " + std::to_string(k)};
    if (!t.is_table()) w.fail("must be a table");
    if (t.contains("type") && t.at("type").is_string()) {
      const std::string type = t.at("type").as_string();
      const bool named = t.contains("name") && t.at("name").is_string();
      w.prefix +=
          " (" + type + (named ? " '" + std::string(t.at("name").as_string()) + "'" : "") + ")";
    }
    const std::string how = t.contains("combine") ? text(t, "combine", w) : "union";
    if (how != "union" && how != "difference")
      w.fail("combine = " + how + ": must be union or difference");
    try {
      domain->add(read_shape(t, dim, file.parent_path(), w),
                  how == "union" ? Combine::Union : Combine::Difference, w.prefix);
    } catch (const InputError& e) {
      const std::string m = e.what();
      if (m.rfind(top.prefix, 0) == 0) throw;
      w.fail(m);
    }
  }
  Geometry g;
  g.file = file;
  g.domain = domain;
  const Where ws{top.prefix + ", [spacing]"};
  if (!root.contains("spacing") || !root.at("spacing").is_table()) top.fail("[spacing] is missing");
  const Table& sp = root.at("spacing");
  only_keys(sp, {"h", "refine"}, ws);
  g.h = positive(sp, "h", ws);
  const Eigen::Vector3d extent = domain->hi() - domain->lo();
  const double smallest_side = extent.head(dim).minCoeff();
  if (g.h > 0.5 * smallest_side) {
    std::ostringstream s;
    s << "h = " << g.h << ": larger than the domain (half its bounding box's smaller side is "
      << 0.5 * smallest_side << ")";
    ws.fail(s.str());
  }
  if (sp.contains("refine")) {
    if (!sp.at("refine").is_array()) ws.fail("'refine' must be [[spacing.refine]] tables");
    int r = 0;
    for (const Table& t : sp.at("refine").as_array()) {
      const Where wr{ws.prefix + ", refine " + std::to_string(++r)};
      if (!t.is_table()) wr.fail("must be a table");
      only_keys(t, {"boundary", "h", "growth"}, wr);
      SpacingRefinement ref;
      const std::string name = text(t, "boundary", wr);
      ref.part = domain->part_index(name);
      if (ref.part < 0) wr.fail("boundary = " + name + ": no part of the domain has that name");
      ref.h = positive(t, "h", wr);
      ref.growth = number(t, "growth", wr);
      if (ref.growth < 0.0) wr.fail("growth must not be negative");
      g.refine.push_back(ref);
    }
  }
  if (root.contains("boundary")) g.conditions = read_conditions(root.at("boundary"), *domain, top);
  return g;
}

}  // namespace meshfree
