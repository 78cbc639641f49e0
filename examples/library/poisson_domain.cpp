// Poisson's equation on a domain that is not a box, with meshfree's operator layers only
// (meshfree::operators: no PETSc, no MPI). -lap u = f on the unit disc with an elliptic hole,
// exact solution u = sin(2x) cos(3y): u given on the outer circle (Dirichlet), du/dn given on
// the hole (Neumann). For each spacing h the domain is filled with nodes (Poisson-disk fill),
// the Laplacian is assembled by a weight engine, the boundary rows are put in and the system is
// solved by Eigen's sparse LU; the relative max and RMS errors are printed with their observed
// orders (the max error is the Neumann nodes' on the hole, whose one-sided stencils converge
// erratically; the RMS error shows the method's order).
//
//   poisson_domain                    RBF-FD and GSPH at h = 0.1, 0.05, 0.025, 0.0125
//   poisson_domain rbf-fd 0.1 0.05    one method, the spacings given
#include <Eigen/SparseLU>
#include <cmath>
#include <cstdio>
#include <meshfree/operators.hpp>
#include <string>
#include <vector>

#include "disc_with_hole.hpp"

using namespace meshfree;

namespace {

using disc_with_hole::exact;
using disc_with_hole::make_domain;
using disc_with_hole::make_nodes;  // 1.-2. the domain, its nodes and conditions

struct Errors {
  double max = 0.0, rms = 0.0;  // relative to max |u|
};

// 3.-5. Operators, the system with its boundary rows, the solve, the errors.
Errors solve(const NodeSet& nodes, const std::string& method) {
  MethodParams params;
  params.method = method;
  auto engine = make_engine(params, nodes.dim());
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  Operators ops = build_operators(nodes, *engine, wanted);

  const SparseMatrix minus_laplacian = -ops[Op::Laplacian];
  const Eigen::SparseMatrix<double> a = with_boundary_rows(minus_laplacian, nodes, ops);
  Eigen::VectorXd f(nodes.size()), u_exact(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i) {
    u_exact[i] = exact(nodes.point(i));
    f[i] = 13.0 * u_exact[i];  // -lap u = (4 + 9) u
  }
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
  if (lu.info() != Eigen::Success) throw RunError("the sparse LU failed: " + lu.lastErrorMessage());
  const Eigen::VectorXd u = lu.solve(boundary_rhs(f, nodes));
  const double scale = u_exact.cwiseAbs().maxCoeff();
  return {(u - u_exact).cwiseAbs().maxCoeff() / scale,
          (u - u_exact).norm() / std::sqrt(static_cast<double>(u.size())) / scale};
}

}  // namespace

int main(int argc, char** argv) try {
  std::vector<std::string> methods = {"rbf-fd", "gsph"};
  std::vector<double> spacings = {0.1, 0.05, 0.025, 0.0125};
  if (argc > 1) methods = {argv[1]};
  if (argc > 2) {
    spacings.clear();
    for (int k = 2; k < argc; ++k) spacings.push_back(std::stod(argv[k]));
  }
  const Domain domain = make_domain();
  std::printf("%-8s %8s %8s %11s %6s %11s %6s\n", "method", "h", "nodes", "max error", "order",
              "rms error", "order");
  for (const std::string& method : methods) {
    Errors previous;
    double previous_h = 0.0;
    for (double h : spacings) {
      const NodeSet nodes = make_nodes(domain, h);
      const Errors e = solve(nodes, method);
      const auto order = [&](double now, double before) {
        if (previous_h == 0.0) return std::string("-");
        return std::to_string(std::log(before / now) / std::log(previous_h / h)).substr(0, 4);
      };
      std::printf("%-8s %8.4g %8d %11.4e %6s %11.4e %6s\n", method.c_str(), h, nodes.size(), e.max,
                  order(e.max, previous.max).c_str(), e.rms, order(e.rms, previous.rms).c_str());
      previous = e;
      previous_h = h;
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "poisson_domain: %s\n", e.what());
  return 2;
}
