// The natural-convection cavity's discrete problem at one node count (SPEC §6.6): the nodes
// (uniform or eq-12 graded) with the temperature conditions in their tags (T = 1 on x = 0,
// T = 0 on x = 1, adiabatic y = 0, 1; every boundary node a no-slip wall), the method's
// operators, the Neumann rows' gradient operators and the temperature's boundary insertion.
// Shared by the march and by every Newton grid level. Distributed (a process group of more
// than one process): the node set is split (core/parallel/distributed_block, the halo covering both
// engines' stencils), and the walls, the operators, the insertion and every field are this
// process's owned rows, the first rows of row_nodes(). Invariant: built in place, never moved
// (the insertion and the operators refer to its node set).
#pragma once

#include <memory>

#include "core/boundary/boundary_conditions.hpp"
#include "core/parallel/distributed_boundary.hpp"
#include "core/weights/engine_registry.hpp"
#include "problems/cases/natural_convection.hpp"
#include "problems/common/split_domain.hpp"

namespace meshfree {

// Tags the SPEC §6.6 temperature conditions on a unit-square node set and returns the walls
// (every boundary node).
std::vector<Index> tag_natconv_boundaries(NodeSet& nodes);

class NatconvDomain : public SplitDomain {
 public:
  NatconvDomain(const NatconvParams& params, int n, const ProcessGroup& group);

  // T's boundary values inserted into the owned-rows field t (collective when split).
  void insert_temperature(Fields& t);
  const WeightEngine& engine() const { return *engine_; }
  // The Boussinesq scalar (diffusivity 1, buoyancy Ra Pr (T - 1/2) along y) with its insertion.
  ActiveScalar temperature(double ra, double pr);

 private:
  std::unique_ptr<WeightEngine> engine_, neumann_engine_;
  std::vector<SparseMatrix> neumann_gradient_;  // the rows' d/dx, d/dy of the Neumann rows
  std::unique_ptr<BoundaryInsertion> t_bc_;
};

}  // namespace meshfree
