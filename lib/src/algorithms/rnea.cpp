#include "mcop/algorithms/rnea.hpp"

namespace mcop {

namespace {
// RNEA in body frames (Featherstone RBDA Table 5.1). Gravity enters as a base acceleration −g.
// with_accel=false computes h(q, v) (a = 0); with_velocity=false computes g(q).
template <bool with_velocity, bool with_accel>
void rneaPass(const Model& model, Data& data, RefConstVector q, RefConstVector v_ref,
              RefConstVector a_ref, Eigen::Ref<VectorX> out) {
  data.v[0].setZero();
  data.a_gf[0] = -model.gravity;
  for (int i = 1; i < model.njoints; ++i) {
    const int p = model.parents[i];
    const JointModel& jm = model.joints[i];
    data.liMi[i] = jm.placed(model.jointPlacements[i], q);
    data.oMi[i] = data.oMi[p] * data.liMi[i];
    data.a_gf[i] = actInvMotion(data.liMi[i], data.a_gf[p]);
    if constexpr (with_accel) data.a_gf[i] += jm.velocity(a_ref);
    const Inertia& I = model.inertias[i];
    if constexpr (with_velocity) {
      const Vector6 vJ = jm.velocity(v_ref);
      data.v[i] = actInvMotion(data.liMi[i], data.v[p]) + vJ;
      data.a_gf[i] += crossMotion(data.v[i], vJ);
      data.f[i] = I.apply(data.a_gf[i]) + crossForce(data.v[i], I.apply(data.v[i]));
    } else {
      data.f[i] = I.apply(data.a_gf[i]);
    }
  }
  for (int i = model.njoints - 1; i > 0; --i) {
    const JointModel& jm = model.joints[i];
    if (jm.nv == 1) {
      out[jm.idx_v] = jm.axisMotion().dot(data.f[i]);
    } else {
      const MotionSubspace S = jm.subspace();
      for (int c = 0; c < jm.nv; ++c) out[jm.idx_v + c] = S.col(c).dot(data.f[i]);
    }
    const int p = model.parents[i];
    if (p > 0) data.f[p] += actForce(data.liMi[i], data.f[i]);
  }
}
}  // namespace

const VectorX& rnea(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                    RefConstVector a) {
  rneaPass<true, true>(model, data, q, v, a, data.tau);
  return data.tau;
}

const VectorX& nonLinearEffects(const Model& model, Data& data, RefConstVector q,
                                RefConstVector v) {
  rneaPass<true, false>(model, data, q, v, v, data.nle);
  return data.nle;
}

const VectorX& computeGeneralizedGravity(const Model& model, Data& data, RefConstVector q) {
  rneaPass<false, false>(model, data, q, q, q, data.g);
  return data.g;
}

}  // namespace mcop
