// Nodes for a domain a user describes (core/geometry/domain): its boundary at spacing h(x) with
// the exact outward normals and part names, then the interior by the advancing-front
// Poisson-disk fill of Slak & Kosec (SIAM J. Sci. Comput. 2019): each node, in the order they
// were placed, offers `candidates` points on the circle (sphere) of radius h around it, turned
// by a random rotation; a candidate inside the domain and at least zeta h(candidate) from every
// node placed so far becomes a node and offers its own. In 3D the candidates are a spherical
// Fibonacci set (nearly even directions). Deterministic for a seed.
#pragma once

#include <cstdint>
#include <string>

#include "core/geometry/domain.hpp"
#include "core/nodes/node_set.hpp"

namespace meshfree {

struct FillParams {
  int candidates = 0;                      // per node; 0: default_candidates(dim)
  std::uint64_t seed = 1;                  // the random rotations
  double zeta = 1.0 - 1e-10;               // the accepted separation in units of h(candidate)
  Index max_nodes = 0;                     // the most nodes the fill may place (> 0)
  std::string bound = "the fill's bound";  // what sets max_nodes, for the message
};

// The fill's bound: max_nodes, or fewer when the machine's memory (memory_share of
// machine_memory_bytes, at bytes_per_node) holds fewer; `bound` says which.
void bound_fill(FillParams& params, long max_nodes, double bytes_per_node);

// The candidates per node unless given: 15 in 2D (Slak & Kosec's choice), 40 in 3D.
int default_candidates(int dim);

// The node set: the boundary nodes first (kind Dirichlet with value 0 until a case attaches
// its conditions, normal and part set), then the interior ones; spacing h(x), volume h^d.
// Throws InputError if the fill would exceed max_nodes, naming it.
NodeSet fill_domain(const Domain& domain, const SpacingField& h, const FillParams& params);

}  // namespace meshfree
