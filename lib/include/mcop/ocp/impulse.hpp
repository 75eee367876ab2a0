#pragma once
/// \file impulse.hpp
/// ActionModelImpulse: a contact event as a knot without control (nu = 0) and without duration,
///   x⁺ = [q; v⁺(q, v⁻)],  v⁺ from impulseDynamics (contact_dynamics.hpp) for a set of contacts,
///   cost ℓ(x) = Σ w a(r(x)) — state, kinematic and impulse residuals (ContactQuantity::Impulse)
/// (Crocoddyl ActionModelImpulseFwdDynamics). Fx = [[I, 0], [∂v⁺/∂q, ∂v⁺/∂v⁻]] (ndx × ndx).
#include <vector>

#include "mcop/contact/contact_dynamics.hpp"
#include "mcop/ocp/action.hpp"
#include "mcop/ocp/costs.hpp"

namespace mcop::ocp {

struct ActionDataImpulse : ActionData {
  ActionDataImpulse(const Model& model, const std::vector<RigidContact>& contacts,
                    std::shared_ptr<CostData> costs);
  Data pin;                   ///< multibody workspace
  ContactData contact;        ///< impulse workspace: vplus, impulse and their derivatives
  std::shared_ptr<CostData> costs;
  ResidualContext ctx;        ///< pin, contacts and contact (read by impulse residuals)
  ContactStatus status = ContactStatus::Ok;
  VectorX u0;                 ///< empty control
};

class ActionModelImpulse : public ActionModel {
 public:
  /// `costs` must be built with nu = 0. restitution e ∈ [0, 1] (0: plastic impact); damping
  /// regularises the Delassus matrix of a redundant contact set.
  ActionModelImpulse(std::shared_ptr<StateMultibody> state, std::vector<RigidContact> contacts,
                     std::shared_ptr<CostSum> costs, double restitution = 0.0,
                     double damping = 0.0);
  void calc(ActionData& data, RefConstVector x, RefConstVector u) const override;
  void calc(ActionData& data, RefConstVector x) const override;
  void calcDiff(ActionData& data, RefConstVector x, RefConstVector u) const override;
  void calcDiff(ActionData& data, RefConstVector x) const override;
  std::shared_ptr<ActionData> createData() const override;
  std::string name() const override { return "impulse"; }
  const std::vector<RigidContact>& contacts() const { return contacts_; }
  double restitution() const { return restitution_; }
  double damping() const { return damping_; }
  const CostSum& costs() const { return *costs_; }

 private:
  std::shared_ptr<StateMultibody> mstate_;
  std::vector<RigidContact> contacts_;
  std::shared_ptr<CostSum> costs_;
  double restitution_, damping_;
};

}  // namespace mcop::ocp
