#pragma once
/// \file joint.hpp
/// Joint kinds and their kinematics: the joint transform XJ(q), the motion subspace S (constant in
/// the joint's own frame for every kind we support) and the joint velocity S q̇.
#include <string>

#include "mcop/spatial/se3.hpp"

namespace mcop {

/// The kinds of joints. Sizes (nq, nv):
/// - Revolute (1, 1): rotation θ about a unit axis; q = θ.
/// - RevoluteUnbounded (2, 1): URDF "continuous"; q = (cos θ, sin θ), as in Pinocchio.
/// - Prismatic (1, 1): translation along a unit axis.
/// - Planar (4, 3): root moving in the x–z plane; q = [x, z, cos θ, sin θ], v = [vx, vz, ω] in the
///   local frame, θ about +y (positive θ turns x toward −z).
/// - FreeFlyer (7, 6): q = [x y z qx qy qz qw], v = [linear; angular] in the local frame.
enum class JointType { Revolute, RevoluteUnbounded, Prismatic, Planar, FreeFlyer };

/// "revolute", "continuous", "prismatic", "planar", "free".
const char* jointTypeName(JointType t);

/// Motion subspace with at most 6 columns, stored without heap allocation.
using MotionSubspace = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;

/// One joint of a kinematic tree (the universe, index 0, has no JointModel use).
struct JointModel {
  JointType type = JointType::Revolute;
  Vector3 axis = Vector3::UnitZ();  ///< unit axis in the joint frame (revolute / prismatic)
  int idx_q = 0;                    ///< first index in q
  int idx_v = 0;                    ///< first index in v
  int nq = 0;
  int nv = 0;
  /// 0, 1, 2 when the axis is ±x, ±y, ±z exactly (fast paths), −1 otherwise.
  int axisIndex = -1;
  double axisSign = 1.0;

  static JointModel make(JointType type, const Vector3& axis = Vector3::UnitZ());

  /// Joint transform XJ(q) (placement of the child frame in the joint's rest frame). `q` is the
  /// full configuration vector.
  SE3 transform(RefConstVector q) const;
  /// M · XJ(q), e.g. liMi = jointPlacement · XJ(q), with fast paths for axis-aligned revolute
  /// and prismatic joints (column mixing instead of a 3 × 3 product).
  SE3 placed(const SE3& M, RefConstVector q) const;
  /// Motion subspace S (6 × nv, in the child frame). Constant for all our joint kinds.
  MotionSubspace subspace() const;
  /// S of a one-dof joint as a fixed-size column: [0; axis] (revolute, continuous) or
  /// [axis; 0] (prismatic). Inline, for the inner loops of the algorithms.
  Vector6 axisMotion() const {
    Vector6 s = Vector6::Zero();
    if (type == JointType::Prismatic) s.head<3>() = axis;
    else s.tail<3>() = axis;
    return s;
  }
  /// World-frame Jacobian columns Ad(oMi) S of this joint, written into J.col(idx_v …).
  /// One-dof joints inline; planar and free roots out of line.
  void worldJacobian(const SE3& oMi, Matrix6X& J) const {
    switch (type) {
      case JointType::Revolute:
      case JointType::RevoluteUnbounded: {
        // Ad(oMi) [0; a] = [p × (R a); R a]  (R a = ±column k of R for an axis ±e_k).
        const Vector3 w = axisIndex >= 0 ? Vector3(axisSign * oMi.R.col(axisIndex))
                                         : Vector3(oMi.R * axis);
        J.col(idx_v).head<3>() = oMi.p.cross(w);
        J.col(idx_v).tail<3>() = w;
        return;
      }
      case JointType::Prismatic:
        J.col(idx_v).head<3>() = oMi.R * axis;
        J.col(idx_v).tail<3>().setZero();
        return;
      default: worldJacobianRoot(oMi, J);
    }
  }
  /// worldJacobian of a planar or free joint.
  void worldJacobianRoot(const SE3& oMi, Matrix6X& J) const;
  /// Joint velocity S q̇ (in the child frame), from the full velocity vector.
  Vector6 velocity(RefConstVector v) const;
};

}  // namespace mcop
