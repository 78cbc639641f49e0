// The lid-driven cavity's discrete problem at one node count (SPEC §6.5): the nodes (uniform
// or eq-12 graded), the walls and their velocity, the lid-corner Stokes singularities that the
// solvers subtract (background flow V, Botella & Peyret 1998), and the operators of the
// chosen method. Both solvers (the march and Newton) and every grid-sequencing level start
// from here. Distributed (a process group of more than one process): the node set is split
// (core/parallel/distributed_block), and the walls, the background, the operators and every field
// are this process's owned rows, the first rows of row_nodes(). Invariant: the object is built in
// place and never moved (the operators and the background refer to its node set).
#pragma once

#include <array>
#include <memory>

#include "core/flow/incompressible_flow.hpp"
#include "core/weights/engine_registry.hpp"
#include "problems/cases/cavity.hpp"
#include "problems/cases/corner_stokes_flow.hpp"
#include "problems/common/split_domain.hpp"

namespace meshfree {

class CavityDomain : public SplitDomain {
 public:
  CavityDomain(const CavityParams& params, int n, const ProcessGroup& group);

  const WeightEngine& engine() const { return *engine_; }
  const MethodParams& method() const { return method_; }
  // The background flow, or null when the singularity is not subtracted.
  const BackgroundFlow* background() const { return subtract_ ? &background_ : nullptr; }
  // The solver's wall values: the physical ones minus V.
  Eigen::Vector2d wall_velocity(Index i) const;
  // The physical velocity and pressure from the solver's state (w, p of w).
  Fields total_velocity(const Fields& w) const;
  Eigen::VectorXd total_pressure(const Eigen::VectorXd& p, double nu) const;
  // The vorticity of the total flow (the operators' on w plus V's exact one).
  Eigen::VectorXd vorticity(const Fields& w) const;

 private:
  Eigen::Vector2d physical_wall_velocity(Index i) const;
  Eigen::Vector2d background_velocity(Index i) const;
  double lid_ = 1.0;
  bool subtract_ = true;
  std::array<CornerStokesFlow, 2> corners_;
  BackgroundFlow background_;
  MethodParams method_;
  std::unique_ptr<WeightEngine> engine_;
};

}  // namespace meshfree
