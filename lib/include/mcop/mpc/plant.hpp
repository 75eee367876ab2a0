#pragma once
/// \file plant.hpp
/// The abstract plant a controller drives: a simulated (or real) system that advances by one of
/// its own steps under a control held over the step. The Box2D mirror of planar models
/// (target mcop_box2d, mcop/box2d/mirror.hpp) is one; the receding-horizon loop drives any.
#include <string>
#include <vector>

#include "mcop/fwd.hpp"

namespace mcop::mpc {

/// A contact force the plant measured over its last step, in world axes (N), at `point` (m).
struct ContactForceSample {
  std::string frame;      ///< contact frame it acts at
  Vector3 point = Vector3::Zero();
  Vector3 force = Vector3::Zero();  ///< force on the robot (impulse of the step / dt)
  bool active = false;    ///< the contact touched during the step
};

class Plant {
 public:
  virtual ~Plant() = default;
  /// Sizes of the state x = [q; v] (nq + nv) and of the control u (nu).
  virtual int nq() const = 0;
  virtual int nv() const = 0;
  virtual int nu() const = 0;
  /// The plant's own step (s).
  virtual double dt() const = 0;
  /// Put the plant in state x (nq + nv). Only at the start of an experiment: a replay that set
  /// the state again later would hide the deviation it measures.
  virtual void reset(RefConstVector x) = 0;
  /// Advance by dt() with u (nu) held over the step.
  virtual void step(RefConstVector u) = 0;
  /// The current state [q; v] (nq + nv), in the model's conventions.
  virtual VectorX state() const = 0;
  /// A linear impulse (N·s, world axes) applied at the centre of mass of `link` before the next
  /// step. Throws mcop::Error for an unknown link.
  virtual void push(const std::string& link, const Vector3& impulse) = 0;
  /// The contact forces of the last step, one entry per contact frame.
  virtual std::vector<ContactForceSample> contactForces() const = 0;
};

}  // namespace mcop::mpc
