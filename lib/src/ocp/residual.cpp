#include "mcop/ocp/residual.hpp"

#include "mcop/algorithms/jacobian.hpp"
#include "mcop/error.hpp"
#include "mcop/spatial/skew.hpp"

namespace mcop::ocp {

ResidualState::ResidualState(std::shared_ptr<const StateMultibody> state, const VectorX& xref,
                             int nu)
    : Residual(state, state->ndx(), nu), xref_(xref) {
  if (xref_.size() != state->nx())
    throw Error("state residual: the reference has " + std::to_string(xref_.size()) +
                " entries, nx = " + std::to_string(state->nx()));
}

void ResidualState::calc(ResidualData& d, const ResidualContext&, RefConstVector x,
                         RefConstVector) const {
  state_->diff(xref_, x, d.r);
}

void ResidualState::calcDiff(ResidualData& d, const ResidualContext&, RefConstVector x,
                             RefConstVector) const {
  state_->Jdiff(xref_, x, d.Rx, Jac::Second);
}

ResidualStateNaive::ResidualStateNaive(std::shared_ptr<const StateMultibody> state, const VectorX& xref,
                                       int nu)
    : Residual(state, state->nx(), nu), xref_(xref) {
  if (xref_.size() != state->nx())
    throw Error("state residual: the reference has " + std::to_string(xref_.size()) +
                " entries, nx = " + std::to_string(state->nx()));
  const Model& m = state->model();
  for (int i = 1; i < m.njoints; ++i) {
    const JointType t = m.joints[i].type;
    if (t == JointType::Planar || t == JointType::RevoluteUnbounded)
      throw Error(std::string("naive state difference: joint '") + m.names[i] + "' is " + jointTypeName(t) +
                  " (only free-flyer, revolute and prismatic coordinates are subtracted naively)");
  }
}

void ResidualStateNaive::calc(ResidualData& d, const ResidualContext&, RefConstVector x,
                              RefConstVector) const {
  d.r = x - xref_;
}

void ResidualStateNaive::calcDiff(ResidualData& d, const ResidualContext&, RefConstVector x,
                                  RefConstVector) const {
  const Model& m = state_->model();
  const int nv = m.nv;
  d.Rx.setZero();
  d.Rx.bottomRightCorner(nv, nv).setIdentity();
  for (int i = 1; i < m.njoints; ++i) {
    const JointModel& jm = m.joints[i];
    if (jm.type != JointType::FreeFlyer) {
      d.Rx(jm.idx_q, jm.idx_v) = 1.0;
      continue;
    }
    const Eigen::Quaterniond quat(x[jm.idx_q + 6], x[jm.idx_q + 3], x[jm.idx_q + 4], x[jm.idx_q + 5]);
    const Matrix3 R = quat.normalized().toRotationMatrix();
    d.Rx.block<3, 3>(jm.idx_q, jm.idx_v) = R;
    const Vector3 u(quat.x(), quat.y(), quat.z());
    d.Rx.block<3, 3>(jm.idx_q + 3, jm.idx_v + 3) = 0.5 * (quat.w() * Matrix3::Identity() + skew(u));
    d.Rx.block<1, 3>(jm.idx_q + 6, jm.idx_v + 3) = -0.5 * u.transpose();
  }
}

ResidualControl::ResidualControl(std::shared_ptr<const StateMultibody> state, const VectorX& uref)
    : Residual(state, static_cast<int>(uref.size()), static_cast<int>(uref.size())), uref_(uref) {}

void ResidualControl::calc(ResidualData& d, const ResidualContext&, RefConstVector,
                           RefConstVector u) const {
  d.r = u - uref_;
}

void ResidualControl::calcDiff(ResidualData& d, const ResidualContext&, RefConstVector,
                               RefConstVector) const {
  d.Ru.setIdentity();
}

ResidualFrameTranslation::ResidualFrameTranslation(std::shared_ptr<const StateMultibody> state,
                                                   int frame, const Vector3& target, int nu)
    : Residual(state, 3, nu), frame_(frame), target_(target) {
  if (frame < 0 || frame >= static_cast<int>(state->model().frames.size()))
    throw Error("frame translation residual: invalid frame index");
}

void ResidualFrameTranslation::calc(ResidualData& d, const ResidualContext& ctx, RefConstVector,
                                    RefConstVector) const {
  d.r = ctx.pin->oMf[frame_].p - target_;
}

// ∂p/∂q = linear rows of the LOCAL_WORLD_ALIGNED frame Jacobian; p does not depend on v.
void ResidualFrameTranslation::calcDiff(ResidualData& d, const ResidualContext& ctx,
                                        RefConstVector, RefConstVector) const {
  getFrameJacobian(state_->model(), *ctx.pin, frame_, ReferenceFrame::LOCAL_WORLD_ALIGNED, d.J);
  d.Rx.leftCols(state_->nv()) = d.J.topRows<3>();
}

}  // namespace mcop::ocp
