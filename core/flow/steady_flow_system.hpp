// The discrete steady incompressible flow (SPEC §5, paper eqs 8-10) as one nonlinear system
// F(u, v, p[, T]) = 0: exactly the fixed point that the explicit march of IncompressibleFlow
// converges to, on the same operators and rows —
//   interior nodes:  nu L w - (w + V).(grad w + grad V) + f - G p (+ b (T - T_ref)) = 0, D.w = 0,
//                    kappa L T - (w + V).grad T = 0;
//   wall nodes:      w = the wall velocity; n.G p = 0 (--wall-pressure zero, and at corners) or
//                    n.G p = n.(nu rot-lap w - (w + V).grad(w + V) + f + b (T - T_ref)) (momentum,
//                    the march's wall rows at p_old = p); the pinned node: p = 0;
//   scalar boundary: T = value (Dirichlet), n.G_T T = value (Neumann), as BoundaryInsertion;
//   outflow nodes:   the "do-nothing" condition nu n.grad w - p n = 0 and D.w = 0 (Schäfer &
//                    Turek's outflow), which fixes the pressure's level: no node is pinned.
// (V: an optional background Stokes flow, the subtracted corner singularity.) The unknowns are
// stacked by field, [u; v; p; T], N each. The Jacobian is exact, assembled from the operators'
// rows (products of diagonal matrices with Dx, Dy, L), into a pattern fixed at construction.
// Distributed (a FlowPartition given): the rows are a process's owned nodes (the
// first rows of the block's local set), the operators its owned rows
// (core/parallel/distributed_block), the unknowns its owned nodes' [u; v; p(; T)], and the residual
// fetches the halo's values through PETSc ghosted vectors. The wall rows' rotational term is Dx or
// Dy of the vorticity: its residual takes the owned rows' vorticity and one more halo exchange; its
// Jacobian rows (products of two operators) come from PETSc's MatMatMult of the distributed
// operators, so they reach the halo's own stencil members, which the Jacobian's columns then
// include. The scalar's conditions then come from the owned rows' tags, its Neumann rows from the
// ActiveScalar's neumann_gradient. The stabilisation's D.(G p) likewise: G p's halo fetched for the
// residual, the rows of the products Dx Dx + Dy Dy for the Jacobian.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/flow/incompressible_flow.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/parallel/ghosted_fields.hpp"
#include "core/solvers/newton_solver.hpp"

namespace meshfree {

class SteadyFlowSystem : public NonlinearSystem {
 public:
  // The same arguments as IncompressibleFlow (params.nu, body_force and wall_pressure are used).
  // With a partition that splits the nodes: nodes is the block's local set, ops its owned rows,
  // walls the owned wall nodes (local indices), the background its owned rows; the pressure is
  // pinned at the wall node of smallest node-set index (the serial walls.front() of a wall list
  // in node-set order). The scalar's conditions are the owned rows' tags there.
  SteadyFlowSystem(const NodeSet& nodes, const Operators& ops, const std::vector<Index>& walls,
                   std::function<Eigen::Vector2d(Index)> wall_velocity, const FlowParams& params,
                   const ActiveScalar* scalar = nullptr, const BackgroundFlow* background = nullptr,
                   const FlowPartition& partition = {}, const std::vector<Index>& outflow = {});

  Index size() const override { return fields_ * n_; }
  PetscInt first_row() const override { return first_row_; }
  const std::vector<PetscInt>& global_columns() const override { return global_columns_; }
  Index nodes() const { return n_; }
  int fields() const { return fields_; }
  void residual(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f) override;
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, SparseMatrix& j) override;
  // max over rows of |F_r| / scale: momentum rows (and the wall pressure rows) by
  // momentum_scale, velocity and continuity rows by velocity_scale (per unit length), scalar
  // rows by scalar_scale.
  double residual_measure(const Eigen::Ref<const Eigen::VectorXd>& f) const override;
  void set_residual_scales(double velocity, double momentum, double scalar);

  // Pressure stabilisation (off unless set; collective when split). The interior continuity rows
  //   D.w - tau_i (L p - D.(G p))_i = 0,  tau_i = alpha / (2 U / h_i + 4 nu / h_i^2),
  // and the wall pressure rows  n.G p - n.a + beta h_i (D.(G p) - L p)_i = 0:  the difference
  // of the compact and the wide Laplacian of p (Rhie & Chow's pressure smoothing, on the
  // operators' rows) vanishes at the operators' order for a smooth p and damps the pressure
  // modes that D.G p does not see, in the interior and (the node-to-node sawtooth that the
  // one-sided normal derivative leaves free) along the walls. U: the flow's reference speed.
  void set_pressure_stabilisation(double alpha, double speed, double beta);

  // Continuation parameters.
  void set_viscosity(double nu) {
    nu_ = nu;
    update_stabilisation();
  }
  void set_buoyancy(const Eigen::Vector2d& b) { buoyancy_ = b; }
  double viscosity() const { return nu_; }

  // The state as the march holds it (N x 2 or N x 3 fields, and p / rho; the owned rows when
  // distributed) and back.
  Eigen::VectorXd pack(const Fields& v, const Eigen::VectorXd& p) const;
  void unpack(const Eigen::VectorXd& x, Fields& v, Eigen::VectorXd& p) const;

 private:
  enum class Row : char { Interior, Wall, WallMomentum, Pin, Outflow };
  enum class ScalarRow : char { Interior, Dirichlet, Neumann };
  void gradients(const Eigen::Ref<const Eigen::VectorXd>& x);  // fills the work fields below
  template <class Sink>
  void jacobian_row(Index r, Sink& sink) const;
  void build_pattern();
  void update_stabilisation();  // tau_ for the current viscosity
  // The rows the pressure smoothing acts on: the interior and the wall pressure rows.
  bool smoothed_row(Index i) const {
    return kind_[i] == Row::Interior || kind_[i] == Row::Wall || kind_[i] == Row::WallMomentum;
  }
  // Split: the wall rows' products and, for the smoothing's rows (none: no smoothing), D.G - L,
  // in the Jacobian's node columns (jcol_ and global_columns_ set). Collective.
  void distributed_products(const std::vector<Index>& smoothing_rows);
  const NodeSet& nodes_;
  const Operators& ops_;
  const SparseMatrix *dx_ = nullptr, *dy_ = nullptr, *lap_ = nullptr;
  Index n_ = 0;
  // Columns: ncol_ of the operators (owned, then the halo; n_ on one process); jcol_ of the
  // Jacobian's node columns (ncol_, then the halo's stencil members the wall products reach).
  Index ncol_ = 0, jcol_ = 0;
  FlowPartition partition_;
  bool split_ = false;
  PetscInt first_row_ = 0;  // this process's first row of the global system
  std::vector<PetscInt>
      global_columns_;  // Jacobian column (field * jcol_ + c) -> global; empty serially
  std::unique_ptr<GhostedFields> ghosted_state_, ghosted_vorticity_, ghosted_gradient_;
  std::vector<Index> momentum_rows_;          // the WallMomentum rows, in wall-slot order
  SparseMatrix wdx_, wdy_;                    // the wall rows of Dx and Dy (distributed residual)
  Eigen::VectorXd uc_, vc_, pc_, tc_, vort_;  // distributed: owned + halo values
  int fields_ = 3;
  bool has_scalar_ = false, has_background_ = false, momentum_walls_ = false;
  double nu_ = 1.0, kappa_ = 0.0, t_ref_ = 0.0;
  Eigen::Vector2d force_ = Eigen::Vector2d::Zero(), buoyancy_ = Eigen::Vector2d::Zero();
  Index pin_ = -1;
  std::vector<Row> kind_;  // per node: the velocity/pressure row kind
  std::vector<ScalarRow> scalar_kind_;
  std::vector<Index> wall_slot_;     // node -> row of the wall-row products, or -1
  std::vector<Index> neumann_slot_;  // node -> row of the scalar's Neumann rows, or -1
  Eigen::VectorXd wall_u_, wall_v_, scalar_value_;
  Eigen::Matrix<double, Eigen::Dynamic, 2> normal_;
  BackgroundFlow background_;
  // The wall rows of Dx and Dy times Dx and Dy (the rotational viscous term at wall nodes), in
  // the Jacobian's node columns.
  SparseMatrix wxx_, wxy_, wyx_, wyy_;
  SparseMatrix neumann_rows_;
  // The stabilisation: D.G - L (interior and wall rows, zero elsewhere), tau, (D.G - L) p.
  double stab_alpha_ = 0.0, stab_speed_ = 0.0, wall_smoothing_ = 0.0;
  SparseMatrix smoothing_;
  Eigen::VectorXd tau_, smoothed_p_;
  double velocity_scale_ = 1.0, momentum_scale_ = 1.0, scalar_scale_ = 1.0;
  // Work: total velocity, gradients of the state (columns u, v, T), Laplacians, grad p.
  Eigen::VectorXd ut_, vt_, gux_, guy_, gvx_, gvy_, gtx_, gty_, lu_, lv_, lt_, px_, py_, wl_u_,
      wl_v_, wn_t_;
  SparseMatrix pattern_;
};

}  // namespace meshfree
