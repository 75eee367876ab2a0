#pragma once
/// \file mirror.hpp
/// The Box2D mirror of a planar Model: one b2Body per moving body, one b2 joint per joint, the
/// problem's contact frames as small circles against a ground, joint torques applied as equal and
/// opposite body torques. Box2D (2.4.1, single precision, first order in dt) is the independent
/// judge of the planar models' physics: nobody here wrote it.
///
/// The mapping of coordinates (one place, here):
///   our x–z plane, rotation θ about +y   ↔   Box2D's x–y plane, counter-clockwise angle φ
///   (x, z) ↦ (x, y);   φ = −θ   (R_y(θ) turns x toward −z: a clockwise turn in the x–z picture)
/// so angular velocities and torques flip sign too. A revolute joint about ±y (axis sign s) has
/// Box2D joint angle −s·q; a prismatic joint's translation along its axis is q itself. A planar
/// root's v = [vx, vz, ω] is the joint origin's velocity in the root's local axes; Box2D's linear
/// velocity is the centre of mass's in world axes: both are converted.
///
/// Box2D's defaults here (the checks run on them): dt = 1 ms, 50 velocity and 10 position
/// iterations, no sub-stepping, no continuous collision (TOI), sleeping off, warm starting on.
#include <memory>
#include <string>
#include <vector>

#include "mcop/error.hpp"
#include "mcop/mpc/plant.hpp"
#include "mcop/multibody/model.hpp"

namespace mcop::box2d {

/// The model cannot be mirrored (not planar, a body without mass or rotational inertia, …).
class MirrorError : public Error {
 public:
  explicit MirrorError(const std::string& what) : Error(what) {}
};

/// A contact frame of the problem, mirrored as a circle centred at the frame's origin.
struct ContactSpec {
  std::string frame;
  double mu = 1.0;           ///< Coulomb friction, set on the contact itself (no mixing rule)
  double restitution = 0.0;  ///< e (0: plastic impact)
};

struct MirrorOptions {
  double dt = 1e-3;            ///< Box2D step (s)
  int velocityIterations = 50;
  int positionIterations = 10;
  /// A ground (a static half-plane whose surface is z = groundHeight) only for problems with
  /// contacts: a fixed-base pendulum hangs below z = 0 and must not meet one.
  bool ground = false;
  double groundHeight = 0.0;
  std::vector<ContactSpec> contacts;
  /// Radius of the contact circles (m). The ground is lowered by this radius plus Box2D's polygon
  /// skin (b2_polygonRadius, 1 cm), so that a circle touches when its centre — our contact
  /// point — reaches groundHeight.
  double contactRadius = 1e-5;
  /// Below this approach speed Box2D ignores restitution (its default is 1 m/s).
  double restitutionThreshold = 0.1;
  /// Mirror the links' collision shapes too, colliding with the ground only (never with each
  /// other). Off by default: the contacts are the problem's contact frames.
  bool linkCollisions = false;
  /// Mirror the URDF joint limits (our dynamics has none; only when a problem uses them).
  bool jointLimits = false;
  /// nv × nu actuation matrix S (τ = S u); empty: u is τ (nu = nv).
  MatrixX actuation;
  /// Loop closures (frame A, frame B): a b2RevoluteJoint between the two frames' bodies, anchored
  /// at each frame's origin — in Box2D the loop is one more revolute joint of the mechanism.
  std::vector<std::pair<std::string, std::string>> loops;
  /// Test fixtures: multiply the mass and inertia of the named links' bodies in Box2D only.
  std::vector<std::pair<std::string, double>> massScale;
};

/// Why a model is not planar ("" when it is): a free root, a joint axis off ±y, a joint frame
/// turned about another axis, a prismatic axis out of the x–z plane.
std::string notPlanarReason(const Model& model);

class Mirror final : public mpc::Plant {
 public:
  /// Builds the Box2D world at the neutral configuration. Throws MirrorError (not planar; a
  /// moving body with zero mass or zero I_yy, named by its link; a contact frame that is missing
  /// or welded to the world; bad options). `warnings` receives what was mirrored approximately
  /// or not at all (e.g. a mesh collision shape).
  Mirror(std::shared_ptr<const Model> model, const MirrorOptions& options,
         std::vector<std::string>* warnings = nullptr);
  ~Mirror() override;
  Mirror(const Mirror&) = delete;
  Mirror& operator=(const Mirror&) = delete;

  int nq() const override;
  int nv() const override;
  int nu() const override;
  double dt() const override;
  void reset(RefConstVector x) override;
  void step(RefConstVector u) override;
  VectorX state() const override;
  void push(const std::string& link, const Vector3& impulse) override;
  std::vector<mpc::ContactForceSample> contactForces() const override;

  /// step(u) with the step length `dt` for this step (> 0).
  void stepControl(RefConstVector u, double dt);
  /// One Box2D step with generalised forces τ (nv) instead of controls; `dt` > 0 overrides the
  /// step length for this step (a replay fits whole steps into a knot).
  void stepTau(RefConstVector tau, double dt = 0.0);
  /// World position (y from `local`) of a point fixed in joint `joint`'s body, as Box2D has it.
  Vector3 bodyPoint(int joint, const Vector3& local) const;
  /// Contact impulses of the last step per contact frame (N·s, world axes; the step's iterations
  /// summed, as Box2D's PostSolve reports them).
  std::vector<Vector3> lastImpulses() const;
  /// Contact frames that touched during the last step.
  std::vector<bool> lastActive() const;
  /// Number of steps since construction or reset.
  long steps() const;
  const Model& model() const;
  const MirrorOptions& options() const;
  /// Index of each moving joint's body link name (for messages and push()).
  const std::vector<std::string>& bodyLinks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcop::box2d
