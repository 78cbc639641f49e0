// SplitDomain: what the steady cases' discrete problems (problems/cases/cavity_domain,
// problems/cases/natconv_domain) share for a distributed Newton solve: the whole node set,
// this process's block of it (core/parallel/distributed_block; on one process the node set itself),
// the walls and the method's operators on the owned rows, and products of those operators with
// owned-row fields, the halo fetched through a ghosted vector. Invariant: built in place and
// never moved (the operators refer to the node set or the block's local set).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/flow/steady_flow_system.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/parallel/ghosted_fields.hpp"

namespace meshfree {

class SplitDomain {
 public:
  SplitDomain(const SplitDomain&) = delete;
  SplitDomain& operator=(const SplitDomain&) = delete;

  const NodeSet& nodes() const { return nodes_; }  // the whole node set
  // The rows' nodes: the node set, or the block's local set (owned rows first) when split.
  const NodeSet& row_nodes() const { return block_.split ? block_.local : nodes_; }
  Index rows() const { return block_.owned_count(); }
  const DistributedBlock& block() const { return block_; }
  const ProcessGroup& group() const { return group_; }
  // The partition the steady system takes (empty on one process).
  FlowPartition partition() const {
    return block_.split ? FlowPartition{&group_, &block_} : FlowPartition{};
  }
  // This process's VTK piece: its owned nodes (the node set on one process).
  NodeSet piece() const { return block_.split ? owned_node_set(block_, nodes_) : nodes_; }
  const std::vector<Index>& walls() const { return walls_; }  // row indices
  const Operators& operators() const { return ops_; }
  // op applied to an owned-rows field (the halo fetched when split).
  Eigen::VectorXd apply(Op op, const Eigen::VectorXd& owned) const;
  // max |Dx u + Dy v| over the rows that are not walls, on all processes (collective); v: the
  // owned rows, u and v its first columns.
  double max_divergence(const Fields& v) const;

 protected:
  SplitDomain(const ProcessGroup& group, NodeSet nodes) : group_(group), nodes_(std::move(nodes)) {}
  // Splits the node set over the group for the stencils of engine and of `also` (a second
  // engine whose rows the case builds itself, or null; the halo covers both) and builds
  // engine's ops on the owned rows; the walls are the owned rows whose tag `is_wall` accepts.
  // The tags must be final by then.
  void split(WeightEngine& engine, const WeightEngine* also, std::span<const Op> ops,
             bool (*is_wall)(const BoundaryTag&));

  const ProcessGroup& group_;
  NodeSet nodes_;
  DistributedBlock block_;
  std::vector<Index> walls_;
  Operators ops_;
  std::unique_ptr<GhostedFields> ghosted_;
};

}  // namespace meshfree
