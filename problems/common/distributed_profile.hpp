// Line profiles (problems/common/line_profile) and error norms (problems/common/error_norms) of a
// field that is split over the processes of a distributed run (core/parallel/distributed_block):
// each process holds the owned rows only. A profile of the whole node set keeps the few nodes it
// reads, and every sample sums their owned values over the processes (one reduction of those
// values); the norms reduce maxima and sums of squares. On one process both are the serial figures.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/parallel/distributed_block.hpp"
#include "problems/common/error_norms.hpp"
#include "problems/common/line_profile.hpp"

namespace meshfree {

class DistributedProfile {
 public:
  // line: a profile of the whole node set the block splits.
  DistributedProfile(const LineProfile& line, const ProcessGroup& group,
                     const DistributedBlock& block);
  const LineProfile& line() const { return line_; }
  // The profile of the field whose owned rows are `owned` (collective).
  std::vector<double> sample(const Eigen::Ref<const Eigen::VectorXd>& owned) const;

 private:
  LineProfile line_;     // as given
  LineProfile compact_;  // the same, reading the compact values below
  const ProcessGroup& group_;
  std::vector<std::pair<Index, Index>>
      mine_;                        // (compact position, owned row) of the nodes owned here
  mutable Eigen::VectorXd values_;  // the profile's nodes' values, in node-set order
};

// error_norms over all processes' owned rows (`owned_nodes`: the owned rows' nodes, in order).
ErrorNorms error_norms(const ProcessGroup& group, const NodeSet& owned_nodes,
                       const Eigen::Ref<const Eigen::VectorXd>& approx,
                       const Eigen::Ref<const Eigen::VectorXd>& exact);

}  // namespace meshfree
