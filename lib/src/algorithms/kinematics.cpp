#include "mcop/algorithms/kinematics.hpp"

namespace mcop {

// Placements: liMi = jointPlacement · XJ(q), oMi = oMλ · liMi.
void forwardKinematics(const Model& model, Data& data, RefConstVector q) {
  for (int i = 1; i < model.njoints; ++i) {
    const int p = model.parents[i];
    data.liMi[i] = model.joints[i].placed(model.jointPlacements[i], q);
    data.oMi[i] = data.oMi[p] * data.liMi[i];
  }
}

// Velocities, body frame: v_i = Ad(liMi)⁻¹ v_λ + S q̇_i (Featherstone RBDA eq. 5.7).
void forwardKinematics(const Model& model, Data& data, RefConstVector q, RefConstVector v) {
  data.v[0].setZero();
  data.ov[0].setZero();
  for (int i = 1; i < model.njoints; ++i) {
    const int p = model.parents[i];
    data.liMi[i] = model.joints[i].placed(model.jointPlacements[i], q);
    data.oMi[i] = data.oMi[p] * data.liMi[i];
    data.v[i] = actInvMotion(data.liMi[i], data.v[p]) + model.joints[i].velocity(v);
    data.ov[i] = actMotion(data.oMi[i], data.v[i]);
  }
}

// Accelerations, body frame: a_i = Ad(liMi)⁻¹ a_λ + S q̈_i + v_i × S q̇_i (S constant).
void forwardKinematics(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                       RefConstVector a) {
  data.v[0].setZero();
  data.ov[0].setZero();
  data.a[0].setZero();
  data.oa[0].setZero();
  for (int i = 1; i < model.njoints; ++i) {
    const int p = model.parents[i];
    const JointModel& jm = model.joints[i];
    data.liMi[i] = jm.placed(model.jointPlacements[i], q);
    data.oMi[i] = data.oMi[p] * data.liMi[i];
    const Vector6 vJ = jm.velocity(v);
    data.v[i] = actInvMotion(data.liMi[i], data.v[p]) + vJ;
    data.ov[i] = actMotion(data.oMi[i], data.v[i]);
    data.a[i] = actInvMotion(data.liMi[i], data.a[p]) + jm.velocity(a) + crossMotion(data.v[i], vJ);
    data.oa[i] = actMotion(data.oMi[i], data.a[i]);
  }
}

const SE3& updateFramePlacement(const Model& model, Data& data, int frame) {
  const Frame& f = model.frames[static_cast<std::size_t>(frame)];
  data.oMf[frame] = data.oMi[f.parentJoint] * f.placement;
  return data.oMf[frame];
}

void updateFramePlacements(const Model& model, Data& data, const std::vector<int>& frames) {
  for (const int f : frames) updateFramePlacement(model, data, f);
}

void updateFramePlacements(const Model& model, Data& data) {
  for (std::size_t k = 0; k < model.frames.size(); ++k)
    updateFramePlacement(model, data, static_cast<int>(k));
}

namespace {
// A body-frame motion of joint i, re-expressed for frame `frame` in reference `rf`.
Vector6 expressFrameMotion(const Model& model, const Data& data, int frame, const Vector6& m_i,
                           ReferenceFrame rf) {
  const Frame& f = model.frames[static_cast<std::size_t>(frame)];
  switch (rf) {
    case ReferenceFrame::LOCAL: return actInvMotion(f.placement, m_i);
    case ReferenceFrame::WORLD: return actMotion(data.oMi[f.parentJoint], m_i);
    case ReferenceFrame::LOCAL_WORLD_ALIGNED: {
      const Vector6 local = actInvMotion(f.placement, m_i);
      const Matrix3& R = data.oMf[frame].R;
      Vector6 out;
      out.head<3>() = R * local.head<3>();
      out.tail<3>() = R * local.tail<3>();
      return out;
    }
  }
  return Vector6::Zero();
}
}  // namespace

Vector6 frameVelocity(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  const int i = model.frames[static_cast<std::size_t>(frame)].parentJoint;
  return expressFrameMotion(model, data, frame, data.v[i], rf);
}

Vector6 frameAcceleration(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  const int i = model.frames[static_cast<std::size_t>(frame)].parentJoint;
  return expressFrameMotion(model, data, frame, data.a[i], rf);
}

Vector3 frameClassicalAcceleration(const Model& model, const Data& data, int frame,
                                   ReferenceFrame rf) {
  const Vector6 vf = frameVelocity(model, data, frame, ReferenceFrame::LOCAL);
  const Vector6 af = frameAcceleration(model, data, frame, ReferenceFrame::LOCAL);
  const Vector3 acc = af.head<3>() + vf.tail<3>().cross(vf.head<3>());
  if (rf == ReferenceFrame::LOCAL) return acc;
  return data.oMf[frame].R * acc;
}

}  // namespace mcop
