// Neighbour search (nanoflann behind NeighbourSearch) against brute force on random points in
// 1D, 2D and 3D: radius queries (including points exactly on the radius of a grid) and k-nearest.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "core/nodes/neighbour_search.hpp"
#include "core/nodes/node_generators.hpp"

using namespace meshfree;

namespace {

NodeSet random_points(int dim, Index n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  NodeSet nodes(dim);
  Eigen::VectorXd x(dim);
  for (Index i = 0; i < n; ++i) {
    for (int a = 0; a < dim; ++a) x[a] = u(rng);
    nodes.add(x, 0.1, 1e-3);
  }
  return nodes;
}

double dist(const NodeSet& nodes, Index i, const double* q) {
  double s = 0.0;
  for (int a = 0; a < nodes.dim(); ++a)
    s += (nodes.coord(i, a) - q[a]) * (nodes.coord(i, a) - q[a]);
  return std::sqrt(s);
}

}  // namespace

TEST_CASE("radius and k-nearest search agree with brute force", "[core][search][quick]") {
  for (int dim = 1; dim <= 3; ++dim) {
    const NodeSet nodes = random_points(dim, 1500, 11 + dim);
    const NeighbourSearch search(nodes);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-0.1, 1.1);
    for (int trial = 0; trial < 40; ++trial) {
      double q[3] = {u(rng), u(rng), u(rng)};
      const double radius = 0.02 + 0.2 * trial / 40.0;
      std::vector<Index> brute;
      for (Index i = 0; i < nodes.size(); ++i)
        if (dist(nodes, i, q) <= radius) brute.push_back(i);
      std::vector<Index> found = search.within(q, radius);
      std::sort(found.begin(), found.end());
      INFO("dim " << dim << " trial " << trial);
      CHECK(found == brute);

      const Index k = 1 + trial;
      std::vector<Index> order(nodes.size());
      for (Index i = 0; i < nodes.size(); ++i) order[i] = i;
      std::partial_sort(order.begin(), order.begin() + k, order.end(),
                        [&](Index a, Index b) { return dist(nodes, a, q) < dist(nodes, b, q); });
      const std::vector<Index> nn = search.nearest(q, k);
      REQUIRE(nn.size() == static_cast<std::size_t>(k));
      for (Index m = 0; m < k; ++m)
        CHECK(dist(nodes, nn[m], q) == Approx(dist(nodes, order[m], q)));
    }
  }
}

TEST_CASE("points exactly on the support radius of a grid are found", "[core][search][quick]") {
  const NodeSet nodes = uniform_grid(2, 11);
  const NeighbourSearch search(nodes);
  const Index centre = 5 * 11 + 5;
  // radius 2 dx: 13 nodes (|i|+... with i^2 + j^2 <= 4)
  CHECK(search.within(nodes.point_data(centre), 0.2).size() == 13);
  CHECK(search.within(nodes.point_data(centre), 0.3).size() == 29);
}
