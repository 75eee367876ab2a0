#pragma once
/// \file residuals_contact.hpp
/// Residuals of one contact's force (or impulse) λ_c, all of the affine form r = A λ_c − b:
/// the force itself, the linearised friction cone and the centre-of-pressure region (friction.hpp).
/// They read ctx.contactData (filled by DiffActionContactFwd, or by ActionModelImpulse for the
/// impulse quantity) and the contact list ctx.contacts. Derivatives:
///   Rx = A [∂λ_c/∂q, ∂λ_c/∂v]  (nr × 2nv, rows of ContactData::dlambda_dq / dlambda_dv),
///   Ru = A ∂λ_c/∂τ S            (nr × nu, the columns of dlambda_dtau of the actuated dofs),
/// or for impulses Rx = A [∂Λ_c/∂q, ∂Λ_c/∂v⁻] and Ru = 0.
#include <vector>

#include "mcop/contact/friction.hpp"
#include "mcop/ocp/residual.hpp"

namespace mcop::ocp {

/// Which contact quantity a contact residual reads.
enum class ContactQuantity {
  Force,   ///< ContactData::lambda (contact dynamics; N, N·m)
  Impulse,  ///< ContactData::impulse (impulse dynamics; N·s)
  /// The force as a decision variable (DiffActionForcesFwd, the single formulation): the control
  /// is u = [u_τ; λ] and λ_c is its entries nu − nc + row … (Rx = 0, Ru = A on those columns).
  Decision
};

/// Workspace of a contact residual: λ_c (dim) and its derivatives.
struct ResidualContactData : ResidualData {
  ResidualContactData(int nr, int ndx, int nu, int nv, int dim)
      : ResidualData(nr, ndx, nu, nv), lam(VectorX::Zero(dim)), dlam_dx(MatrixX::Zero(dim, ndx)),
        dlam_du(MatrixX::Zero(dim, nu)) {}
  VectorX lam;      ///< dim: λ_c
  MatrixX dlam_dx;  ///< dim × ndx
  MatrixX dlam_du;  ///< dim × nu
};

/// r = A λ_c − b for contact `index` of `contacts` (the same list the dynamics uses).
/// `actuatedDofs` (size nu) are the velocity indices driven by the controls (Actuation::dofs()).
class ResidualContactLinear : public Residual {
 public:
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  std::shared_ptr<ResidualData> createData() const override;
  bool usesControl() const override { return quantity_ != ContactQuantity::Impulse && nu_ > 0; }
  bool usesConfiguration() const override { return quantity_ != ContactQuantity::Decision; }
  bool usesVelocity() const override { return quantity_ != ContactQuantity::Decision; }
  /// λ and its derivatives come from the contact data (the contact solve places its own frames).
  bool framesRead(std::vector<int>&) const override { return true; }  // none
  int contactIndex() const { return index_; }
  const MatrixX& A() const { return A_; }

 protected:
  ResidualContactLinear(std::shared_ptr<const StateMultibody> state,
                        const std::vector<RigidContact>& contacts, int index,
                        std::vector<int> actuatedDofs, ContactQuantity quantity, MatrixX A,
                        VectorX b);
  int index_, dim_;
  std::vector<int> dofs_;
  ContactQuantity quantity_;
  MatrixX A_;  ///< nr × dim
  VectorX b_;  ///< nr

 private:
  void fetch(ResidualContactData& d, const ResidualContext& ctx, RefConstVector u,
             bool derivatives) const;
};

/// r = λ_c − λ_ref (dim: 2 planar, 3 point, 6 flat), Crocoddyl ResidualModelContactForce.
class ResidualContactForce : public ResidualContactLinear {
 public:
  ResidualContactForce(std::shared_ptr<const StateMultibody> state,
                       const std::vector<RigidContact>& contacts, int index,
                       const VectorX& reference, std::vector<int> actuatedDofs,
                       ContactQuantity quantity = ContactQuantity::Force);
  std::string name() const override { return "contact_force"; }
};

/// r = A f ≤ 0: the linearised friction cone (friction.hpp) of the contact force — FrictionCone
/// (nf + 1 rows) for a Point3D force (world axes, normal R e_z) or the force part of a Flat6D
/// wrench (contact frame, normal e_z); FrictionCone2D (3 rows) for a Planar contact.
/// Use with ActivationQuadraticBarrier(−∞, 0). Crocoddyl ResidualModelContactFrictionCone. With
/// ContactQuantity::Impulse it reads the impulse of an impulse knot (a touch-down's Λ).
class ResidualContactFrictionCone : public ResidualContactLinear {
 public:
  ResidualContactFrictionCone(std::shared_ptr<const StateMultibody> state,
                              const std::vector<RigidContact>& contacts, int index, double mu,
                              std::vector<int> actuatedDofs, int nf = 4,
                              const Matrix3& R = Matrix3::Identity(), bool inner = true,
                              ContactQuantity quantity = ContactQuantity::Force);
  std::string name() const override { return "contact_friction_cone"; }
};

/// r = A w ≤ 0 (4 rows) for the wrench w of a Flat6D contact: centre of pressure inside the
/// lx × ly half-length rectangle (CenterOfPressureRegion). Crocoddyl ResidualModelContactCoPPosition.
class ResidualContactCoP : public ResidualContactLinear {
 public:
  ResidualContactCoP(std::shared_ptr<const StateMultibody> state,
                     const std::vector<RigidContact>& contacts, int index, double lx, double ly,
                     std::vector<int> actuatedDofs,
                     ContactQuantity quantity = ContactQuantity::Force);
  std::string name() const override { return "contact_cop"; }
};

/// r = A w ≤ 0 (nf + 13 rows) for the wrench w of a Flat6D contact: the whole contact wrench cone
/// of a rectangular sole (WrenchCone: friction, centre of pressure, yaw torque). Crocoddyl
/// ResidualModelContactWrenchCone. Use with ActivationQuadraticBarrier(−∞, 0).
class ResidualContactWrenchCone : public ResidualContactLinear {
 public:
  ResidualContactWrenchCone(std::shared_ptr<const StateMultibody> state,
                            const std::vector<RigidContact>& contacts, int index, double mu, double lx,
                            double ly, std::vector<int> actuatedDofs, int nf = 4,
                            ContactQuantity quantity = ContactQuantity::Force);
  std::string name() const override { return "contact_wrench_cone"; }
};

}  // namespace mcop::ocp
