#include "mcop/multibody/joint.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace mcop {

const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Revolute: return "revolute";
    case JointType::RevoluteUnbounded: return "continuous";
    case JointType::Prismatic: return "prismatic";
    case JointType::Planar: return "planar";
    case JointType::FreeFlyer: return "free";
  }
  return "?";
}

JointModel JointModel::make(JointType type, const Vector3& axis) {
  JointModel j;
  j.type = type;
  const double n = axis.norm();
  j.axis = n > 0.0 ? Vector3(axis / n) : Vector3::UnitZ();
  switch (type) {
    case JointType::Revolute:
    case JointType::Prismatic: j.nq = 1; j.nv = 1; break;
    case JointType::RevoluteUnbounded: j.nq = 2; j.nv = 1; break;
    case JointType::Planar: j.nq = 4; j.nv = 3; break;
    case JointType::FreeFlyer: j.nq = 7; j.nv = 6; break;
  }
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(j.axis[k]) - 1.0) < 1e-15 && j.axis.norm() <= 1.0 + 1e-15) {
      j.axisIndex = k;
      j.axisSign = j.axis[k] > 0.0 ? 1.0 : -1.0;
      j.axis = j.axisSign * Vector3::Unit(k);
    }
  }
  return j;
}

namespace {
// Rodrigues' formula with cos/sin given: R = c I + s [a]× + (1 − c) a aᵀ.
Matrix3 axisRotation(const Vector3& a, double c, double s) {
  Matrix3 R = (1.0 - c) * a * a.transpose();
  R.diagonal().array() += c;
  R(0, 1) -= s * a.z(); R(1, 0) += s * a.z();
  R(0, 2) += s * a.y(); R(2, 0) -= s * a.y();
  R(1, 2) -= s * a.x(); R(2, 1) += s * a.x();
  return R;
}
}  // namespace

SE3 JointModel::transform(RefConstVector q) const {
  switch (type) {
    case JointType::Revolute: {
      const double th = q[idx_q];
      return SE3(axisRotation(axis, std::cos(th), std::sin(th)), Vector3::Zero());
    }
    case JointType::RevoluteUnbounded:
      return SE3(axisRotation(axis, q[idx_q], q[idx_q + 1]), Vector3::Zero());
    case JointType::Prismatic: return SE3(Matrix3::Identity(), axis * q[idx_q]);
    case JointType::Planar: {
      // Rotation by θ about +y: x ↦ (c, 0, −s), z ↦ (s, 0, c).
      const double c = q[idx_q + 2], s = q[idx_q + 3];
      Matrix3 R;
      R << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
      return SE3(R, Vector3(q[idx_q], 0.0, q[idx_q + 1]));
    }
    case JointType::FreeFlyer: {
      const Eigen::Quaterniond quat(q[idx_q + 6], q[idx_q + 3], q[idx_q + 4], q[idx_q + 5]);
      return SE3(quat.toRotationMatrix(), q.segment<3>(idx_q));
    }
  }
  return SE3();
}

SE3 JointModel::placed(const SE3& M, RefConstVector q) const {
  const bool rot = type == JointType::Revolute || type == JointType::RevoluteUnbounded;
  if (rot && axisIndex >= 0) {
    double c, s;
    if (type == JointType::Revolute) {
      c = std::cos(q[idx_q]);
      s = std::sin(q[idx_q]);
    } else {
      c = q[idx_q];
      s = q[idx_q + 1];
    }
    s *= axisSign;
    // R · R_k(θ) mixes the two columns orthogonal to axis k:
    // (col_a, col_b) ← (c col_a + s col_b, −s col_a + c col_b), (a, b) cyclic after k.
    const int a = (axisIndex + 1) % 3, b = (axisIndex + 2) % 3;
    SE3 out(M.R, M.p);
    out.R.col(a) = c * M.R.col(a) + s * M.R.col(b);
    out.R.col(b) = c * M.R.col(b) - s * M.R.col(a);
    return out;
  }
  if (type == JointType::Prismatic) return SE3(M.R, M.p + M.R * (axis * q[idx_q]));
  return M * transform(q);
}

MotionSubspace JointModel::subspace() const {
  MotionSubspace S(6, nv);
  S.setZero();
  switch (type) {
    case JointType::Revolute:
    case JointType::RevoluteUnbounded: S.col(0).tail<3>() = axis; break;
    case JointType::Prismatic: S.col(0).head<3>() = axis; break;
    case JointType::Planar: S(0, 0) = 1.0; S(2, 1) = 1.0; S(4, 2) = 1.0; break;
    case JointType::FreeFlyer: S.setIdentity(); break;
  }
  return S;
}

void JointModel::worldJacobianRoot(const SE3& oMi, Matrix6X& J) const {
  if (type == JointType::FreeFlyer) {
    // Ad(oMi) I = [[R, [p]× R], [0, R]].
    J.block<3, 3>(0, idx_v) = oMi.R;
    J.block<3, 3>(0, idx_v + 3).noalias() = skew(oMi.p) * oMi.R;
    J.block<3, 3>(3, idx_v).setZero();
    J.block<3, 3>(3, idx_v + 3) = oMi.R;
    return;
  }
  const MotionSubspace S = subspace();
  for (int c = 0; c < nv; ++c) J.col(idx_v + c) = actMotion(oMi, S.col(c));
}

Vector6 JointModel::velocity(RefConstVector v) const {
  Vector6 m = Vector6::Zero();
  switch (type) {
    case JointType::Revolute:
    case JointType::RevoluteUnbounded: m.tail<3>() = axis * v[idx_v]; break;
    case JointType::Prismatic: m.head<3>() = axis * v[idx_v]; break;
    case JointType::Planar: m[0] = v[idx_v]; m[2] = v[idx_v + 1]; m[4] = v[idx_v + 2]; break;
    case JointType::FreeFlyer: m = v.segment<6>(idx_v); break;
  }
  return m;
}

}  // namespace mcop
