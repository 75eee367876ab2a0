#include "mcop/ocp/residuals_contact.hpp"

#include "mcop/contact/contact_model.hpp"
#include "mcop/error.hpp"

namespace mcop::ocp {

namespace {
int contactRows(const std::vector<RigidContact>& contacts) {
  int n = 0;
  for (const auto& k : contacts) n += k.dim();
  return n;
}
}  // namespace

ResidualContactLinear::ResidualContactLinear(std::shared_ptr<const StateMultibody> state,
                                             const std::vector<RigidContact>& contacts, int index,
                                             std::vector<int> actuatedDofs,
                                             ContactQuantity quantity, MatrixX A, VectorX b)
    : Residual(state, static_cast<int>(A.rows()),
               static_cast<int>(actuatedDofs.size()) +
                   (quantity == ContactQuantity::Decision ? contactRows(contacts) : 0)),
      index_(index), dim_(0), dofs_(std::move(actuatedDofs)),
      quantity_(quantity), A_(std::move(A)), b_(std::move(b)) {
  if (index < 0 || index >= static_cast<int>(contacts.size()))
    throw Error("contact residual: contact index " + std::to_string(index) + " of " +
                std::to_string(contacts.size()) + " contacts");
  dim_ = contacts[static_cast<std::size_t>(index)].dim();
  if (A_.cols() != dim_ || b_.size() != A_.rows())
    throw Error("contact residual: a " + std::to_string(A_.rows()) + " × " +
                std::to_string(A_.cols()) + " map for a contact of dimension " +
                std::to_string(dim_));
  for (int k : dofs_)
    if (k < 0 || k >= state_->nv()) throw Error("contact residual: actuated dof out of range");
}

std::shared_ptr<ResidualData> ResidualContactLinear::createData() const {
  return std::make_shared<ResidualContactData>(nr_, state_->ndx(), nu_, state_->nv(), dim_);
}

// Copy λ_c and (if asked) its derivative rows out of the shared contact workspace.
void ResidualContactLinear::fetch(ResidualContactData& d, const ResidualContext& ctx,
                                  RefConstVector u, bool derivatives) const {
  if (!ctx.contactData || !ctx.contacts ||
      index_ >= static_cast<int>(ctx.contacts->size()) ||
      (*ctx.contacts)[static_cast<std::size_t>(index_)].dim() != dim_)
    throw Error("contact residual '" + name() + "': the action model has no matching contact " +
                std::to_string(index_));
  const ContactData& cd = *ctx.contactData;
  const int row = cd.rowOffset[static_cast<std::size_t>(index_)];
  const int nv = state_->nv();
  if (quantity_ == ContactQuantity::Decision) {  // λ_c is a slice of u = [u_τ; λ]
    const int col = nu_ - cd.nc + row;
    if (cd.nc > nu_ || u.size() != nu_)
      throw Error("contact residual '" + name() + "': the control has no contact forces");
    d.lam = u.segment(col, dim_);
    if (!derivatives) return;
    d.dlam_dx.setZero();
    d.dlam_du.setZero();
    d.dlam_du.middleCols(col, dim_).setIdentity();
    return;
  }
  const bool force = quantity_ == ContactQuantity::Force;
  d.lam = (force ? cd.lambda : cd.impulse).segment(row, dim_);
  if (!derivatives) return;
  d.dlam_dx.leftCols(nv) = (force ? cd.dlambda_dq : cd.dimpulse_dq).middleRows(row, dim_);
  d.dlam_dx.rightCols(nv) = (force ? cd.dlambda_dv : cd.dimpulse_dvminus).middleRows(row, dim_);
  if (!force) {  // an impulse does not depend on the controls
    d.dlam_du.setZero();
    return;
  }
  for (std::size_t i = 0; i < dofs_.size(); ++i)
    d.dlam_du.col(static_cast<Eigen::Index>(i)) = cd.dlambda_dtau.block(row, dofs_[i], dim_, 1);
}

void ResidualContactLinear::calc(ResidualData& data, const ResidualContext& ctx, RefConstVector,
                                 RefConstVector u) const {
  auto& d = static_cast<ResidualContactData&>(data);
  fetch(d, ctx, u, false);
  d.r.noalias() = A_ * d.lam;
  d.r -= b_;
}

// r = A λ − b: Rx = A ∂λ/∂x, Ru = A ∂λ/∂τ S.
void ResidualContactLinear::calcDiff(ResidualData& data, const ResidualContext& ctx,
                                     RefConstVector, RefConstVector u) const {
  auto& d = static_cast<ResidualContactData&>(data);
  fetch(d, ctx, u, true);
  d.Rx.noalias() = A_ * d.dlam_dx;
  d.Ru.noalias() = A_ * d.dlam_du;
}

namespace {
MatrixX frictionMatrix(const std::vector<RigidContact>& contacts, int index, double mu, int nf,
                       const Matrix3& R, bool inner) {
  if (index < 0 || index >= static_cast<int>(contacts.size()))
    throw Error("friction cone residual: invalid contact index");
  const RigidContact& k = contacts[static_cast<std::size_t>(index)];
  if (k.type == ContactType::Planar) return FrictionCone2D(mu).A;
  const FrictionCone cone(mu, nf, R, inner);
  MatrixX A = MatrixX::Zero(cone.nr(), k.dim());
  A.leftCols(3) = cone.A;  // Flat6D: the force part [f; τ] of the wrench
  return A;
}
MatrixX copMatrix(const std::vector<RigidContact>& contacts, int index, double lx, double ly) {
  if (index < 0 || index >= static_cast<int>(contacts.size()) ||
      contacts[static_cast<std::size_t>(index)].type != ContactType::Flat6D)
    throw Error("centre-of-pressure residual: contact " + std::to_string(index) +
                " is not a Flat6D contact");
  return CenterOfPressureRegion(lx, ly).A;
}
MatrixX wrenchConeMatrix(const std::vector<RigidContact>& contacts, int index, double mu, double lx, double ly,
                         int nf) {
  if (index < 0 || index >= static_cast<int>(contacts.size()) ||
      contacts[static_cast<std::size_t>(index)].type != ContactType::Flat6D)
    throw Error("wrench-cone residual: contact " + std::to_string(index) + " is not a Flat6D contact");
  return WrenchCone(mu, lx, ly, nf).A;
}
int dimOf(const std::vector<RigidContact>& contacts, int index) {
  if (index < 0 || index >= static_cast<int>(contacts.size()))
    throw Error("contact force residual: invalid contact index");
  return contacts[static_cast<std::size_t>(index)].dim();
}
}  // namespace

ResidualContactForce::ResidualContactForce(std::shared_ptr<const StateMultibody> state,
                                           const std::vector<RigidContact>& contacts, int index,
                                           const VectorX& reference, std::vector<int> dofs,
                                           ContactQuantity quantity)
    : ResidualContactLinear(std::move(state), contacts, index, std::move(dofs), quantity,
                            MatrixX::Identity(dimOf(contacts, index), dimOf(contacts, index)),
                            reference) {}

ResidualContactFrictionCone::ResidualContactFrictionCone(
    std::shared_ptr<const StateMultibody> state, const std::vector<RigidContact>& contacts,
    int index, double mu, std::vector<int> dofs, int nf, const Matrix3& R, bool inner,
    ContactQuantity quantity)
    : ResidualContactLinear(std::move(state), contacts, index, std::move(dofs), quantity,
                            frictionMatrix(contacts, index, mu, nf, R, inner),
                            VectorX::Zero(frictionMatrix(contacts, index, mu, nf, R, inner).rows())) {}

ResidualContactCoP::ResidualContactCoP(std::shared_ptr<const StateMultibody> state,
                                       const std::vector<RigidContact>& contacts, int index,
                                       double lx, double ly, std::vector<int> dofs,
                                       ContactQuantity quantity)
    : ResidualContactLinear(std::move(state), contacts, index, std::move(dofs),
                            quantity, copMatrix(contacts, index, lx, ly),
                            VectorX::Zero(4)) {}

ResidualContactWrenchCone::ResidualContactWrenchCone(std::shared_ptr<const StateMultibody> state,
                                                     const std::vector<RigidContact>& contacts, int index,
                                                     double mu, double lx, double ly, std::vector<int> dofs,
                                                     int nf, ContactQuantity quantity)
    : ResidualContactLinear(std::move(state), contacts, index, std::move(dofs), quantity,
                            wrenchConeMatrix(contacts, index, mu, lx, ly, nf), VectorX::Zero(nf + 13)) {}

}  // namespace mcop::ocp
