#pragma once
/// \file residuals_frame.hpp
/// Kinematic residuals of a frame and of the centre of mass, with analytical Jacobians
/// (Rx: nr × ndx, ndx = 2 nv; Ru = 0). They read the multibody workspace of the context:
/// calc needs oMi, oMf (and the body velocities v for ResidualFrameVelocity), calcDiff the world
/// joint Jacobian J (see residual.hpp).
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/ocp/residual.hpp"

namespace mcop::ocp {

/// r = log6(M_ref⁻¹ oMf) (6, [v; ω] of the LOCAL frame), Rx = [Jlog6(r) J_LOCAL, 0]
/// (Crocoddyl ResidualModelFramePlacement).
class ResidualFramePlacement : public Residual {
 public:
  ResidualFramePlacement(std::shared_ptr<const StateMultibody> state, int frame, const SE3& ref,
                         int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  bool usesVelocity() const override { return false; }
  std::string name() const override { return "frame_placement"; }
  bool framesRead(std::vector<int>& frames) const override {
    frames.push_back(frame_);
    return true;
  }
  const SE3& reference() const { return ref_; }

 private:
  int frame_;
  SE3 ref_, refInv_;
};

/// r = log3(R_refᵀ R_f) (3), Rx = [Jlog3(r) J_LOCAL,ang, 0] (Crocoddyl ResidualModelFrameRotation).
class ResidualFrameRotation : public Residual {
 public:
  ResidualFrameRotation(std::shared_ptr<const StateMultibody> state, int frame,
                        const Matrix3& ref, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  bool usesVelocity() const override { return false; }
  std::string name() const override { return "frame_rotation"; }
  bool framesRead(std::vector<int>& frames) const override {
    frames.push_back(frame_);
    return true;
  }

 private:
  int frame_;
  Matrix3 refT_;
};

/// r = v_f(q, v) − v_ref (6, [v; ω]) in `rf` = LOCAL or LOCAL_WORLD_ALIGNED.
/// ∂r/∂v = J_f (in rf); ∂r/∂q from the world-frame rule ∂ov_b/∂q_k = X_k × (ov_b − ov_λ(k))
/// (X_k = column k of the world Jacobian, λ(k) the parent of the joint of dof k), composed with
/// the derivative of Ad(oMf)⁻¹ (−Ad⁻¹ X_k×), which gives ∂v_LOCAL/∂q_k = −Ad(oMf)⁻¹ (X_k × ov_λ);
/// for LOCAL_WORLD_ALIGNED, ∂(R v)/∂q_k = [ω_k]× (R v) + R ∂v/∂q_k on each half.
class ResidualFrameVelocity : public Residual {
 public:
  ResidualFrameVelocity(std::shared_ptr<const StateMultibody> state, int frame,
                        const Vector6& ref, ReferenceFrame rf, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  std::string name() const override { return "frame_velocity"; }
  bool framesRead(std::vector<int>& frames) const override {
    frames.push_back(frame_);
    return true;
  }

 private:
  int frame_;
  Vector6 ref_;
  ReferenceFrame rf_;
};

/// r = c(q) − c_ref (3, world), Rx = [Jcom, 0]. Computed here from oMi and J (the centre of mass
/// of each body moved to the world), so the shared workspace is only read:
///   c = (1/m) Σ_i m_i oMi·c_i,  Jcom_k = (1/m) Σ_{i ⊇ k} m_i (X_k,lin + X_k,ang × oc_i).
class ResidualCoMPosition : public Residual {
 public:
  ResidualCoMPosition(std::shared_ptr<const StateMultibody> state, const Vector3& ref, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  bool usesVelocity() const override { return false; }
  std::string name() const override { return "com_position"; }
  bool framesRead(std::vector<int>&) const override { return true; }  // none

 private:
  Vector3 ref_;
  double mass_ = 0.0;
};

}  // namespace mcop::ocp
