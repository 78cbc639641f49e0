#include <chrono>
#include <sstream>

#include "core/errors.hpp"
#include "core/neighbour_search.hpp"
#include "core/operators.hpp"

namespace meshfree {

Operators::Operators(const NodeSet& nodes, Matrices mats)
    : nodes_(&nodes), version_(nodes.version()), mats_(std::move(mats)) {}

const SparseMatrix& Operators::get(Op op) const {
  if (!nodes_) throw RunError("Operators: used before being built");
  if (nodes_->version() != version_)
    throw RunError("Operators: the node set changed since these operators were built; rebuild them");
  const auto& m = mats_[op_index(op)];
  if (!m) throw RunError("Operators: operator " + op_name(op) + " was not built");
  return *m;
}

Index Operators::rows() const { return nodes_ ? nodes_->size() : 0; }

Operators assemble_operators(const NodeSet& nodes, const Stencils& stencils, WeightEngine& engine,
                             std::span<const Op> requested) {
  if (stencils.version != nodes.version() || stencils.size() != nodes.size())
    throw RunError("assemble_operators: stencils were built for another node-set version");
  std::vector<Op> ops(requested.begin(), requested.end());
  if (ops.empty()) ops = ops_for_dim(nodes.dim());
  for (Op op : ops)
    if (!engine.provides(op))
      throw InputError("method " + engine.name() + " does not provide operator " + op_name(op));

  engine.prepare(nodes, stencils);
  const Index n = nodes.size();
  const std::size_t nnz = stencils.indices.size();
  // Every operator shares the stencil pattern: lay it out once per matrix and let the threads
  // write the weights straight into the value arrays.
  std::vector<std::shared_ptr<SparseMatrix>> built(ops.size());
  std::vector<double*> values(ops.size());
  for (std::size_t o = 0; o < ops.size(); ++o) {
    built[o] = std::make_shared<SparseMatrix>(n, n);
    SparseMatrix& m = *built[o];
    m.resizeNonZeros(static_cast<Index>(nnz));
    std::copy(stencils.offsets.begin(), stencils.offsets.end(), m.outerIndexPtr());
    std::copy(stencils.indices.begin(), stencils.indices.end(), m.innerIndexPtr());
    values[o] = m.valuePtr();
  }
  Index bad_node = -1;
  std::string bad_what;
#pragma omp parallel
  {
    Eigen::MatrixXd w;
    LocalWorkspace ws;
#pragma omp for schedule(dynamic, 64)
    for (Index i = 0; i < n; ++i) {
      const auto st = stencils.of(i);
      w.setZero(kOpCount, static_cast<Eigen::Index>(st.size()));
      try {
        engine.compute(nodes, i, st, w, ws);
      } catch (const StencilError& e) {
#pragma omp critical(assembly_error)
        if (bad_node < 0 || e.node < bad_node) {
          bad_node = e.node;
          bad_what = e.what;
        }
        continue;
      }
      const std::size_t start = static_cast<std::size_t>(stencils.offsets[i]);
      for (std::size_t o = 0; o < ops.size(); ++o)
        for (std::size_t k = 0; k < st.size(); ++k)
          values[o][start + k] = w(op_index(ops[o]), static_cast<Eigen::Index>(k));
    }
  }
  if (bad_node >= 0) {
    std::ostringstream msg;
    msg << "invalid parameter " << engine.radius_parameter() << " = "
        << engine.radius_parameter_value() << ": " << engine.name() << " cannot build node "
        << bad_node << " (at";
    for (int a = 0; a < nodes.dim(); ++a) msg << ' ' << nodes.coord(bad_node, a);
    msg << ", " << stencils.of(bad_node).size() << " stencil nodes): " << bad_what
        << "; a larger " << engine.radius_parameter()
        << " helps when the stencil is too small, a smaller one (or a smaller MQ --rbf-c) when the "
           "local system is ill-conditioned";
    throw InputError(msg.str());
  }
  Operators::Matrices mats;
  for (std::size_t o = 0; o < ops.size(); ++o) mats[op_index(ops[o])] = std::move(built[o]);
  return Operators(nodes, std::move(mats));
}

Operators build_operators(const NodeSet& nodes, WeightEngine& engine, std::span<const Op> ops,
                          BuildTimings* timings, Stencils* stencils_out) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const NeighbourSearch search(nodes);
  Stencils stencils = build_stencils(nodes, search, engine);
  const auto t1 = clock::now();
  Operators result = assemble_operators(nodes, stencils, engine, ops);
  const auto t2 = clock::now();
  if (timings) {
    timings->search = std::chrono::duration<double>(t1 - t0).count();
    timings->weights = std::chrono::duration<double>(t2 - t1).count();
  }
  if (stencils_out) *stencils_out = std::move(stencils);
  return result;
}

}  // namespace meshfree
