// The natural-convection cavity's discrete problem at one node count (SPEC §6.6): the nodes
// (uniform or eq-12 graded) with the temperature conditions in their tags (T = 1 on x = 0,
// T = 0 on x = 1, adiabatic y = 0, 1; every boundary node a no-slip wall), the method's
// operators, the Neumann rows' gradient operators and the temperature's boundary insertion.
// Shared by the march and by every Newton grid level. Invariant: built in place, never moved
// (the insertion and the operators refer to its node set).
#pragma once

#include <memory>

#include "core/boundary_conditions.hpp"
#include "core/engine_registry.hpp"
#include "problems/natural_convection.hpp"

namespace meshfree {

// Tags the SPEC §6.6 temperature conditions on a unit-square node set and returns the walls
// (every boundary node).
std::vector<Index> tag_natconv_boundaries(NodeSet& nodes);

class NatconvDomain {
 public:
  NatconvDomain(const NatconvParams& params, int n);
  NatconvDomain(const NatconvDomain&) = delete;
  NatconvDomain& operator=(const NatconvDomain&) = delete;

  const NodeSet& nodes() const { return nodes_; }
  const std::vector<Index>& walls() const { return walls_; }
  const Operators& operators() const { return ops_; }
  const WeightEngine& engine() const { return *engine_; }
  // The Boussinesq scalar (diffusivity 1, buoyancy Ra Pr (T - 1/2) along y) with the insertion.
  ActiveScalar temperature(double ra, double pr);
  BoundaryInsertion& temperature_bc() { return *t_bc_; }

 private:
  NodeSet nodes_;
  std::vector<Index> walls_;
  std::unique_ptr<WeightEngine> engine_;
  Operators ops_, neumann_ops_;
  std::unique_ptr<BoundaryInsertion> t_bc_;
};

}  // namespace meshfree
