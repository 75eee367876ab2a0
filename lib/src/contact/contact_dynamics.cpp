#include "mcop/contact/contact_dynamics.hpp"

#include "mcop/algorithms/cholesky.hpp"
#include "mcop/algorithms/crba.hpp"
#include "mcop/algorithms/jacobian.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/algorithms/rnea.hpp"
#include "mcop/lie/se3.hpp"
#include "../algorithms/rnea_derivatives_detail.hpp"

namespace mcop {

namespace {

// Rows of the contact Jacobian and, when `drift` is set, the drift γ = J̇v + kd·vel + kp·err, from
// forwardKinematics(q, v, 0) (body velocities / accelerations) and data.J (world Jacobian).
void contactRows(const Model& model, Data& data, const std::vector<RigidContact>& contacts,
                 ContactData& cd, bool drift) {
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const RigidContact& k = contacts[c];
    const int r = cd.rowOffset[c];
    const SE3& oMf = updateFramePlacement(model, data, k.frame);
    if (k.type == ContactType::Flat6D) {
      getFrameJacobian(model, data, k.frame, ReferenceFrame::LOCAL, cd.Jframe);
      cd.Jc.middleRows(r, 6) = cd.Jframe;
      if (drift) {
        Vector6 g = frameAcceleration(model, data, k.frame, ReferenceFrame::LOCAL);
        if (k.kd != 0.0) g += k.kd * frameVelocity(model, data, k.frame, ReferenceFrame::LOCAL);
        if (k.kp != 0.0) g += k.kp * lie::log6(cd.reference(c, k, oMf).inverse() * oMf);
        cd.gamma.segment<6>(r) = g;
      }
      continue;
    }
    getFrameJacobian(model, data, k.frame, ReferenceFrame::LOCAL_WORLD_ALIGNED, cd.Jframe);
    Vector3 g = Vector3::Zero();
    // Classical acceleration of the point at zero v̇: a_lin + ω × v_lin (not the spatial one).
    if (drift) g = frameClassicalAcceleration(model, data, k.frame, ReferenceFrame::LOCAL_WORLD_ALIGNED);
    Vector3 vel = Vector3::Zero(), err = Vector3::Zero();
    if (drift && k.kd != 0.0)
      vel = frameVelocity(model, data, k.frame, ReferenceFrame::LOCAL_WORLD_ALIGNED).head<3>();
    if (k.isLoop()) {
      // A loop closure: the rows of A minus those of B, the drift a_A − a_B.
      const SE3& oMf2 = updateFramePlacement(model, data, k.frame2);
      getFrameJacobian(model, data, k.frame2, ReferenceFrame::LOCAL_WORLD_ALIGNED, cd.Jframe2);
      cd.Jframe.topRows<3>() -= cd.Jframe2.topRows<3>();
      if (drift) {
        g -= frameClassicalAcceleration(model, data, k.frame2, ReferenceFrame::LOCAL_WORLD_ALIGNED);
        if (k.kd != 0.0)
          vel -= frameVelocity(model, data, k.frame2, ReferenceFrame::LOCAL_WORLD_ALIGNED).head<3>();
        if (k.kp != 0.0) {
          const SE3 rel(Matrix3::Identity(), oMf.p - oMf2.p);
          err = rel.p - cd.reference(c, k, rel).p;
        }
      }
    } else if (drift && k.kp != 0.0) {
      err = oMf.p - cd.reference(c, k, oMf).p;
    }
    if (drift) g += k.kd * vel + k.kp * err;
    if (k.type == ContactType::Point3D) {
      cd.Jc.middleRows(r, 3) = cd.Jframe.topRows<3>();
      if (drift) cd.gamma.segment<3>(r) = g;
    } else {
      cd.Jc.row(r) = cd.Jframe.row(0);
      cd.Jc.row(r + 1) = cd.Jframe.row(2);
      if (drift) {
        cd.gamma[r] = g.x();
        cd.gamma[r + 1] = g.z();
      }
    }
  }
}

// M⁻¹Jᵀ, S = J M⁻¹ Jᵀ + μ I and its Cholesky; M must be factorised.
ContactStatus factorDelassus(const Model& model, Data& data, ContactData& cd, double damping) {
  cd.damping = damping;
  if (cd.nc == 0) {  // no rows: nothing to solve (an nv × 0 solve binds a null pointer: UBSan)
    cd.llt.compute(cd.S);
    return ContactStatus::Ok;
  }
  cd.MinvJt = cd.Jc.transpose();
  solveM(model, data, cd.MinvJt);
  cd.S.noalias() = cd.Jc * cd.MinvJt;
  cd.S.diagonal().array() += damping;
  cd.llt.compute(cd.S);
  const double scale = cd.S.diagonal().cwiseAbs().maxCoeff();
  const double pivot = cd.llt.matrixLLT().diagonal().cwiseAbs().minCoeff();
  if (cd.llt.info() != Eigen::Success || !(pivot * pivot > 1e-12 * scale))
    return ContactStatus::RankDeficient;
  return ContactStatus::Ok;
}

// The contact forces (impulses) as body-fixed external forces on the joints' bodies.
void forcesOnBodies(const Data& data, const std::vector<RigidContact>& contacts, ContactData& cd,
                    const VectorX& lambda) {
  for (Vector6& f : cd.fext) f.setZero();
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const RigidContact& k = contacts[c];
    const int r = cd.rowOffset[c];
    if (k.type == ContactType::Flat6D) {
      cd.fext[k.joint] += actForce(k.placement, lambda.segment<6>(r));
      continue;
    }
    const Vector3 f = k.type == ContactType::Point3D ? Vector3(lambda.segment<3>(r))
                                                     : Vector3(lambda[r], 0.0, lambda[r + 1]);
    const Vector3 p = data.oMf[k.frame].p;
    Vector6 F;
    F << f, p.cross(f);
    cd.fext[k.joint] += actInvForce(data.oMi[k.joint], F);
    if (k.isLoop()) {  // the reaction −f on B (the world, joint 0, takes no force)
      const Vector3 p2 = data.oMf[k.frame2].p;
      F << -f, p2.cross(-f);
      if (k.joint2 != 0) cd.fext[k.joint2] += actInvForce(data.oMi[k.joint2], F);
    }
  }
}

// A world-axes point force does not turn with the body when q moves (a body-fixed one would):
// add ∂τ_i/∂q_k += J_i · [ω_k × f; p × (ω_k × f)] for dofs i, k supporting the contact body.
void pointForceCorrection(const Model& model, const Data& data,
                          const std::vector<RigidContact>& contacts, const ContactData& cd,
                          const VectorX& lambda, MatrixX& dtau_dq) {
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const RigidContact& k = contacts[c];
    if (k.type == ContactType::Flat6D) continue;
    const int r = cd.rowOffset[c];
    const Vector3 f = k.type == ContactType::Point3D ? Vector3(lambda.segment<3>(r))
                                                     : Vector3(lambda[r], 0.0, lambda[r + 1]);
    const auto side = [&](int joint, const Vector3& p, const Vector3& fs) {
      if (joint == 0) return;
      const JointModel& jm = model.joints[joint];
      for (int kk = jm.idx_v + jm.nv - 1; kk >= 0; kk = model.parentDof[kk]) {
        const Vector3 wf = data.J.col(kk).tail<3>().cross(fs);
        Vector6 G;
        G << wf, p.cross(wf);
        for (int i = jm.idx_v + jm.nv - 1; i >= 0; i = model.parentDof[i])
          dtau_dq(i, kk) += data.J.col(i).dot(G);
      }
    };
    side(k.joint, data.oMf[k.frame].p, f);
    if (k.isLoop()) side(k.joint2, data.oMf[k.frame2].p, -f);
  }
}

// Derivatives of the constraint residual r = a_c + kd vel + kp err (accel = true, at fixed v̇,
// using data.ov / data.oa_gf from the RNEA derivatives) or of the contact velocity J(q) w
// (accel = false, using data.ov from forwardKinematics(q, w)), all in world coordinates:
// perturbing dof k moves the subtree of its joint rigidly by the twist X = J_k, so
//   ∂ov_b = X × (ov_b − ov_λ),  ∂oa_b = X × (oa_b − oa_λ − ov_λ × w) + ov_λ × (X × w),
//   ∂p = X_lin + X_ang × p,      w = ov_b − ov_λ   (λ the parent of the joint of dof k),
// and ∂ov_b/∂v_k = X, ∂oa_b/∂v_k = ov_jk × X + X × w.
void residualDerivatives(const Model& model, const Data& data,
                         const std::vector<RigidContact>& contacts, ContactData& cd, bool accel) {
  cd.da_dq.setZero();
  if (accel) cd.da_dv.setZero();
  const Vector6& g = model.gravity;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const RigidContact& k = contacts[c];
    const int r = cd.rowOffset[c];
    if (k.type == ContactType::Flat6D) {
      const int b = k.joint;
      const SE3& oMf = data.oMf[k.frame];
      const Vector6& ovb = data.ov[b];
      const Vector6 oab = data.oa_gf[b] + g;
      Matrix6 Jlog = Matrix6::Identity();
      if (k.kp != 0.0 && accel) Jlog = lie::Jlog6(lie::log6(cd.reference(c, k, oMf).inverse() * oMf));
      const JointModel& jm = model.joints[b];
      for (int kk = jm.idx_v + jm.nv - 1; kk >= 0; kk = model.parentDof[kk]) {
        const int jk = model.jointOfDof[static_cast<std::size_t>(kk)];
        const int lam = model.parents[jk];
        const Vector6 X = data.J.col(kk);
        const Vector6 w = ovb - data.ov[lam];
        const Vector6 dov = crossMotion(X, w);
        const Vector6 dvel_q = actInvMotion(oMf, dov - crossMotion(X, ovb));
        if (!accel) {
          cd.da_dq.block<6, 1>(r, kk) = dvel_q;
          continue;
        }
        const Vector6 oal = data.oa_gf[lam] + g;
        const Vector6 doa = crossMotion(X, oab - oal - crossMotion(data.ov[lam], w)) +
                            crossMotion(data.ov[lam], crossMotion(X, w));
        const Vector6 doa_v = crossMotion(data.ov[jk], X) + crossMotion(X, w);
        const Vector6 Xl = actInvMotion(oMf, X);
        Vector6 colq = actInvMotion(oMf, doa - crossMotion(X, oab)) + k.kd * dvel_q;
        if (k.kp != 0.0) colq += k.kp * (Jlog * Xl);
        cd.da_dq.block<6, 1>(r, kk) = colq;
        cd.da_dv.block<6, 1>(r, kk) = actInvMotion(oMf, doa_v) + k.kd * Xl;
      }
      continue;
    }
    // A point (or, for a loop closure, each of its two points with sign ±1): the derivative of
    // its classical acceleration (+ kd velocity + kp position) summed into rows r.. of da_dq/dv.
    const auto side = [&](int b, const Vector3& p, double sign) {
      if (b == 0) return;  // a point of the world does not move
      const Vector6& ovb = data.ov[b];
      const Vector6 oab = data.oa_gf[b] + g;
      const Vector3 om = ovb.tail<3>();
      const Vector3 pdot = ovb.head<3>() + om.cross(p);
      const JointModel& jm = model.joints[b];
      for (int kk = jm.idx_v + jm.nv - 1; kk >= 0; kk = model.parentDof[kk]) {
        const int jk = model.jointOfDof[static_cast<std::size_t>(kk)];
        const int lam = model.parents[jk];
        const Vector6 X = data.J.col(kk);
        const Vector6 w = ovb - data.ov[lam];
        const Vector6 dov = crossMotion(X, w);
        const Vector3 dp = X.head<3>() + X.tail<3>().cross(p);
        const Vector3 dvel_q = dov.head<3>() + dov.tail<3>().cross(p) + om.cross(dp);
        Vector3 aq, av = Vector3::Zero();
        if (!accel) {
          aq = dvel_q;
        } else {
          const Vector6 oal = data.oa_gf[lam] + g;
          const Vector6 doa = crossMotion(X, oab - oal - crossMotion(data.ov[lam], w)) +
                              crossMotion(data.ov[lam], crossMotion(X, w));
          const Vector6 doa_v = crossMotion(data.ov[jk], X) + crossMotion(X, w);
          // a_c = oa_lin + oa_ang × p + ω × ṗ,  ṗ = ov_lin + ω × p.
          aq = doa.head<3>() + doa.tail<3>().cross(p) + oab.tail<3>().cross(dp) +
               dov.tail<3>().cross(pdot) + om.cross(dvel_q) + k.kd * dvel_q + k.kp * dp;
          const Vector3 dpdot_v = X.head<3>() + X.tail<3>().cross(p);
          av = doa_v.head<3>() + doa_v.tail<3>().cross(p) + X.tail<3>().cross(pdot) +
               om.cross(dpdot_v) + k.kd * dpdot_v;
        }
        aq *= sign;
        av *= sign;
        if (k.type == ContactType::Point3D) {
          cd.da_dq.block<3, 1>(r, kk) += aq;
          if (accel) cd.da_dv.block<3, 1>(r, kk) += av;
        } else {
          cd.da_dq(r, kk) += aq[0];
          cd.da_dq(r + 1, kk) += aq[2];
          if (accel) {
            cd.da_dv(r, kk) += av[0];
            cd.da_dv(r + 1, kk) += av[2];
          }
        }
      }
    };
    side(k.joint, data.oMf[k.frame].p, 1.0);
    if (k.isLoop()) side(k.joint2, data.oMf[k.frame2].p, -1.0);
  }
}

// Given ∂τ_c (in `dtau`, nv × nv) and ∂r (in `dr`, nc × nv): ∂λ = S⁻¹ (J M⁻¹ ∂τ_c − ∂r),
// ∂v̇ = −M⁻¹ ∂τ_c + M⁻¹ Jᵀ ∂λ.
// data.Minv must hold M⁻¹ (inverseM).
void kktDerivative(const Data& data, ContactData& cd, const MatrixX& dtau, const MatrixX& dr,
                   MatrixX& dx, MatrixX& dlam) {
  cd.Y.noalias() = data.Minv * dtau;
  dlam.noalias() = cd.Jc * cd.Y;
  dlam -= dr;
  cd.llt.solveInPlace(dlam);
  dx.noalias() = cd.MinvJt * dlam;
  dx -= cd.Y;
}

}  // namespace

ContactStatus contactDynamics(const Model& model, Data& data,
                              const std::vector<RigidContact>& contacts, ContactData& cd,
                              RefConstVector q, RefConstVector v, RefConstVector tau,
                              double damping) {
  crba(model, data, q);
  nonLinearEffects(model, data, q, v);
  factorizeM(model, data);
  cd.ddq_free = tau - data.nle;
  solveM(model, data, cd.ddq_free);
  forwardKinematics(model, data, q, v, cd.zero_nv);
  contactRows(model, data, contacts, cd, true);
  const ContactStatus st = factorDelassus(model, data, cd, damping);
  if (st != ContactStatus::Ok) {
    cd.lambda.setZero();
    cd.ddq = cd.ddq_free;
    return st;
  }
  // λ = −S⁻¹ (γ + J v̇_free),  v̇ = v̇_free + M⁻¹ Jᵀ λ.
  cd.lambda.noalias() = cd.Jc * cd.ddq_free;
  cd.lambda += cd.gamma;
  cd.llt.solveInPlace(cd.lambda);
  cd.lambda = -cd.lambda;
  cd.ddq = cd.ddq_free;
  cd.ddq.noalias() += cd.MinvJt * cd.lambda;
  return ContactStatus::Ok;
}

void contactDynamicsDerivatives(const Model& model, Data& data,
                                const std::vector<RigidContact>& contacts, ContactData& cd,
                                RefConstVector q, RefConstVector v, RefConstVector) {
  forcesOnBodies(data, contacts, cd, cd.lambda);
  // ∂τ/∂q, ∂τ/∂v at (q, v, v̇, λ); M itself is already there (crba in contactDynamics).
  detail::rneaDerivatives(model, data, q, v, cd.ddq, &cd.fext, true, false);
  pointForceCorrection(model, data, contacts, cd, cd.lambda, data.dtau_dq);
  residualDerivatives(model, data, contacts, cd, true);
  inverseM(model, data, data.Minv);  // M is factorised (contactDynamics), unchanged in q
  kktDerivative(data, cd, data.dtau_dq, cd.da_dq, cd.ddq_dq, cd.dlambda_dq);
  kktDerivative(data, cd, data.dtau_dv, cd.da_dv, cd.ddq_dv, cd.dlambda_dv);
  // τ enters as ∂τ_c/∂τ = −I: ∂λ/∂τ = −S⁻¹ J M⁻¹, ∂v̇/∂τ = M⁻¹ + M⁻¹ Jᵀ ∂λ/∂τ.
  cd.dlambda_dtau = -cd.MinvJt.transpose();
  cd.llt.solveInPlace(cd.dlambda_dtau);
  cd.ddq_dtau = data.Minv;
  cd.ddq_dtau.noalias() += cd.MinvJt * cd.dlambda_dtau;
}

void forcedDynamics(const Model& model, Data& data, const std::vector<RigidContact>& contacts,
                    ContactData& cd, RefConstVector q, RefConstVector v, RefConstVector tau,
                    RefConstVector lambda) {
  crba(model, data, q);
  nonLinearEffects(model, data, q, v);
  factorizeM(model, data);
  forwardKinematics(model, data, q, v, cd.zero_nv);
  contactRows(model, data, contacts, cd, false);
  cd.lambda = lambda;
  cd.MinvJt = cd.Jc.transpose();
  solveM(model, data, cd.MinvJt);
  // v̇ = M⁻¹ (τ − h) + M⁻¹ J_cᵀ λ.
  cd.ddq_free = tau - data.nle;
  solveM(model, data, cd.ddq_free);
  cd.ddq = cd.ddq_free;
  cd.ddq.noalias() += cd.MinvJt * cd.lambda;
}

void forcedDynamicsDerivatives(const Model& model, Data& data,
                               const std::vector<RigidContact>& contacts, ContactData& cd,
                               RefConstVector q, RefConstVector v) {
  forcesOnBodies(data, contacts, cd, cd.lambda);
  detail::rneaDerivatives(model, data, q, v, cd.ddq, &cd.fext, true, false);
  pointForceCorrection(model, data, contacts, cd, cd.lambda, data.dtau_dq);
  inverseM(model, data, data.Minv);  // M is factorised (forcedDynamics), unchanged in q
  cd.ddq_dq.noalias() = -data.Minv * data.dtau_dq;
  cd.ddq_dv.noalias() = -data.Minv * data.dtau_dv;
  cd.ddq_dtau = data.Minv;
  cd.dlambda_dq.setZero();
  cd.dlambda_dv.setZero();
  cd.dlambda_dtau.setZero();
}

ContactStatus impulseDynamics(const Model& model, Data& data,
                              const std::vector<RigidContact>& contacts, ContactData& cd,
                              RefConstVector q, RefConstVector vminus, double restitution,
                              double damping) {
  crba(model, data, q);
  factorizeM(model, data);
  contactRows(model, data, contacts, cd, false);  // placements and data.J from crba
  const ContactStatus st = factorDelassus(model, data, cd, damping);
  if (st != ContactStatus::Ok) {
    cd.impulse.setZero();
    cd.vplus = vminus;
    return st;
  }
  // Λ = −(1 + e) S⁻¹ J v⁻,  v⁺ = v⁻ + M⁻¹ Jᵀ Λ.
  cd.impulse.noalias() = cd.Jc * vminus;
  cd.llt.solveInPlace(cd.impulse);
  cd.impulse *= -(1.0 + restitution);
  cd.vplus = vminus;
  cd.vplus.noalias() += cd.MinvJt * cd.impulse;
  return ContactStatus::Ok;
}

void impulseDynamicsDerivatives(const Model& model, Data& data,
                                const std::vector<RigidContact>& contacts, ContactData& cd,
                                RefConstVector q, RefConstVector vminus, double restitution) {
  // ∂/∂v⁻: ∂Λ = −(1 + e) S⁻¹ J, ∂v⁺ = I + M⁻¹ Jᵀ ∂Λ.
  cd.dimpulse_dvminus = cd.Jc;
  cd.llt.solveInPlace(cd.dimpulse_dvminus);
  cd.dimpulse_dvminus *= -(1.0 + restitution);
  cd.dvplus_dvminus.setIdentity();
  cd.dvplus_dvminus.noalias() += cd.MinvJt * cd.dimpulse_dvminus;
  // ∂/∂q of the residuals M(q)(v⁺ − v⁻) − J(q)ᵀΛ and J(q)(v⁺ + e v⁻) at fixed v⁺, v⁻, Λ.
  cd.tmp_nv = cd.vplus - vminus;
  forcesOnBodies(data, contacts, cd, cd.impulse);
  computeRNEADerivatives(model, data, q, cd.zero_nv, cd.tmp_nv, cd.fext, false);
  pointForceCorrection(model, data, contacts, cd, cd.impulse, data.dtau_dq);
  cd.tmp_nv = cd.vplus + restitution * vminus;
  forwardKinematics(model, data, q, cd.tmp_nv);
  residualDerivatives(model, data, contacts, cd, false);
  inverseM(model, data, data.Minv);  // M factorised by impulseDynamics at this q
  kktDerivative(data, cd, data.dtau_dq, cd.da_dq, cd.dvplus_dq, cd.dimpulse_dq);
}

}  // namespace mcop
