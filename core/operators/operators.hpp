// Operators: the sparse derivative matrices of one node set (SPEC §1), Eigen row-major, all
// sharing the stencil sparsity pattern; (D f)_i = sum_j w_ij f_j is one matrix-vector product.
// Invariant: an Operators object refuses to be used once its node set has changed. The
// matrices are immutable and shared (Eigen 3.4's SparseMatrix has no move constructor, so
// holding them by pointer keeps returns and copies free).
#pragma once

#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <span>

#include "core/weights/derivative_ops.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

class Operators {
 public:
  Operators() = default;
  using Matrices = std::array<std::shared_ptr<const SparseMatrix>, kOpCount>;
  Operators(const NodeSet& nodes, Matrices mats);

  bool has(Op op) const { return mats_[op_index(op)] != nullptr; }
  // The matrix of op; throws if it was not built or the node set has changed since.
  const SparseMatrix& get(Op op) const;
  const SparseMatrix& operator[](Op op) const { return get(op); }
  std::uint64_t version() const { return version_; }
  Index rows() const;

 private:
  const NodeSet* nodes_ = nullptr;
  std::uint64_t version_ = 0;
  Matrices mats_;
};

// Wall-clock split of an operator build, in seconds.
struct BuildTimings {
  double search = 0.0;   // KD-tree and stencils
  double weights = 0.0;  // engine pre-pass (grad h), local systems and assembly
};

// A previous build of the same operators on an earlier node set (after adaptation): rows whose
// node, stencil members and spacings are unchanged are copied from it instead of recomputed,
// when the engine's weights are local (WeightEngine::weights_are_local). The previous node set,
// its stencils and operators (built for it, with every op requested now) must be alive and
// unchanged. build_operators also keeps the previous stencils where nothing within their reach
// changed (rebuild_stencils, core/weights/stencils.hpp), for every engine; given the previous
// engine (another object, of the same method and parameters, still prepared for the old set), an
// engine whose weights are not local (GSPH) keeps its per-node data and the rows of kept stencils
// whose inputs are unchanged (WeightEngine::prepare_after_change, same_row_inputs).
struct PreviousBuild {
  const NodeSet* nodes = nullptr;
  const Stencils* stencils = nullptr;
  const Operators* ops = nullptr;
  // For each new node, the old node at its position (-1: none); empty: found by a KD-tree.
  std::span<const Index> old_of_new;
  const WeightEngine* engine = nullptr;
  // Set by build_operators for assemble_operators: 1 where the row's stencil was kept.
  std::span<const char> stencil_kept;
};

// For each node of `nodes`, the node of `old` at exactly its position, or -1.
std::vector<Index> same_positions(const NodeSet& nodes, const NodeSet& old);

struct ReuseStats {
  Index copied = 0, computed = 0;
  Index translated = 0;     // of the computed rows, copies of an equal stencil's (a translate's)
  Index stencils_kept = 0;  // stencil rows kept from the previous build (not searched again)
};

// Assembles the requested operators (default: all of this dimension) in parallel with OpenMP.
// With local weights, rows whose stencils are translates of an earlier node's (the same offsets
// in units of the same spacing, to 1e-10 of it) copy that node's row: a tensor grid computes a
// few hundred local systems, not one a node.
Operators assemble_operators(const NodeSet& nodes, const Stencils& stencils, WeightEngine& engine,
                             std::span<const Op> ops = {}, const PreviousBuild* previous = nullptr,
                             ReuseStats* reuse = nullptr);

// Search, stencils, prepare and assembly in one call, with timings.
Operators build_operators(const NodeSet& nodes, WeightEngine& engine, std::span<const Op> ops = {},
                          BuildTimings* timings = nullptr, Stencils* stencils_out = nullptr,
                          const PreviousBuild* previous = nullptr, ReuseStats* reuse = nullptr);

}  // namespace meshfree
