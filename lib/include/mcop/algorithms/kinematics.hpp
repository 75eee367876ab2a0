#pragma once
/// \file kinematics.hpp
/// Forward kinematics of joints and frames, and frame velocities / accelerations.
#include "mcop/multibody/data.hpp"

namespace mcop {

/// In which frame a frame quantity (velocity, acceleration, Jacobian) is expressed.
/// LOCAL: the frame itself; WORLD: world axes, the motion of the point at the world origin;
/// LOCAL_WORLD_ALIGNED: at the frame's origin with the world's axes (as Pinocchio).
enum class ReferenceFrame { LOCAL, WORLD, LOCAL_WORLD_ALIGNED };

/// Placements liMi, oMi (q has size nq).
void forwardKinematics(const Model& model, Data& data, RefConstVector q);
/// Placements and body velocities v[i] (body frame) and ov[i] (world frame).
void forwardKinematics(const Model& model, Data& data, RefConstVector q, RefConstVector v);
/// Placements, velocities and accelerations a[i] (body frame, no gravity), oa[i] (world).
void forwardKinematics(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                       RefConstVector a);
/// oMf of every frame, from oMi (call forwardKinematics first).
void updateFramePlacements(const Model& model, Data& data);
/// The placements of the listed frames only (the others keep what they held).
void updateFramePlacements(const Model& model, Data& data, const std::vector<int>& frames);
/// Placement of one frame in the world, from oMi; also stored in data.oMf[frame].
const SE3& updateFramePlacement(const Model& model, Data& data, int frame);

/// Spatial velocity [v; ω] of a frame, from forwardKinematics(q, v) and the frame's oMf
/// (call updateFramePlacement first).
Vector6 frameVelocity(const Model& model, const Data& data, int frame, ReferenceFrame rf);
/// Spatial acceleration of a frame (from forwardKinematics(q, v, a)), without gravity.
Vector6 frameAcceleration(const Model& model, const Data& data, int frame, ReferenceFrame rf);
/// Classical linear acceleration of the frame origin: a_lin + ω × v_lin, in `rf` (LOCAL or
/// LOCAL_WORLD_ALIGNED).
Vector3 frameClassicalAcceleration(const Model& model, const Data& data, int frame,
                                   ReferenceFrame rf);

}  // namespace mcop
