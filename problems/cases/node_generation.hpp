// meshfree nodes: nodes for a domain a user describes in a geometry file (core/geometry,
// geometry_file.hpp) — boundary nodes with their normals and part names, the interior by the
// advancing-front Poisson-disk fill (core/nodes/poisson_fill) — and their quality as the
// node-generation papers report it: separation / h, the largest empty ball / h (core/nodes/
// node_quality) and the share of nodes whose RBF-FD and GSPH stencils the engines accept at
// their own radius, without widening. Writes nodes.vtu (boundary_kind, part, normal, dx; the
// Delaunay cells inside the domain) and summary.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/nodes/node_quality.hpp"
#include "output/json_summary.hpp"
#include "problems/common/geometry_option.hpp"
#include "problems/common/run_output.hpp"

namespace meshfree {

struct NodesParams : RunOutput, GeometryOption {  // --geometry required
  std::uint64_t seed = 1;
  int candidates = 0;         // per node; 0: the fill's default for the dimension
  long max_nodes = 20000000;  // the bound on the nodes the fill may place
  bool stencils = true;       // false: --no-stencils (the stencil acceptance is not measured)
  NodesParams() : RunOutput("runs/nodes") {}
  void validate() const;
};

// The share of nodes whose stencil a method accepts at its own radius (no nearest-node
// fallback, no growth), and the stencil sizes.
struct StencilAcceptance {
  std::string method;
  double accepted_share = 0.0;
  double interior_accepted_share = 0.0;  // the same over the interior nodes
  double mean_size = 0.0;
  Index min_size = 0, max_size = 0;
};

struct NodesResult {
  NodeQuality quality;
  std::vector<StencilAcceptance> stencils;
  std::vector<std::string> parts;
  std::vector<Index> part_nodes;  // boundary nodes per part
  double fill_seconds = 0.0;
  Json summary;
};

NodesResult run_nodes(const NodesParams& params);

}  // namespace meshfree
