#pragma once
/// \file residual.hpp
/// Residual functions r(x, u) of costs, with their Jacobians Rx (nr × ndx) and Ru (nr × nu).
/// Multibody residuals read the kinematics the differential action model computed: `calc` may
/// use data.oMi / v / a (forwardKinematics(q, v, v̇) is up to date) and data.oMf of the frames it
/// lists in framesRead (every frame's, if it does not say), `calcDiff` also data.J (world joint
/// Jacobian) and the derivative fields of `Data`.
#include <memory>
#include <string>
#include <vector>

#include "mcop/multibody/data.hpp"
#include "mcop/ocp/state.hpp"

namespace mcop {
struct ContactData;
struct RigidContact;
}  // namespace mcop

namespace mcop::ocp {

/// What a residual may read besides (x, u): the multibody workspace and, under contact dynamics,
/// the contacts and their solution (forces λ and their derivatives).
struct ResidualContext {
  Data* pin = nullptr;
  const std::vector<RigidContact>* contacts = nullptr;
  const ContactData* contactData = nullptr;
};

struct ResidualData {
  ResidualData(int nr, int ndx, int nu, int nv)
      : r(VectorX::Zero(nr)), Rx(MatrixX::Zero(nr, ndx)), Ru(MatrixX::Zero(nr, nu)),
        J(Matrix6X::Zero(6, nv)) {}
  virtual ~ResidualData() = default;
  VectorX r;   ///< nr
  MatrixX Rx;  ///< nr × ndx
  MatrixX Ru;  ///< nr × nu
  Matrix6X J;  ///< 6 × nv scratch (frame Jacobians)
};

class Residual {
 public:
  Residual(std::shared_ptr<const StateMultibody> state, int nr, int nu)
      : state_(std::move(state)), nr_(nr), nu_(nu) {}
  virtual ~Residual() = default;
  int nr() const { return nr_; }
  int nu() const { return nu_; }
  const StateMultibody& state() const { return *state_; }
  virtual void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                    RefConstVector u) const = 0;
  virtual void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                        RefConstVector u) const = 0;
  virtual std::shared_ptr<ResidualData> createData() const {
    return std::make_shared<ResidualData>(nr_, state_->ndx(), nu_, state_->nv());
  }
  /// Whether the residual depends on u (terminal costs must not). When false, Ru is zero.
  virtual bool usesControl() const { return false; }
  /// Whether it depends on q (when false, the first nv columns of Rx are zero) and on v (when
  /// false, the last nv columns are zero). CostSum skips the zero blocks, as Crocoddyl's
  /// q/v/u-dependence flags do; a unit test checks every residual's claims.
  virtual bool usesConfiguration() const { return true; }
  virtual bool usesVelocity() const { return true; }
  /// k ≥ 0 when the Jacobian of the one variable the residual depends on (Rx for the state
  /// residual, Ru for the control residual) is block-diagonal blockdiag(D, I) with D k × k and
  /// the residual's size equal to that variable's; −1 (the default) for a general Jacobian.
  virtual int identityJacobianAfter() const { return -1; }
  /// The frames whose placement data.oMf calc and calcDiff read, appended to `frames`; true when
  /// the list is complete. The default, false ("not said"), has the action model keep every
  /// frame's placement up to date; a residual that reads none appends nothing and returns true.
  /// Only the frames some cost reads are then updated at each knot (a robot's URDF has two to
  /// three frames per joint); a unit test checks every residual's claim.
  virtual bool framesRead(std::vector<int>& frames) const {
    (void)frames;
    return false;
  }
  virtual std::string name() const = 0;

 protected:
  std::shared_ptr<const StateMultibody> state_;
  int nr_, nu_;
};

/// r = x ⊖ x_ref (ndx): Rx = ∂(x ⊖ x_ref)/∂x.
class ResidualState : public Residual {
 public:
  ResidualState(std::shared_ptr<const StateMultibody> state, const VectorX& xref, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  std::string name() const override { return "state"; }
  bool framesRead(std::vector<int>&) const override { return true; }  // none
  /// Rx = blockdiag(∂(q ⊖ q_ref)/∂q, I): identity beyond the root's dofs (StateMultibody::liePrefix).
  int identityJacobianAfter() const override { return state_->liePrefix(); }
  const VectorX& reference() const { return xref_; }

 private:
  VectorX xref_;
};

/// r = x − x_ref (nq + nv), the coordinates subtracted as if they were a vector — for teaching:
/// it is what x ⊖ x_ref replaces. On a free flyer's quaternion it is blind to the double cover
/// (q and −q are one rotation, 2 apart here) and measures rotations by a chord of the unit sphere.
/// Rx = [∂q/∂δq, 0; 0, I] with ∂q/∂δq the coordinates' derivative along the tangent (q ⊕ δq):
/// 1 for revolute and prismatic joints; for a free flyer [x y z qx qy qz qw], ∂p/∂δ = [R, 0] and
/// ∂(qxyz, qw)/∂ω = ½ [qw I + [qxyz]×; −qxyzᵀ] (q ⊗ (ω/2, 0)). Planar roots and continuous joints
/// are refused (their coordinates are cos/sin pairs; the lesson's subject is the quaternion).
class ResidualStateNaive : public Residual {
 public:
  ResidualStateNaive(std::shared_ptr<const StateMultibody> state, const VectorX& xref, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  std::string name() const override { return "state_naive"; }
  bool framesRead(std::vector<int>&) const override { return true; }  // none
  const VectorX& reference() const { return xref_; }

 private:
  VectorX xref_;
};

/// r = u − u_ref (nu): Ru = I.
class ResidualControl : public Residual {
 public:
  ResidualControl(std::shared_ptr<const StateMultibody> state, const VectorX& uref);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  bool usesControl() const override { return true; }
  bool usesConfiguration() const override { return false; }
  bool usesVelocity() const override { return false; }
  int identityJacobianAfter() const override { return 0; }
  std::string name() const override { return "control"; }
  bool framesRead(std::vector<int>&) const override { return true; }  // none

 private:
  VectorX uref_;
};

/// r = p_f(q) − p_target (3, world): Rx = [J_LWA,lin, 0].
class ResidualFrameTranslation : public Residual {
 public:
  ResidualFrameTranslation(std::shared_ptr<const StateMultibody> state, int frame,
                           const Vector3& target, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  bool usesVelocity() const override { return false; }
  std::string name() const override { return "frame_translation"; }
  bool framesRead(std::vector<int>& frames) const override {
    frames.push_back(frame_);
    return true;
  }
  int frame() const { return frame_; }
  const Vector3& target() const { return target_; }
  /// Moves the target (the augmented Lagrangian of the single formulation shifts it by −y/ρ).
  void setTarget(const Vector3& target) { target_ = target; }

 private:
  int frame_;
  Vector3 target_;
};

}  // namespace mcop::ocp
