// Boundary conditions attached by part name (a geometry file's [boundary] table) on a node set
// generated for the domain: each boundary node of part k takes condition k (Dirichlet u = value,
// or Neumann du/dn = value along its outward normal).
#pragma once

#include <vector>

#include "core/geometry/geometry_file.hpp"
#include "core/nodes/node_set.hpp"

namespace meshfree {

// conditions: one per part (Geometry::conditions); nothing changes when it is empty.
void apply_part_conditions(NodeSet& nodes, const std::vector<PartCondition>& conditions);

}  // namespace meshfree
