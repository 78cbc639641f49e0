// The discrete pressure projection of SPEC §5: A = D.P.G (divergence of the gradient, the
// velocity corrected at non-wall nodes only), closed with zero-normal-derivative rows at the
// wall nodes and one pinned node, factorised once with a sparse LU while the nodes do not
// change. With phi = A^-1 (D.u*/dt), u = u* - dt P G phi is divergence-free at every non-wall
// node to solver accuracy; the paper's iteration (Dp = -gamma D.u, u -= dt G Dp) converges to
// the same phi, and is kept as the selectable alternative. One code path for one and many
// processes: the rows are a partition's (every node on one process), the divergence and the
// correction read the halo through ghosted vectors when there is one, maxima are over the
// processes. What differs is the factorisation: on one process Eigen's sparse LU of A and of the
// iteration's wall block; split, A's interior rows come from PETSc's MatMatMult of the
// distributed operators, A is factorised once by MUMPS's parallel LU, and the iteration's wall
// values solve the wall rows jointly over the processes (core/boundary's insertion with the
// exchange of core/parallel/distributed_boundary, the walls as Neumann rows and the pinned node
// as a Dirichlet one), each set up at its first use.
#pragma once

#include <petscksp.h>

#include <Eigen/SparseLU>
#include <memory>
#include <vector>

#include "core/operators/fields.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/parallel/distributed_boundary.hpp"
#include "core/parallel/ghosted_fields.hpp"
#include "core/solvers/petsc_matrix.hpp"

namespace meshfree {

// The wall rows' smoothing beta h_i (D.G - L)_i, one row per wall node in walls' order (N
// columns; the Laplacian must be built); empty for beta = 0. The difference of the wide and the
// compact Laplacian, zero at the operators' order for a smooth phi, removes the node-to-node
// sawtooth of phi along a wall that n.G alone leaves nearly free: A's smallest singular value,
// whose left vector is that sawtooth on a body's wall rows, and through it a projection of norm
// in the thousands, where an orthogonal one has 1 (docs/geometry.md, "The unsteady flow").
SparseMatrix wall_smoothing_rows(const NodeSet& nodes, const Operators& ops,
                                 const std::vector<Index>& walls, double beta);

// The serial pressure matrix A (N x N): D.P.G at the non-wall nodes, n.G at the walls (the
// tag's outward normal; plus their wall_smoothing row, if given), the identity row at pin and at
// the outflow nodes (phi = 0 there). Its smallest singular values after the pin's measure how
// well the operators couple pressure to velocity (tests/core/operators/test_stability).
Eigen::SparseMatrix<double> pressure_matrix(const NodeSet& nodes, const Operators& ops,
                                            const std::vector<Index>& walls, Index pin,
                                            const std::vector<Index>& outflow = {},
                                            const SparseMatrix& wall_smoothing = {});

class PressureProjection {
 public:
  // walls: nodes whose velocity is prescribed (their rows become n.grad phi = 0, with the
  // tag's outward normal); pin: the node whose phi is fixed at zero. Split: nodes is the block's
  // local set, ops and walls the owned rows', pin an owned row or -1 (pinned elsewhere).
  // outflow: nodes of a pressure outflow, p = 0 there (phi = 0 rows; their velocity is corrected
  // like the interior's); with them no node is pinned and the iteration is refused.
  // wall_smoothing: wall_smoothing_rows' beta (one process; the iteration is refused with it).
  PressureProjection(const NodeSet& nodes, const Operators& ops, const std::vector<Index>& walls,
                     Index pin, const FlowPartition& partition = {},
                     const std::vector<Index>& outflow = {}, double wall_smoothing = 0.0);
  ~PressureProjection();
  PressureProjection(const PressureProjection&) = delete;
  PressureProjection& operator=(const PressureProjection&) = delete;

  // Projects the N x 2 velocity in place (non-wall nodes) and returns the pressure increment
  // phi (to be added to p / rho, i.e. p += rho * phi). wall_normal_gradient, when given (size
  // N, read at wall nodes), is the n.grad phi each wall row imposes; otherwise zero.
  const Eigen::VectorXd& project(Fields& velocity, double dt,
                                 const Eigen::VectorXd* wall_normal_gradient = nullptr);
  // The paper's iteration on the same operators: repeats dp = -gamma div at the non-wall
  // nodes, wall values of dp from the direct solve's wall rows (n.grad dp = the given normal
  // gradient, or 0), u -= dt G dp, until max |div| < tol; so its fixed point is the direct
  // solve's. Returns the iterations used; throws RunError if max_iterations is reached.
  int iterate(Fields& velocity, Eigen::VectorXd& p_over_rho, double dt, double gamma, double tol,
              int max_iterations, const Eigen::VectorXd* wall_normal_gradient = nullptr);
  // Over the non-wall nodes but the outflow's, whose rows fix phi (all processes).
  double max_divergence(const Fields& velocity) const;
  // The wall rows' smoothing (wall_smoothing_rows, in walls' order; empty: none).
  const SparseMatrix& wall_smoothing() const { return wall_smoothing_; }

 private:
  void divergence(const Fields& velocity);
  void correct_velocity(Fields& velocity, double dt);  // v -= dt G phi at non-wall nodes
  // phi at the wall nodes from their rows n.G phi = target, given the interior phi.
  void wall_values(const Eigen::VectorXd* wall_normal_gradient);
  void build_distributed();
  void factorise_distributed();       // the direct solve's matrix and MUMPS factors
  void distributed_wall_insertion();  // the iteration's wall rows
  // grad f at the owned rows (x and y), the halo fetched when split.
  void gradient(const Eigen::VectorXd& f, Eigen::VectorXd& fx, Eigen::VectorXd& fy) const;
  void divergence_of(const Fields& v, Eigen::VectorXd& div) const;
  const Operators& ops_;
  FlowPartition partition_;
  Index n_ = 0;
  std::unique_ptr<GhostedFields> ghosted_v_, ghosted_f_;
  mutable Fields velocity_;         // u, v alone of a state with a scalar column
  const NodeSet* nodes_ = nullptr;  // the rows' nodes (their tags' normals)
  std::unique_ptr<PetscMatrix> a_;
  std::unique_ptr<PetscVector> rhs_, sol_;
  KSP ksp_ = nullptr;
  std::unique_ptr<NodeSet> wall_nodes_;  // the rows' nodes tagged as the wall rows' conditions
  std::unique_ptr<BoundaryInsertion> wall_insertion_;
  Fields phi_column_;
  Eigen::VectorXd wall_data_;
  std::vector<char> wall_, outflow_;
  Index pin_;
  std::vector<Index> walls_;
  bool has_outflow_ = false;
  SparseMatrix wall_smoothing_;  // wall_smoothing_rows (empty: none)
  SparseMatrix wall_rows_;       // n.G at the wall nodes, interior columns (walls_.size() x N)
  Eigen::SparseLU<Eigen::SparseMatrix<double>> wall_lu_;  // their wall-wall block
  Eigen::VectorXd wall_rhs_, wall_phi_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;
  Eigen::VectorXd div_, phi_, gx_, gy_;
};

}  // namespace meshfree
