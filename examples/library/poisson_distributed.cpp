// The Poisson problem of poisson_domain.cpp on any number of processes (link meshfree::solvers;
// run it as `mpirun -np 2 poisson_distributed`): every process generates the same nodes (the
// fill is deterministic), the node set is split among the processes (Morton order refined by
// PT-Scotch on the stencil graph), each process assembles the rows it owns, and PETSc solves the
// distributed system (MUMPS's parallel LU). One process is the trivial split: the same program,
// the same code path. The relative max error over all processes is printed.
//
//   poisson_distributed                 RBF-FD at h = 0.05 and 0.025
//   mpirun -np 2 poisson_distributed gsph 0.05
#include <cmath>
#include <cstdio>
#include <meshfree/solvers.hpp>
#include <string>
#include <vector>

#include "disc_with_hole.hpp"

using namespace meshfree;

namespace {

using disc_with_hole::exact;
using disc_with_hole::make_domain;
using disc_with_hole::make_nodes;  // 1.-2. the domain, its nodes and conditions

// 3.-5. This process's rows of the system, the distributed solve, the error over all processes.
double solve(const ProcessGroup& group, const NodeSet& nodes, const std::string& method) {
  MethodParams params;
  params.method = method;
  auto engine = make_engine(params, 2);
  const DistributedBlock block = make_distributed_block(group, nodes, *engine);
  const NodeSet& rows = block.split ? block.local : nodes;  // owned nodes first
  const Op wanted[] = {Op::Laplacian, Op::Dx, Op::Dy};
  const std::vector<SparseMatrix> d = owned_row_operators(block, nodes, *engine, wanted);
  const SparseMatrix minus_laplacian = -d[0];
  const SparseMatrix a = with_boundary_rows(minus_laplacian, rows, std::span(d).subspan(1));

  const Index n = block.owned_count();
  Eigen::VectorXd b(n), x = Eigen::VectorXd::Zero(n), u_exact(n);
  for (Index i = 0; i < n; ++i) {
    u_exact[i] = exact(rows.point(i));
    b[i] = rows.is_boundary(i) ? rows.tag(i).value : 13.0 * u_exact[i];
  }
  LinearSolver solver(group, block, a, LinearSolverParams{});
  solver.solve(b, x, "the Poisson solve");
  const double error = group.max(n > 0 ? (x - u_exact).cwiseAbs().maxCoeff() : 0.0);
  return error / group.max(u_exact.cwiseAbs().maxCoeff());
}

}  // namespace

int main(int argc, char** argv) try {
  PetscSession petsc({});
  const ProcessGroup group(PETSC_COMM_WORLD);
  const std::string method = argc > 1 ? argv[1] : "rbf-fd";
  std::vector<double> spacings = {0.05, 0.025};
  if (argc > 2) spacings = {std::stod(argv[2])};
  for (double h : spacings) {
    const NodeSet nodes = make_nodes(make_domain(), h);
    const double error = solve(group, nodes, method);
    if (group.is_root())
      std::printf("%-8s h = %-8.4g nodes = %-7d processes = %d   max error = %.10e\n",
                  method.c_str(), h, nodes.size(), group.size, error);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "poisson_distributed: %s\n", e.what());
  return 2;
}
