// GhostedFields (core/parallel/ghosted_fields) and the owned-row operators on their own, on as
// many processes as the test is started with (ctest runs it on 1 and on 3): after update() every
// ghost row holds its owner's values, component by component, and an owned-row operator's
// product through the halo equals the whole node set's operator applied on one process (the
// same rows, so to rounding of the summation order).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/nodes/node_generators.hpp"
#include "core/operators/operators.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/parallel/ghosted_fields.hpp"
#include "core/weights/engine_registry.hpp"

using namespace meshfree;

namespace {

double tagged_value(Index node, int component) { return 10.0 * node + component + 0.25; }

}  // namespace

TEST_CASE("ghosted fields carry their owners' values and products equal the whole set's",
          "[core][parallel][quick]") {
  const ProcessGroup group(PETSC_COMM_WORLD);
  const NodeSet nodes = uniform_grid(2, 17);
  MethodParams method;
  method.method = "rbf-fd";
  auto engine = make_engine(method, 2);
  const DistributedBlock block = make_distributed_block(group, nodes, *engine);
  CHECK(group.sum(block.owned_count()) == nodes.size());
  CHECK(block.split == (group.size > 1));
  if (group.size > 1) CHECK_FALSE(block.ghosts.empty());

  const int components = 2;
  GhostedFields ghosted(group, block, components);
  std::vector<double> owned(std::size_t(block.owned_count()) * components);
  for (Index r = 0; r < block.owned_count(); ++r)
    for (int c = 0; c < components; ++c)
      owned[std::size_t(r) * components + c] = tagged_value(block.owned[r], c);
  ghosted.assign(owned.data());
  int wrong = 0;
  for (Index k = 0; k < block.column_count(); ++k)
    for (int c = 0; c < components; ++c)
      if (ghosted.data()[std::size_t(k) * components + c] != tagged_value(column_node(block, k), c))
        ++wrong;
  CHECK(wrong == 0);

  // The Laplacian of a smooth field: owned rows through the halo against the whole set's.
  const Op lap[] = {Op::Laplacian};
  const std::vector<SparseMatrix> rows = owned_row_operators(block, nodes, *engine, lap);
  auto whole_engine = make_engine(method, 2);
  const Operators whole = build_operators(nodes, *whole_engine, lap);
  Eigen::VectorXd field(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i)
    field[i] = std::sin(2.0 * nodes.coord(i, 0)) * std::cos(nodes.coord(i, 1));
  const Eigen::VectorXd reference = whole[Op::Laplacian] * field;
  Eigen::VectorXd mine(block.owned_count());
  for (Index r = 0; r < block.owned_count(); ++r) mine[r] = field[block.owned[r]];
  GhostedFields scalar(group, block, 1);
  const Eigen::VectorXd product = scalar.product(rows[0], mine);
  double largest = 0.0, scale = 0.0;
  for (Index r = 0; r < block.owned_count(); ++r) {
    largest = std::max(largest, std::abs(product[r] - reference[block.owned[r]]));
    scale = std::max(scale, std::abs(reference[block.owned[r]]));
  }
  CHECK(largest <= 1e-12 * scale);
}
