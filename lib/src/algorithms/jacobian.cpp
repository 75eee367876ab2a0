#include "mcop/algorithms/jacobian.hpp"

#include "mcop/error.hpp"

namespace mcop {

// Column k of the world Jacobian: Ad(oMi) S_k (Featherstone RBDA §8.1, world coordinates).
void computeJointJacobians(const Model& model, Data& data, RefConstVector q) {
  for (int i = 1; i < model.njoints; ++i) {
    const int p = model.parents[i];
    const JointModel& jm = model.joints[i];
    data.liMi[i] = jm.placed(model.jointPlacements[i], q);
    data.oMi[i] = data.oMi[p] * data.liMi[i];
    jm.worldJacobian(data.oMi[i], data.J);
  }
}

void getFrameJacobian(const Model& model, Data& data, int frame, ReferenceFrame rf,
                      Eigen::Ref<Matrix6X> J) {
  if (J.cols() != model.nv) throw Error("getFrameJacobian: J must have nv columns");
  const Frame& f = model.frames[static_cast<std::size_t>(frame)];
  const SE3 oMf = data.oMi[f.parentJoint] * f.placement;
  data.oMf[frame] = oMf;
  J.setZero();
  for (int j = f.parentJoint; j > 0; j = model.parents[j]) {
    const JointModel& jm = model.joints[j];
    for (int c = jm.idx_v; c < jm.idx_v + jm.nv; ++c) {
      const Vector6 col = data.J.col(c);
      switch (rf) {
        case ReferenceFrame::WORLD: J.col(c) = col; break;
        case ReferenceFrame::LOCAL: J.col(c) = actInvMotion(oMf, col); break;
        case ReferenceFrame::LOCAL_WORLD_ALIGNED:
          // Velocity of the frame origin: v_o + ω × p = v_o − p × ω.
          J.col(c).head<3>() = col.head<3>() - oMf.p.cross(col.tail<3>());
          J.col(c).tail<3>() = col.tail<3>();
          break;
      }
    }
  }
}

void computeFrameJacobian(const Model& model, Data& data, RefConstVector q, int frame,
                          ReferenceFrame rf, Eigen::Ref<Matrix6X> J) {
  computeJointJacobians(model, data, q);
  getFrameJacobian(model, data, frame, rf, J);
}

// d/dt (Ad(oMi) S) = ov_i × (Ad(oMi) S) for S constant in the body frame.
void computeJointJacobiansTimeVariation(const Model& model, Data& data, RefConstVector q,
                                        RefConstVector v) {
  data.ov[0].setZero();
  for (int i = 1; i < model.njoints; ++i) {
    const int p = model.parents[i];
    const JointModel& jm = model.joints[i];
    data.liMi[i] = jm.placed(model.jointPlacements[i], q);
    data.oMi[i] = data.oMi[p] * data.liMi[i];
    data.v[i] = actInvMotion(data.liMi[i], data.v[p]) + jm.velocity(v);
    data.ov[i] = actMotion(data.oMi[i], data.v[i]);
    jm.worldJacobian(data.oMi[i], data.J);
    for (int c = jm.idx_v; c < jm.idx_v + jm.nv; ++c)
      data.dJ.col(c) = crossMotion(data.ov[i], data.J.col(c));
  }
}

}  // namespace mcop
