// WeightEngine: the one interface through which a derivative estimator (GSPH, MQ-RBF, RBF-FD,
// standard SPH) turns a node's stencil into weights, (D f)_i = sum_j w_ij f_j (SPEC §1).
// Invariant: compute() depends only on the node set, the stencil and what prepare() derived
// from the same node-set version; adding a method is one new engine plus a registry line.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <span>
#include <string>

#include "core/nodes/node_set.hpp"
#include "core/weights/derivative_ops.hpp"

namespace meshfree {

struct Stencils;

// Per-thread scratch storage for the local systems, reused from node to node so that building
// the operators allocates only when the stencil size changes. Each block is the whole matrix,
// resized to exactly rows x cols: a larger matrix's block would have its leading dimension, and
// Eigen's vectorised reductions (which peel by alignment) would then round a row's weights
// according to the largest stencil the thread had seen before, so that a row recomputed after
// adaptation or on a restart could differ from the first build's in its last bits.
struct LocalWorkspace {
  Eigen::MatrixXd system, rhs, solution, coords;
  // m as a rows x cols block (contents undefined).
  static Eigen::Block<Eigen::MatrixXd> block(Eigen::MatrixXd& m, Eigen::Index rows,
                                             Eigen::Index cols) {
    if (m.rows() != rows || m.cols() != cols) m.resize(rows, cols);
    return m.topLeftCorner(rows, cols);
  }
};

// What the stencil builder needs to know from an engine.
struct StencilRule {
  double radius = 0.0;       // support radius of this node
  Index min_nodes = 0;       // if the radius finds fewer, take this many nearest instead (0: never)
  Index max_nodes = 0;       // if the radius finds more, keep this many nearest (0: no cap)
  Index required_nodes = 1;  // fewer than this cannot give a solvable local system
  // With min_nodes: when the radius finds fewer, the radius becomes widen times the distance of
  // the min_nodes-th nearest node and the stencil every node within it (0: the min_nodes nearest).
  double widen = 0.0;
};

class WeightEngine {
 public:
  virtual ~WeightEngine() = default;

  virtual std::string name() const = 0;
  // The option that sets the support radius, named in errors ("--kappa", "--rbf-support").
  virtual std::string radius_parameter() const = 0;
  virtual double radius_parameter_value() const = 0;
  virtual StencilRule stencil_rule(const NodeSet& nodes, Index i) const = 0;
  virtual bool provides(Op op) const = 0;

  // True when node i's weights depend only on the positions of its stencil and its own spacing
  // (RBF-FD, MQ-RBF), so that a rebuild may copy the row of an unchanged stencil; false when
  // they also depend on neighbours' data (GSPH's h_j and grad h).
  virtual bool weights_are_local() const { return false; }

  // False when node i's local system cannot be built on this stencil although it has enough
  // nodes (GSPH's positive Laplacian on scattered nodes: the node not surrounded; RBF-FD's
  // monomials dependent on it); the stencil builder then widens the radius (or the count of
  // nearest nodes) by 1.25, at most kMaxStencilGrowth times. Default: true.
  virtual bool stencil_acceptable(const NodeSet&, Index, std::span<const Index>) const {
    return true;
  }
  static constexpr int kMaxStencilGrowth = 6;

  // Derive per-node data that needs the stencils of every node (GSPH's grad h). Default: none.
  virtual void prepare(const NodeSet& nodes, const Stencils& stencils);

  // What a rebuild after an adaptation knows of the previous build (core/operators/operators.hpp,
  // PreviousBuild): the previous engine (another object, of the same method and parameters,
  // prepared for the old set), each new node's old node (-1: new), and whether its stencil was
  // kept (core/weights/stencils.hpp rebuild_stencils: the same members, positions, spacings,
  // volumes and tags as before).
  struct History {
    const WeightEngine* engine = nullptr;
    std::span<const Index> old_of_new;
    std::span<const char> stencil_kept;
  };
  // prepare() after an adaptation: the same result, keeping the previous engine's per-node data
  // where it cannot have changed (GSPH's grad h where h is unchanged over the stencil).
  // Default: prepare().
  virtual void prepare_after_change(const NodeSet& nodes, const Stencils& stencils,
                                    const History&) {
    prepare(nodes, stencils);
  }
  // For an engine whose weights are not local: true when row i reads the same per-node data
  // beyond its stencil's nodes as the previous engine's row `old` did (GSPH: h_i and grad h_i),
  // so that with its stencil kept the row is the previous one. Default: false.
  virtual bool same_row_inputs(const WeightEngine& /*previous*/, Index /*old*/, Index /*i*/) const {
    return false;
  }

  // Weights for node i: out(op_index(op), k) multiplies f at stencil[k], for every op provided
  // in this dimension. out has kOpCount rows and stencil.size() columns, zero on entry.
  // Throws StencilError when the local system is singular.
  virtual void compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
                       Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace& ws) const = 0;
};

// A local system that could not be solved; the assembler turns it into an InputError that
// names the radius parameter.
struct StencilError {
  Index node;
  std::string what;
};

// An engine whose weights at a node depend only on that node's stencil, and which provides
// every operator (the RBF engines): the rows of unchanged stencils can be copied after an
// adaptation.
class LocalWeightEngine : public WeightEngine {
 public:
  bool provides(Op) const override { return true; }
  bool weights_are_local() const override { return true; }
};

}  // namespace meshfree
