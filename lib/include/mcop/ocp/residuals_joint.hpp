#pragma once
/// \file residuals_joint.hpp
/// Joint-space residuals meant for bounds (ActivationQuadraticBarrier): joint positions for the
/// joint limits, joint torques for the torque limits (Crocoddyl ResidualModelState restricted to
/// q, ResidualModelJointEffort).
#include "mcop/ocp/residual.hpp"

namespace mcop::ocp {

/// r = q ⊖ q_ref (nv; q_ref the neutral configuration by default, so r = q for revolute and
/// prismatic joints), Rx = [∂(q ⊖ q_ref)/∂q, 0] (dDifference, second argument).
class ResidualJointPosition : public Residual {
 public:
  ResidualJointPosition(std::shared_ptr<const StateMultibody> state, int nu);
  ResidualJointPosition(std::shared_ptr<const StateMultibody> state, const VectorX& qref, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  bool usesVelocity() const override { return false; }
  std::string name() const override { return "joint_position"; }
  bool framesRead(std::vector<int>&) const override { return true; }  // none

 private:
  VectorX qref_;
};

/// r = u (nu): the actuated joint torques τ_a = u of τ = S u. Ru = I, Rx = 0.
class ResidualJointTorque : public Residual {
 public:
  ResidualJointTorque(std::shared_ptr<const StateMultibody> state, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  bool usesControl() const override { return true; }
  bool usesConfiguration() const override { return false; }
  bool usesVelocity() const override { return false; }
  int identityJacobianAfter() const override { return 0; }
  std::string name() const override { return "joint_torque"; }
  bool framesRead(std::vector<int>&) const override { return true; }  // none
};

}  // namespace mcop::ocp
