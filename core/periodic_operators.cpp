#include "core/periodic_operators.hpp"

#include "core/errors.hpp"

namespace meshfree {

PeriodicExtension periodic_extension(const NodeSet& nodes, const PeriodicAxis& pa, double reach) {
  require_param(pa.period > 0.0, "period", pa.period, "> 0");
  require_param(reach < 0.5 * pa.period, "periodic stencil reach", reach, "below half the period");
  PeriodicExtension ext{NodeSet(nodes.dim()), {}};
  ext.nodes.reserve(nodes.size() * 2);
  for (Index i = 0; i < nodes.size(); ++i) {
    const double x = nodes.coord(i, pa.axis);
    if (x < pa.lo - 1e-12 || x >= pa.lo + pa.period - 1e-12)
      throw InputError("periodic node set: node " + std::to_string(i) + " lies outside [lo, lo + period)");
    ext.nodes.add(nodes.point(i), nodes.spacing(i), nodes.volume(i), nodes.tag(i));
    ext.origin.push_back(i);
  }
  for (Index i = 0; i < nodes.size(); ++i) {
    const double s = nodes.coord(i, pa.axis) - pa.lo;
    for (double shift : {pa.period, -pa.period}) {
      const double image = s + shift;
      if (image < -reach || image > pa.period + reach) continue;
      Eigen::VectorXd x = nodes.point(i);
      x[pa.axis] += shift;
      ext.nodes.add(x, nodes.spacing(i), nodes.volume(i), nodes.tag(i));
      ext.origin.push_back(i);
    }
  }
  // The periodic images of a tensor grid's columns extend the grid.
  if (nodes.is_tensor_grid()) ext.nodes.mark_tensor_grid();
  return ext;
}

Operators build_periodic_operators(const NodeSet& nodes, WeightEngine& engine, std::span<const Op> ops,
                                   const PeriodicAxis& pa) {
  // Reach: the largest stencil radius, with room for nearest-node fallbacks.
  double reach = 0.0;
  for (Index i = 0; i < nodes.size(); ++i) reach = std::max(reach, engine.stencil_rule(nodes, i).radius);
  reach *= 1.5;
  const PeriodicExtension ext = periodic_extension(nodes, pa, reach);
  const Operators full = build_operators(ext.nodes, engine, ops);
  const Index n = nodes.size();
  Operators::Matrices mats;
  for (int k = 0; k < kOpCount; ++k) {
    const Op op = static_cast<Op>(k);
    if (!full.has(op)) continue;
    const SparseMatrix& m = full.get(op);
    std::vector<Eigen::Triplet<double>> t;
    for (Index i = 0; i < n; ++i)
      for (SparseMatrix::InnerIterator it(m, i); it; ++it) t.emplace_back(i, ext.origin[it.col()], it.value());
    auto folded = std::make_shared<SparseMatrix>(n, n);
    folded->setFromTriplets(t.begin(), t.end());  // sums a node and its images
    mats[k] = std::move(folded);
  }
  return Operators(nodes, std::move(mats));
}

}  // namespace meshfree
