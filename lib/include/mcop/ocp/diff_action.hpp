#pragma once
/// \file diff_action.hpp
/// Differential (continuous-time) action models: v̇ = a(x, u) and a running cost ℓ(x, u), with
/// derivatives Fx = ∂a/∂x (nv × ndx), Fu = ∂a/∂u (nv × nu). Integrators (integrator.hpp) turn
/// them into discrete ActionModels.
#include <memory>

#include "mcop/contact/contact_dynamics.hpp"
#include "mcop/ocp/actuation.hpp"
#include "mcop/ocp/costs.hpp"

namespace mcop::ocp {

struct DiffActionData {
  DiffActionData(const Model& model, int nu, const std::shared_ptr<CostData>& costs,
                 const std::vector<RigidContact>* contacts);
  Data pin;                                  ///< multibody workspace
  std::unique_ptr<ContactData> contact;      ///< contact workspace (contact dynamics only)
  std::shared_ptr<CostData> costs;
  ResidualContext ctx;
  double cost = 0.0;
  VectorX xout;   ///< nv: v̇
  MatrixX Fx;     ///< nv × ndx
  MatrixX Fu;     ///< nv × nu
  VectorX tau;    ///< nv: S u
};

class DiffActionModel {
 public:
  virtual ~DiffActionModel() = default;
  const StateMultibody& state() const { return *state_; }
  std::shared_ptr<StateMultibody> statePtr() const { return state_; }
  /// Controls of the knot: the actuation's nu, and for DiffActionForcesFwd the contact forces after.
  int nu() const { return nu_; }
  const Actuation& actuation() const { return actuation_; }
  const CostSum& costs() const { return *costs_; }

  /// v̇ and ℓ at (x, u) (running), or ℓ at x with zero control and no dynamics (terminal).
  virtual void calc(DiffActionData& d, RefConstVector x, RefConstVector u) const = 0;
  virtual void calcTerminal(DiffActionData& d, RefConstVector x) const;
  virtual void calcDiff(DiffActionData& d, RefConstVector x, RefConstVector u) const = 0;
  virtual void calcDiffTerminal(DiffActionData& d, RefConstVector x) const;
  virtual std::shared_ptr<DiffActionData> createData() const;
  /// Controls holding x still: S u = h(q, 0) in the least-squares sense on actuated dofs.
  virtual void quasiStatic(DiffActionData& d, RefVector u, RefConstVector x) const;
  /// Bounds of the nu controls (box-fddp): ±effort of the actuated dofs (URDF or robot.actuation).
  virtual void controlLimits(VectorX& lower, VectorX& upper) const;

 protected:
  /// The placements (d.pin.oMf) the costs read, from oMi: only their frames when every term says
  /// which (CostSum::framesRead), else every frame.
  void placeCostFrames(DiffActionData& d) const;
  /// `extraControls` controls follow the actuation's (the contact forces of DiffActionForcesFwd).
  DiffActionModel(std::shared_ptr<StateMultibody> state, Actuation actuation,
                  std::shared_ptr<CostSum> costs, int extraControls = 0);
  std::shared_ptr<StateMultibody> state_;
  Actuation actuation_;
  std::shared_ptr<CostSum> costs_;
  int nu_ = 0;
  VectorX zeroU_;
};

/// Free forward dynamics v̇ = ABA(q, v, S u) = M⁻¹ (S u − h), derivatives from
/// computeABADerivatives.
class DiffActionFreeFwd : public DiffActionModel {
 public:
  DiffActionFreeFwd(std::shared_ptr<StateMultibody> state, Actuation actuation,
                    std::shared_ptr<CostSum> costs);
  void calc(DiffActionData& d, RefConstVector x, RefConstVector u) const override;
  void calcDiff(DiffActionData& d, RefConstVector x, RefConstVector u) const override;
};

/// Contact forward dynamics (KKT, contact_dynamics.hpp): v̇ and the contact forces λ (read by
/// contact-force residuals through the ResidualContext).
class DiffActionContactFwd : public DiffActionModel {
 public:
  DiffActionContactFwd(std::shared_ptr<StateMultibody> state, Actuation actuation,
                       std::shared_ptr<CostSum> costs, std::vector<RigidContact> contacts,
                       double damping = 0.0);
  void calc(DiffActionData& d, RefConstVector x, RefConstVector u) const override;
  void calcDiff(DiffActionData& d, RefConstVector x, RefConstVector u) const override;
  std::shared_ptr<DiffActionData> createData() const override;
  /// Controls and contact forces holding x still: the minimum-norm [u; λ] with
  /// S u + Jcᵀ λ = g(q) (v = 0, v̇ = 0), so the contacts carry the weight the unactuated root
  /// cannot (Crocoddyl's quasiStatic does the same for its contact models). Allocates (an
  /// initial-guess routine, not a hot path).
  void quasiStatic(DiffActionData& d, RefVector u, RefConstVector x) const override;
  const std::vector<RigidContact>& contacts() const { return contacts_; }
  double damping() const { return damping_; }
  /// Rows of the contact Jacobian (Σ dim of the contacts).
  int nc() const { return nc_; }

 protected:
  /// `forcesAsControls`: the contacts' rows follow the torques among the controls.
  DiffActionContactFwd(std::shared_ptr<StateMultibody> state, Actuation actuation,
                       std::shared_ptr<CostSum> costs, std::vector<RigidContact> contacts,
                       double damping, bool forcesAsControls);
  std::vector<RigidContact> contacts_;
  double damping_;
  int nc_ = 0;
};

/// The single formulation's dynamics (lecture notes: physics as constraints of the optimisation):
/// the contact forces are decision variables. The control is u = [u_τ; λ] (nu_τ + nc) and
///   v̇ = M⁻¹ (S u_τ + J_cᵀ λ − h)      (forcedDynamics, contact_dynamics.hpp),
/// the free dynamics plus the contacts' generalised forces; nothing holds the contact points: the
/// problem does, by costs on their positions (an augmented Lagrangian, lib/problem). λ is copied into
/// ContactData::lambda so that force residuals built with ContactQuantity::Decision (and the
/// viewer's force arrows) read it. Fx = [∂v̇/∂q, ∂v̇/∂v] at fixed λ, Fu = [M⁻¹S, M⁻¹J_cᵀ].
class DiffActionForcesFwd : public DiffActionContactFwd {
 public:
  /// `costs` are built for nu_τ + nc controls.
  DiffActionForcesFwd(std::shared_ptr<StateMultibody> state, Actuation actuation,
                      std::shared_ptr<CostSum> costs, std::vector<RigidContact> contacts);
  void calc(DiffActionData& d, RefConstVector x, RefConstVector u) const override;
  void calcDiff(DiffActionData& d, RefConstVector x, RefConstVector u) const override;
  /// [u_τ; λ]: the minimum-norm controls and forces with S u_τ + J_cᵀ λ = g(q) (as the KKT model's).
  void quasiStatic(DiffActionData& d, RefVector u, RefConstVector x) const override;
  /// ±effort for u_τ, unbounded forces (their cone is a cost).
  void controlLimits(VectorX& lower, VectorX& upper) const override;
  /// Controls that are torques: the first nu_τ = actuation().nu().
  int nuTorque() const { return actuation_.nu(); }
};

}  // namespace mcop::ocp
