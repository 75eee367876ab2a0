#include "mcop/algorithms/centroidal.hpp"

#include "mcop/algorithms/kinematics.hpp"
#include "mcop/spatial/skew.hpp"

namespace mcop {

CentroidalTerms::CentroidalTerms(const Model& model)
    : Ycrb(static_cast<std::size_t>(model.njoints), Matrix6::Zero()),
      H(static_cast<std::size_t>(model.njoints), Vector6::Zero()),
      Ag(Matrix6X::Zero(6, model.nv)),
      dhg_dq(Matrix6X::Zero(6, model.nv)) {}

void centroidalMomentum(const Model& model, const Data& data, CentroidalTerms& t) {
  const int nj = model.njoints;
  t.mass = 0.0;
  Vector3 mc = Vector3::Zero();
  for (int i = 1; i < nj; ++i) {
    const Inertia oI = model.inertias[i].transformed(data.oMi[i]);
    t.Ycrb[i] = oI.matrix();
    // the body's momentum I v in its frame, moved to the world (data.v: every dynamics algorithm
    // fills the body velocities; ov only forwardKinematics)
    t.H[i] = actForce(data.oMi[i], model.inertias[i].apply(data.v[i]));
    t.mass += oI.mass;
    mc += oI.mass * oI.lever;
  }
  // subtree sums (a joint's parent comes before it)
  t.hO.setZero();
  for (int i = nj - 1; i > 0; --i) {
    const int p = model.parents[i];
    if (p > 0) {
      t.Ycrb[p] += t.Ycrb[i];
      t.H[p] += t.H[i];
    } else {
      t.hO += t.H[i];
    }
  }
  t.com = t.mass > 0.0 ? Vector3(mc / t.mass) : Vector3::Zero();
  t.hg.head<3>() = t.hO.head<3>();
  t.hg.tail<3>() = t.hO.tail<3>() - t.com.cross(t.hO.head<3>());
}

void centroidalMomentumDerivatives(const Model& model, const Data& data, CentroidalTerms& t) {
  centroidalMomentum(model, data, t);
  const int nj = model.njoints;
  // columns about the world origin first: Ag ← ∂h_O/∂v, dhg_dq ← ∂h_O/∂q
  for (int j = 1; j < nj; ++j) {
    const JointModel& jm = model.joints[j];
    const int p = model.parents[j];
    const Vector6 ovParent = p > 0 ? actMotion(data.oMi[p], data.v[p]) : Vector6::Zero();
    for (int k = jm.idx_v; k < jm.idx_v + jm.nv; ++k) {
      const Vector6 Jk = data.J.col(k);
      t.Ag.col(k).noalias() = t.Ycrb[j] * Jk;
      t.dhg_dq.col(k) = crossForce(Jk, t.H[j]);
      t.dhg_dq.col(k).noalias() -= t.Ycrb[j] * crossMotion(Jk, ovParent);
    }
  }
  // to the centre of mass: L_G = L_O − G × p, ∂G/∂q = (∂p/∂v) / m (the CoM Jacobian)
  const Vector3 p = t.hO.head<3>();
  const Matrix3 Gx = skew(t.com);
  const Matrix3 Px = skew(p);
  const double invM = t.mass > 0.0 ? 1.0 / t.mass : 0.0;
  for (int k = 0; k < model.nv; ++k) {
    const Vector3 dp_dv = t.Ag.col(k).head<3>();
    const Vector3 dp_dq = t.dhg_dq.col(k).head<3>();
    t.Ag.col(k).tail<3>() -= Gx * dp_dv;
    t.dhg_dq.col(k).tail<3>() += Px * (invM * dp_dv) - Gx * dp_dq;
  }
}

const Vector6& computeCentroidalMomentum(const Model& model, Data& data, CentroidalTerms& t,
                                         RefConstVector q, RefConstVector v) {
  forwardKinematics(model, data, q, v);
  centroidalMomentum(model, data, t);
  return t.hg;
}

void computeCentroidalMomentumDerivatives(const Model& model, Data& data, CentroidalTerms& t,
                                          RefConstVector q, RefConstVector v) {
  forwardKinematics(model, data, q, v);
  for (int i = 1; i < model.njoints; ++i) model.joints[i].worldJacobian(data.oMi[i], data.J);
  centroidalMomentumDerivatives(model, data, t);
}

}  // namespace mcop
