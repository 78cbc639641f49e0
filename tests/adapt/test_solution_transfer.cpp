// The transfer's matrix (adapt/solution_transfer): each row depends on its own target node only,
// so a process's rows of a distributed grid sequence (problems/common/steady_solver) are the serial
// rows bit for bit; the nodes both sets share keep their values; cubics move exactly.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

#include "adapt/solution_transfer.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/parallel/distributed_block.hpp"

using namespace meshfree;

TEST_CASE("the transfer's rows of any subset of the targets are the whole transfer's",
          "[adapt][transfer][quick]") {
  const NodeSet coarse = uniform_grid(2, 9), fine = uniform_grid(2, 17);
  const SparseMatrix whole = transfer_matrix(coarse, fine);
  REQUIRE(whole.rows() == fine.size());
  REQUIRE(whole.cols() == coarse.size());

  std::vector<Index> subset(static_cast<std::size_t>(fine.size()));
  std::iota(subset.begin(), subset.end(), Index{0});
  std::shuffle(subset.begin(), subset.end(), std::mt19937(7));
  subset.resize(100);
  const SparseMatrix part = transfer_matrix(coarse, node_subset(fine, subset));
  bool same = true;
  for (std::size_t k = 0; k < subset.size(); ++k) {
    SparseMatrix::InnerIterator a(whole, subset[k]), b(part, static_cast<Eigen::Index>(k));
    for (; a && b; ++a, ++b) same = same && a.col() == b.col() && a.value() == b.value();
    same = same && !a && !b;
  }
  CHECK(same);

  // Shared nodes keep their values (one entry 1); a cubic moves exactly; transfer_field agrees.
  Eigen::VectorXd cubic(coarse.size());
  for (Index i = 0; i < coarse.size(); ++i) {
    const double x = coarse.point(i)[0], y = coarse.point(i)[1];
    cubic[i] = x * x * x - 2 * x * y * y + y - 0.5;
  }
  const Eigen::VectorXd moved = whole * cubic;
  double error = 0.0;
  int shared = 0;
  for (Index i = 0; i < fine.size(); ++i) {
    const double x = fine.point(i)[0], y = fine.point(i)[1];
    error = std::max(error, std::abs(moved[i] - (x * x * x - 2 * x * y * y + y - 0.5)));
    if (whole.row(i).nonZeros() == 1 && SparseMatrix::InnerIterator(whole, i).value() == 1.0)
      ++shared;
  }
  CHECK(error < 1e-11);
  CHECK(shared == 81);
  CHECK((transfer_field(coarse, cubic, fine) - moved).cwiseAbs().maxCoeff() == 0.0);
}
