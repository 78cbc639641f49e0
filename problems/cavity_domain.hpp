// The lid-driven cavity's discrete problem at one node count (SPEC §6.5): the nodes (uniform
// or eq-12 graded), the walls and their velocity, the lid-corner Stokes singularities that the
// solvers subtract (background flow V, Botella & Peyret 1998), and the operators of the
// chosen method. Both solvers (the march and Newton) and every grid-sequencing level start
// from here. Distributed (a process group of more than one process): the node set is split
// (core/distributed_block), and the walls, the background, the operators and every field are
// this process's owned rows, the first rows of row_nodes(). Invariant: the object is built in
// place and never moved (the operators and the background refer to its node set).
#pragma once

#include <array>
#include <memory>

#include "core/distributed_block.hpp"
#include "core/engine_registry.hpp"
#include "core/ghosted_fields.hpp"
#include "core/incompressible_flow.hpp"
#include "problems/cavity.hpp"
#include "problems/corner_stokes_flow.hpp"

namespace meshfree {

class CavityDomain {
 public:
  CavityDomain(const CavityParams& params, int n, const ProcessGroup& group);
  CavityDomain(const CavityDomain&) = delete;
  CavityDomain& operator=(const CavityDomain&) = delete;

  const NodeSet& nodes() const { return nodes_; }  // the whole node set
  // The rows' nodes: the node set, or the block's local set (owned rows first) when split.
  const NodeSet& row_nodes() const { return block_.split ? block_.local : nodes_; }
  Index rows() const { return block_.owned_count(); }
  const DistributedBlock& block() const { return block_; }
  const ProcessGroup& group() const { return group_; }
  // The partition the steady system takes (empty on one process).
  FlowPartition partition() const { return block_.split ? FlowPartition{&group_, &block_} : FlowPartition{}; }
  // op applied to an owned-rows field (the halo fetched when split).
  Eigen::VectorXd apply(Op op, const Eigen::VectorXd& owned) const;
  const std::vector<Index>& walls() const { return walls_; }  // row indices
  const Operators& operators() const { return ops_; }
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
  const ProcessGroup& group_;
  NodeSet nodes_;
  DistributedBlock block_;
  std::unique_ptr<GhostedFields> ghosted_;
  std::vector<Index> walls_;
  std::array<CornerStokesFlow, 2> corners_;
  BackgroundFlow background_;
  MethodParams method_;
  std::unique_ptr<WeightEngine> engine_;
  Operators ops_;
};

}  // namespace meshfree
