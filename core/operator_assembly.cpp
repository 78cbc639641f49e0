#include <algorithm>
#include <chrono>
#include <cmath>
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

namespace {

// For each node, the row of the previous build it can copy (-1: compute it): the same position
// and spacing (to 1e-12 of dx), a stencil of the same size whose members all sit where members
// of the old stencil sat with the same spacings. old_of[k] maps new stencil entries to old
// column indices for the copy.
std::vector<Index> reusable_rows(const NodeSet& nodes, const Stencils& stencils, const PreviousBuild& prev,
                                 std::vector<Index>& old_of) {
  const NodeSet& old = *prev.nodes;
  const Index n = nodes.size();
  std::vector<Index> match(n, -1), row(n, -1);
  const NeighbourSearch search(old);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const std::vector<Index> nn = search.nearest(nodes.point_data(i), 1);
    if (!nn.empty() && (old.point(nn[0]) - nodes.point(i)).norm() <= 1e-12 * nodes.spacing(i) &&
        std::abs(old.spacing(nn[0]) - nodes.spacing(i)) <= 1e-12 * nodes.spacing(i))
      match[i] = nn[0];
  }
  old_of.assign(stencils.indices.size(), -1);
#pragma omp parallel for schedule(dynamic, 256)
  for (Index i = 0; i < n; ++i) {
    const Index j = match[i];
    if (j < 0) continue;
    const auto st = stencils.of(i);
    const auto old_st = prev.stencils->of(j);
    if (st.size() != old_st.size()) continue;
    std::vector<Index> mapped(st.size());
    bool ok = true;
    for (std::size_t k = 0; k < st.size() && ok; ++k) {
      mapped[k] = match[st[k]];
      ok = mapped[k] >= 0;
    }
    if (!ok) continue;
    std::vector<Index> sorted = mapped;
    std::sort(sorted.begin(), sorted.end());
    if (!std::equal(sorted.begin(), sorted.end(), old_st.begin())) continue;
    std::copy(mapped.begin(), mapped.end(), old_of.begin() + stencils.offsets[i]);
    row[i] = j;
  }
  return row;
}

// The weight of old column c in row j of an old CSR matrix (columns ascending).
double old_weight(const SparseMatrix& m, Index j, Index c) {
  const int* begin = m.innerIndexPtr() + m.outerIndexPtr()[j];
  const int* end = m.innerIndexPtr() + m.outerIndexPtr()[j + 1];
  const int* at = std::lower_bound(begin, end, c);
  return (at != end && *at == c) ? m.valuePtr()[at - m.innerIndexPtr()] : 0.0;
}

}  // namespace

Operators assemble_operators(const NodeSet& nodes, const Stencils& stencils, WeightEngine& engine,
                             std::span<const Op> requested, const PreviousBuild* previous, ReuseStats* reuse) {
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
  std::vector<Index> copy_row, old_of;
  std::vector<const SparseMatrix*> old_mats;
  if (previous && (!previous->nodes || !previous->stencils || !previous->ops))
    throw RunError("assemble_operators: a previous build needs its node set, stencils and operators");
  if (previous && engine.weights_are_local()) {
    for (Op op : ops) old_mats.push_back(&previous->ops->get(op));
    copy_row = reusable_rows(nodes, stencils, *previous, old_of);
  }
  Index copied = 0;
  Index bad_node = -1;
  std::string bad_what;
#pragma omp parallel
  {
    Eigen::MatrixXd w;
    LocalWorkspace ws;
#pragma omp for schedule(dynamic, 64) reduction(+ : copied)
    for (Index i = 0; i < n; ++i) {
      const auto st = stencils.of(i);
      const std::size_t start = static_cast<std::size_t>(stencils.offsets[i]);
      if (!copy_row.empty() && copy_row[i] >= 0) {
        for (std::size_t o = 0; o < ops.size(); ++o)
          for (std::size_t k = 0; k < st.size(); ++k)
            values[o][start + k] = old_weight(*old_mats[o], copy_row[i], old_of[start + k]);
        ++copied;
        continue;
      }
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
  if (reuse) *reuse = {copied, n - copied};
  Operators::Matrices mats;
  for (std::size_t o = 0; o < ops.size(); ++o) mats[op_index(ops[o])] = std::move(built[o]);
  return Operators(nodes, std::move(mats));
}

Operators build_operators(const NodeSet& nodes, WeightEngine& engine, std::span<const Op> ops,
                          BuildTimings* timings, Stencils* stencils_out, const PreviousBuild* previous,
                          ReuseStats* reuse) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const NeighbourSearch search(nodes);
  Stencils stencils = build_stencils(nodes, search, engine);
  const auto t1 = clock::now();
  Operators result = assemble_operators(nodes, stencils, engine, ops, previous, reuse);
  const auto t2 = clock::now();
  if (timings) {
    timings->search = std::chrono::duration<double>(t1 - t0).count();
    timings->weights = std::chrono::duration<double>(t2 - t1).count();
  }
  if (stencils_out) *stencils_out = std::move(stencils);
  return result;
}

}  // namespace meshfree
