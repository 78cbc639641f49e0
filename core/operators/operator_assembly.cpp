#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/nodes/neighbour_search.hpp"
#include "core/operators/operators.hpp"

namespace meshfree {

Operators::Operators(const NodeSet& nodes, Matrices mats)
    : nodes_(&nodes), version_(nodes.version()), mats_(std::move(mats)) {}

const SparseMatrix& Operators::get(Op op) const {
  if (!nodes_) throw RunError("Operators: used before being built");
  if (nodes_->version() != version_)
    throw RunError(
        "Operators: the node set changed since these operators were built; rebuild them");
  const auto& m = mats_[op_index(op)];
  if (!m) throw RunError("Operators: operator " + op_name(op) + " was not built");
  return *m;
}

Index Operators::rows() const { return nodes_ ? nodes_->size() : 0; }

namespace {

// For each node, the row of the previous build it can copy (-1: compute it): the same position
// and spacing (exactly), a stencil of the same size whose members all sit where members
// of the old stencil sat with the same spacings. old_of[k] maps new stencil entries to old
// column indices for the copy.
std::vector<Index> reusable_rows(const NodeSet& nodes, const Stencils& stencils,
                                 const PreviousBuild& prev, std::vector<Index>& old_of) {
  const NodeSet& old = *prev.nodes;
  const Index n = nodes.size();
  std::vector<Index> match =
      prev.old_of_new.empty() ? same_positions(nodes, old)
                              : std::vector<Index>(prev.old_of_new.begin(), prev.old_of_new.end());
  std::vector<Index> row(n, -1);
  // Exactly the same position and spacing: a row is copied only where computing it afresh would
  // give the same numbers (an adapted node set's spacings, from summed dual volumes, move in
  // their last bits when the triangulation around them changes; such rows are recomputed, so
  // that incremental and full rebuilds, and a restart, agree bit for bit).
  for (Index i = 0; i < n; ++i)
    if (match[i] >= 0 && old.spacing(match[i]) != nodes.spacing(i)) match[i] = -1;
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

// For an engine whose weights are not local: the rows whose stencil was kept and whose other
// inputs the engine finds unchanged (WeightEngine::same_row_inputs) copy the previous row.
std::vector<Index> rows_with_same_inputs(const Stencils& stencils, const PreviousBuild& prev,
                                         const WeightEngine& engine, std::vector<Index>& old_of) {
  const Index n = stencils.size();
  std::vector<Index> row(static_cast<std::size_t>(n), -1);
  old_of.assign(stencils.indices.size(), -1);
#pragma omp parallel for schedule(dynamic, 256)
  for (Index i = 0; i < n; ++i) {
    const Index j = prev.old_of_new[i];
    if (!prev.stencil_kept[i] || j < 0 || !engine.same_row_inputs(*prev.engine, j, i)) continue;
    const auto st = stencils.of(i);
    bool ok = true;
    for (std::size_t k = 0; k < st.size(); ++k) {
      old_of[stencils.offsets[i] + k] = prev.old_of_new[st[k]];
      ok = ok && prev.old_of_new[st[k]] >= 0;
    }
    if (ok) row[i] = j;
  }
  return row;
}

// Translates: for each node, an earlier node whose stencil is the same set of offsets (in units
// of the node's spacing, to 1e-10 of it) at the same spacing, or -1. Such rows of an engine
// with local weights are equal, so only the first of each class is computed (on a tensor grid
// a few hundred of them); the choice depends only on the node set, never on the thread
// schedule. The offsets are compared sorted, so a numbering that lists a stencil's members in
// another order (a distributed run's local set, in Morton order) still finds its translates;
// order gets each row's member positions in that sorted order (row i's k-th sorted member is
// stencil position order[offsets[i] + k]). Rows in skip (copied from a previous build) take no
// part.
std::vector<Index> translated_rows(const NodeSet& nodes, const Stencils& stencils,
                                   const std::vector<Index>& skip, std::vector<int>& order) {
  const Index n = nodes.size();
  const int d = nodes.dim();
  constexpr double kQuantum = 1e-10;
  using Offset = std::array<long long, 3>;
  auto offset = [&](Index i, Index j) {
    Offset o{0, 0, 0};
    for (int a = 0; a < d; ++a)
      o[a] = std::llround((nodes.coord(j, a) - nodes.coord(i, a)) / (nodes.spacing(i) * kQuantum));
    return o;
  };
  order.resize(stencils.indices.size());
  std::vector<std::uint64_t> hash(n);
#pragma omp parallel
  {
    std::vector<Offset> off;
#pragma omp for schedule(static)
    for (Index i = 0; i < n; ++i) {
      const auto st = stencils.of(i);
      int* ord = order.data() + stencils.offsets[i];
      off.resize(st.size());
      for (std::size_t k = 0; k < st.size(); ++k) {
        off[k] = offset(i, st[k]);
        ord[k] = static_cast<int>(k);
      }
      // Last axis first: a tensor grid numbered with x fastest lists its stencils in this order
      // already (no sort then).
      const auto by_offset = [&](int a, int b) {
        return std::tie(off[a][2], off[a][1], off[a][0]) <
               std::tie(off[b][2], off[b][1], off[b][0]);
      };
      if (!std::is_sorted(ord, ord + st.size(), by_offset))
        std::sort(ord, ord + st.size(), by_offset);
      std::uint64_t h = std::hash<double>{}(nodes.spacing(i)) ^ (0x9e3779b97f4a7c15ULL * st.size());
      for (std::size_t k = 0; k < st.size(); ++k)
        for (int a = 0; a < d; ++a)
          h = (h ^ static_cast<std::uint64_t>(off[ord[k]][a])) * 0x100000001b3ULL;
      hash[i] = h;
    }
  }
  std::unordered_map<std::uint64_t, Index> first;
  first.reserve(static_cast<std::size_t>(n));
  std::vector<Index> rep(n, -1);
  for (Index i = 0; i < stencils.active_rows(); ++i) {
    if (!skip.empty() && skip[i] >= 0) continue;
    const auto [it, inserted] = first.emplace(hash[i], i);
    if (!inserted) rep[i] = it->second;
  }
#pragma omp parallel for schedule(dynamic, 256)
  for (Index i = 0; i < n; ++i) {
    const Index r = rep[i];
    if (r < 0) continue;
    const auto a = stencils.of(i), b = stencils.of(r);
    bool same = a.size() == b.size() && nodes.spacing(i) == nodes.spacing(r);
    const int* oa = order.data() + stencils.offsets[i];
    const int* ob = order.data() + stencils.offsets[r];
    for (std::size_t k = 0; k < a.size() && same; ++k)
      same = offset(i, a[oa[k]]) == offset(r, b[ob[k]]);
    if (!same) rep[i] = -1;  // a hash collision: computed on its own
  }
  return rep;
}

// The weight of old column c in row j of an old CSR matrix (columns ascending).
double old_weight(const SparseMatrix& m, Index j, Index c) {
  const int* begin = m.innerIndexPtr() + m.outerIndexPtr()[j];
  const int* end = m.innerIndexPtr() + m.outerIndexPtr()[j + 1];
  const int* at = std::lower_bound(begin, end, c);
  return (at != end && *at == c) ? m.valuePtr()[at - m.innerIndexPtr()] : 0.0;
}

// One matrix per operator on the stencils' pattern, laid out once so that the threads write the
// weights straight into the value arrays (values[o]); rows past the active ones stay zero.
std::vector<std::shared_ptr<SparseMatrix>> matrices_on_pattern(const Stencils& stencils,
                                                               std::size_t count,
                                                               std::vector<double*>& values) {
  const Index n = stencils.size();
  const std::size_t nnz = stencils.indices.size();
  std::vector<std::shared_ptr<SparseMatrix>> built(count);
  values.assign(count, nullptr);
  for (std::size_t o = 0; o < count; ++o) {
    built[o] = std::make_shared<SparseMatrix>(n, n);
    SparseMatrix& m = *built[o];
    m.resizeNonZeros(static_cast<Index>(nnz));
    std::copy(stencils.offsets.begin(), stencils.offsets.end(), m.outerIndexPtr());
    std::copy(stencils.indices.begin(), stencils.indices.end(), m.innerIndexPtr());
    values[o] = m.valuePtr();
    if (stencils.active_rows() < n)
      std::fill(values[o] + stencils.offsets[stencils.active_rows()], values[o] + nnz, 0.0);
  }
  return built;
}

// The rows that are translates of another (translate[i] = r >= 0) take its weights: the k-th
// member in offset order of row i takes the weight of row r's k-th.
void copy_translated_rows(const Stencils& stencils, const std::vector<Index>& translate,
                          const std::vector<int>& sorted_position,
                          const std::vector<double*>& values) {
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < stencils.active_rows(); ++i) {
    const Index r = translate[i];
    if (r < 0) continue;
    const std::size_t to = static_cast<std::size_t>(stencils.offsets[i]);
    const std::size_t from = static_cast<std::size_t>(stencils.offsets[r]);
    const std::size_t len = static_cast<std::size_t>(stencils.offsets[i + 1]) - to;
    const int* oi = sorted_position.data() + to;
    const int* orr = sorted_position.data() + from;
    for (double* v : values)
      for (std::size_t k = 0; k < len; ++k) v[to + oi[k]] = v[from + orr[k]];
  }
}

Index count_translated(const std::vector<Index>& translate) {
  return static_cast<Index>(
      std::count_if(translate.begin(), translate.end(), [](Index r) { return r >= 0; }));
}

// The bad input a row the engine cannot build makes: its node, where it is, its stencil's size
// and which way the radius parameter helps.
InputError stencil_failure(const NodeSet& nodes, const Stencils& stencils,
                           const WeightEngine& engine, Index bad_node, const std::string& what) {
  std::ostringstream msg;
  msg << "invalid parameter " << engine.radius_parameter() << " = "
      << engine.radius_parameter_value() << ": " << engine.name() << " cannot build node "
      << bad_node << " (at";
  for (int a = 0; a < nodes.dim(); ++a) msg << ' ' << nodes.coord(bad_node, a);
  msg << ", " << stencils.of(bad_node).size() << " stencil nodes): " << what << "; a larger "
      << engine.radius_parameter()
      << " helps when the stencil is too small, a smaller one (or a smaller MQ --rbf-c) when the "
         "local system is ill-conditioned";
  return InputError(msg.str());
}

}  // namespace

std::vector<Index> same_positions(const NodeSet& nodes, const NodeSet& old) {
  const Index n = nodes.size();
  std::vector<Index> match(static_cast<std::size_t>(n), -1);
  if (old.size() == 0) return match;
  const NeighbourSearch search(old);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const std::vector<Index> nn = search.nearest(nodes.point_data(i), 1);
    if (!nn.empty() && old.point(nn[0]) == nodes.point(i)) match[i] = nn[0];
  }
  return match;
}

Operators assemble_operators(const NodeSet& nodes, const Stencils& stencils, WeightEngine& engine,
                             std::span<const Op> requested, const PreviousBuild* previous,
                             ReuseStats* reuse) {
  if (stencils.version != nodes.version() || stencils.size() != nodes.size())
    throw RunError("assemble_operators: stencils were built for another node-set version");
  std::vector<Op> ops(requested.begin(), requested.end());
  if (ops.empty()) ops = ops_for_dim(nodes.dim());
  for (Op op : ops)
    if (!engine.provides(op))
      throw InputError("method " + engine.name() + " does not provide operator " + op_name(op));

  const bool history = previous && previous->engine && previous->engine != &engine &&
                       static_cast<Index>(previous->stencil_kept.size()) == nodes.size() &&
                       static_cast<Index>(previous->old_of_new.size()) == nodes.size();
  if (history)
    engine.prepare_after_change(nodes, stencils,
                                {previous->engine, previous->old_of_new, previous->stencil_kept});
  else
    engine.prepare(nodes, stencils);
  std::vector<double*> values;
  std::vector<std::shared_ptr<SparseMatrix>> built =
      matrices_on_pattern(stencils, ops.size(), values);
  if (previous && (!previous->nodes || !previous->stencils || !previous->ops))
    throw RunError(
        "assemble_operators: a previous build needs its node set, stencils and operators");
  std::vector<Index> copy_row, old_of;
  std::vector<const SparseMatrix*> old_mats;
  if (previous && engine.weights_are_local()) {
    for (Op op : ops) old_mats.push_back(&previous->ops->get(op));
    copy_row = reusable_rows(nodes, stencils, *previous, old_of);
  } else if (history && stencils.active_rows() == nodes.size()) {
    for (Op op : ops) old_mats.push_back(&previous->ops->get(op));
    copy_row = rows_with_same_inputs(stencils, *previous, engine, old_of);
  }
  std::vector<Index> translate;
  std::vector<int> sorted_position;  // per row, its members in offset order (translated_rows)
  if (engine.weights_are_local())
    translate = translated_rows(nodes, stencils, copy_row, sorted_position);
  Index copied = 0;
  Index bad_node = -1;
  std::string bad_what;
#pragma omp parallel
  {
    Eigen::MatrixXd w;
    LocalWorkspace ws;
    std::vector<Index> canonical;  // the stencil in offset order (local weights)
#pragma omp for schedule(dynamic, 64) reduction(+ : copied)
    for (Index i = 0; i < stencils.active_rows(); ++i) {
      if (interrupt_signal() != 0) continue;  // a signal: the rows left are skipped, then it throws
      const auto st = stencils.of(i);
      const std::size_t start = static_cast<std::size_t>(stencils.offsets[i]);
      if (!translate.empty() && translate[i] >= 0) continue;  // copied below
      if (!copy_row.empty() && copy_row[i] >= 0) {
        for (std::size_t o = 0; o < ops.size(); ++o)
          for (std::size_t k = 0; k < st.size(); ++k)
            values[o][start + k] = old_weight(*old_mats[o], copy_row[i], old_of[start + k]);
        ++copied;
        continue;
      }
      w.setZero(kOpCount, static_cast<Eigen::Index>(st.size()));
      // Local weights are computed on the stencil in offset order, so that a row depends on its
      // stencil's geometry alone, not on how the node set numbers its members: a row copied from
      // an earlier build (or a translate's) then equals the row computed afresh bit for bit
      // wherever the offsets are exact (the adaptive cases' dyadic lattices), and a restart
      // continues the incremental rebuilds' run exactly.
      const int* ord = sorted_position.empty() ? nullptr : sorted_position.data() + start;
      std::span<const Index> members = st;
      if (ord) {
        canonical.resize(st.size());
        for (std::size_t k = 0; k < st.size(); ++k) canonical[k] = st[ord[k]];
        members = canonical;
      }
      try {
        engine.compute(nodes, i, members, w, ws);
        // A row with a NaN or an infinity (a local system singular beyond what the engine's own
        // check saw) stops the build naming its node, instead of turning the run into NaN.
        if (!w.allFinite()) throw StencilError{i, "non-finite weights (a singular local system)"};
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
          values[o][start + (ord ? static_cast<std::size_t>(ord[k]) : k)] =
              w(op_index(ops[o]), static_cast<Eigen::Index>(k));
    }
  }
  throw_if_interrupted("the weights' assembly", -1, 0.0);
  if (!translate.empty() && bad_node < 0)
    copy_translated_rows(stencils, translate, sorted_position, values);
  if (bad_node >= 0) throw stencil_failure(nodes, stencils, engine, bad_node, bad_what);
  if (reuse) *reuse = {copied, nodes.size() - copied, count_translated(translate)};
  Operators::Matrices mats;
  for (std::size_t o = 0; o < ops.size(); ++o) mats[op_index(ops[o])] = std::move(built[o]);
  return Operators(nodes, std::move(mats));
}

Operators build_operators(const NodeSet& nodes, WeightEngine& engine, std::span<const Op> ops,
                          BuildTimings* timings, Stencils* stencils_out,
                          const PreviousBuild* previous, ReuseStats* reuse) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const NeighbourSearch search(nodes);
  Stencils stencils;
  PreviousBuild prev;
  std::vector<Index> old_of_new;
  std::vector<char> kept;
  if (previous && previous->nodes && previous->stencils) {
    prev = *previous;
    if (prev.old_of_new.empty()) {
      old_of_new = same_positions(nodes, *prev.nodes);
      prev.old_of_new = old_of_new;
    }
    stencils = rebuild_stencils(nodes, search, engine, *prev.nodes, *prev.stencils, prev.old_of_new,
                                &kept);
    prev.stencil_kept = kept;
  } else {
    stencils = build_stencils(nodes, search, engine);
  }
  const auto t1 = clock::now();
  Operators result =
      assemble_operators(nodes, stencils, engine, ops, previous ? &prev : nullptr, reuse);
  if (reuse)
    reuse->stencils_kept = static_cast<Index>(std::count(kept.begin(), kept.end(), char(1)));
  const auto t2 = clock::now();
  if (timings) {
    timings->search = std::chrono::duration<double>(t1 - t0).count();
    timings->weights = std::chrono::duration<double>(t2 - t1).count();
  }
  if (stencils_out) *stencils_out = std::move(stencils);
  return result;
}

}  // namespace meshfree
