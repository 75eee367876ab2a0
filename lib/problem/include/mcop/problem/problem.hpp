#pragma once
/// \file problem.hpp
/// Problem files (YAML) → optimal-control problems. The schema is the one of issue 4
/// ("Problem files and `sandbox solve`"); assets/problems/arm_reach.yaml is its example.
///
/// Two stages: `parseProblem` reads and checks a file against the schema (keys, types, finite
/// numbers, sizes that need no robot) into a `ProblemSpec`; `buildProblem` loads the robot and
/// resolves names (frames, postures, joints) into a `BuiltProblem` of core objects. Every error
/// is a `ProblemError` naming the key path and the line of the file, e.g.
///   costs[2].frame: no frame 'tol' in arm7.urdf (line 12)
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mcop/error.hpp"
#include "mcop/multibody/model.hpp"
#include "mcop/ocp/actuation.hpp"
#include "mcop/ocp/shooting_problem.hpp"

namespace YAML {
class Node;
}

namespace mcop::solvers {
class OuterLoop;
}

namespace mcop::problem {

/// A bad problem file: `key` is the path of the offending key ("costs[2].frame"), `line` its
/// 1-based line (0 when unknown). what() = "KEY: MESSAGE (line N)".
class ProblemError : public Error {
 public:
  ProblemError(const std::string& key, int line, const std::string& message);
  const std::string& key() const { return key_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string key_;
  int line_;
  std::string message_;
};

/// Where a value came from in the file (for errors raised while building).
struct Where {
  std::string key;
  int line = 0;
};

/// robot.loops[i]: a loop closure of the mechanism (contact_model.hpp): frames A and B held
/// together, point on point (`planar`: x and z; `3d`), in every phase and impulse knot.
struct LoopSpec {
  std::string frameA, frameB;
  std::string type = "planar";  ///< planar | 3d
  double kp = 0.0, kd = 0.0;    ///< Baumgarte gains `gains: [kp, kd]`
  Where where;
};

struct RobotSpec {
  std::string urdf;  ///< absolute or relative to the problem file's folder (resolved by parse)
  std::string srdf;  ///< empty when not given
  std::string root = "fixed";                             ///< fixed | planar | free
  std::optional<std::vector<std::string>> unactuated;     ///< robot.actuation.unactuated
  /// robot.actuation.effort: one limit per control (N or N·m, > 0) in place of the URDF's
  /// efforts; the controls' bounds of box-fddp, torque_limits and the Box2D replay follow it.
  std::vector<double> effort;
  std::vector<LoopSpec> loops;  ///< robot.loops
  Where where, srdfWhere, rootWhere, unactuatedWhere, effortWhere;
};

struct HorizonSpec {
  int knots = 0;                   ///< running knots T (T + 1 states)
  double dt = 0.0;                 ///< > 0
  std::string integrator = "euler";  ///< euler | rk4
  Where where, integratorWhere;
};

/// initial_state: q is "neutral", a posture name, or a list (nq); v is "zero" or a list (nv).
struct InitialStateSpec {
  std::string qName = "neutral";  ///< empty when q is a list
  std::vector<double> q;
  std::vector<double> v;          ///< empty means zero
  Where qWhere, vWhere;
};

struct ContactSpec {
  std::string frame;
  std::string type = "3d";  ///< 3d | 6d | planar
  double kp = 0.0;          ///< Baumgarte gains `gains: [kp, kd]` (1/s², 1/s), default 0
  double kd = 0.0;
  Where where;
};

/// One cost term. Types and their keys (documented in full at the top of parse.cpp):
///   state {reference}, control {reference}, frame_translation {frame, target: [3]},
///   frame_placement {frame, target: {translation, rpy}}, frame_rotation {frame, target: {rpy}},
///   frame_velocity {frame, reference: [6], frame_ref: local | local_world_aligned},
///   com_position {target: [3]}, com_velocity {reference: [3]},
///   centroidal_momentum {reference: [6] ([m ċ; L_G], world axes)},
///   contact_force {frame (a contact of the phase), reference: [dim]}        (running only),
///   friction_cone {frame (a contact), mu > 0, facets ≥ 3 (default 4)}      (running only),
///   center_of_pressure {frame (a 6d contact), half_lengths: [lx, ly]}      (running only),
///   wrench_cone {frame (a 6d contact), mu, half_lengths, facets}          (running only),
///   joint_limits {} (URDF position limits), torque_limits {} (±URDF effort; running only).
/// friction_cone, center_of_pressure, wrench_cone, joint_limits and torque_limits use an
/// ActivationQuadraticBarrier (only violations cost) and take no `weights`.
struct CostSpec {
  std::string type;
  std::string stage = "running";  ///< running | terminal
  double weight = 1.0;
  std::vector<double> weights;    ///< per residual entry (ActivationWeightedQuad) if non-empty
  std::string frame;
  std::vector<double> target;     ///< frame_translation, com_position: 3
  std::vector<double> translation, rpy;  ///< frame_placement target: 3 + 3; frame_rotation: rpy
  std::string referenceName;      ///< state: posture name
  std::vector<double> reference;  ///< state: nx; control: nu; frame_velocity, centroidal_momentum: 6;
                                  ///< com_velocity: 3; contact_force: dim
  std::string frameRef = "local";  ///< frame_velocity: local | local_world_aligned
  std::string difference = "tangent";  ///< state: tangent (x ⊖ x_ref) | naive (x − x_ref)
  double mu = 0.0;                 ///< friction_cone
  int facets = 4;                  ///< friction_cone
  std::vector<double> halfLengths;  ///< center_of_pressure: lx, ly
  Where where, frameWhere, weightsWhere, referenceWhere, stageWhere, muWhere, differenceWhere;
};

struct PhaseSpec {
  int knots = 0;
  std::string dynamics = "free";  ///< free | contact
  std::vector<ContactSpec> contacts;
  std::vector<CostSpec> costs;    ///< phase-local costs (added to the global ones)
  std::string impulse = "auto";   ///< auto | none
  /// Damping μ of the contact dynamics: the Delassus matrix S = J M⁻¹ Jᵀ + μ I is factorised, so
  /// dependent contact rows (two points of one rigid foot) still have a solution (default 0).
  double damping = 0.0;
  bool impulseGiven = false;
  Where where, impulseWhere;
};

struct SolverOptions {
  std::string name = "fddp";            ///< ddp | fddp | box-fddp
  int maxIterations = 100;
  std::string initialGuess = "rollout";  ///< rollout | quasi_static | zero
  double regularization = 1e-9;          ///< initial regularisation
  double stop = 1e-9;                    ///< threshold on the stop criterion
};

/// box2d: how the problem is mirrored in Box2D (lib/box2d), every key optional.
struct Box2DSpec {
  std::optional<bool> ground;        ///< default: whether any phase has contacts
  double groundHeight = 0.0;         ///< z of the ground surface (m)
  std::optional<double> mu;          ///< μ of contacts without a friction_cone cost (default 1)
  double restitution = 0.0;          ///< e of every contact (0: plastic)
  double contactRadius = 1e-5;       ///< radius of the contact circles (m)
  bool linkCollisions = false;       ///< links' collision shapes collide with the ground
  std::optional<bool> jointLimits;   ///< default: whether a joint_limits cost is used
  double dt = 1e-3;                  ///< Box2D step (s)
  int velocityIterations = 50;       ///< Box2D's sequential-impulse iterations per step (1 … 10000)
  Where where;
};

/// gait: a contact sequence written for the user (gait.cpp expands it into phases). A foot is one or
/// more contact frames that touch and leave together (a point foot; heel and toe of a flat foot).
struct GaitFoot {
  std::string name;
  std::vector<std::string> frames;
  std::string type;  ///< planar | 3d | 6d (default: planar for a planar root, else 3d)
  /// 6d feet: the sole's half lengths [lx, ly] (m). When given, the gait's cones on this foot are
  /// wrench_cone (friction, centre of pressure inside the sole, yaw torque) instead of friction_cone.
  std::vector<double> halfLengths;
  Where where;
};
/// One entry of the sequence: `support` (every foot on the ground) or `swing` (the named feet in
/// the air, the others in support; every foot swinging is a flight), for `knots` knots; a swing
/// moves its feet by `length` along x on an arc of `height`.
struct GaitStep {
  std::vector<std::string> swing;  ///< empty: support
  int knots = 0;
  double length = 0.0, height = 0.0;
  Where where;
};
struct GaitSpec {
  std::vector<GaitFoot> feet;
  std::vector<GaitStep> sequence;  ///< given, or generated from `name`
  std::string name;                ///< walk | trot | pace | bound | jump ("" when a sequence is given)
  int steps = 0, stepKnots = 0, supportKnots = 0;
  double stepLength = 0.0, stepHeight = 0.0;
  double mu = 0.0, coneWeight = 1000.0;      ///< friction_cone on every stance frame when mu > 0
  double swingWeight = 1e4;                  ///< swing-arc frame_translation costs
  double touchdownWeight = 1e7;              ///< foot placement on the first knot of a touch-down
  /// com_position at every knot when > 0 (default 0: off): the CoM of x0 moved along x by the mean
  /// planned displacement of the feet's frames (swings interpolated), and in a flight also lifted
  /// by the mean arc, so the body follows the feet as Crocoddyl's gait examples do.
  double comWeight = 0.0;
  /// The CoM cost's weights on x, y, z (com_weights; default [1, 0, 1]: free sideways, so a body
  /// can sway over its stance feet; Crocoddyl's examples track all three, [1, 1, 1]).
  std::vector<double> comWeights{1.0, 0.0, 1.0};
  /// contact_force on each landing frame's touch-down impulse, ‖Λ‖² (stage: impulse) when > 0
  /// (default 0): a soft landing, which leaves the plan no hard strike to push with.
  double impulseWeight = 0.0;
  /// The swing arcs: parabola (p₀ + s L x̂ + 4 H s (1 − s) ẑ, default) | smooth (p₀ + σ(s) L x̂ +
  /// 16 H s² (1 − s)² ẑ with σ = 3s² − 2s³: the foot leaves and lands with zero velocity).
  std::string arc = "parabola";
  double kp = 0.0, kd = 0.0, damping = 0.0;  ///< contact gains and damping of every contact phase
  std::string impulse = "auto";              ///< auto (an impulse knot at every touch-down) | none
  Where where;
};

/// formulation (lecture notes, "single vs hierarchical"): how the contacts' physics enters the
/// problem. `hierarchical` (default): the contact KKT dynamics nested in every contact knot.
/// `single`: the contact forces are decision variables (DiffActionForcesFwd: u = [u_τ; λ]) and
/// every contact point is held where it is in the initial state, at the position level, by an
/// augmented Lagrangian over the solver (`single:` keys, formulation.cpp).
struct FormulationSpec {
  std::string name = "hierarchical";  ///< hierarchical | single
  double penalty = 1e3;      ///< single.penalty: the first ρ of ρ/2 ‖h + y/ρ‖² (h in m)
  double growth = 10.0;      ///< single.growth: ρ ← growth ρ after a round that did not divide ‖h‖∞ by 4
  double maxPenalty = 1e9;   ///< single.max_penalty
  double tolerance = 1e-4;   ///< single.tolerance: the outer loop ends when ‖h‖∞ ≤ it (m)
  int rounds = 30;           ///< single.rounds: outer updates at most
  double forceWeight = 1e-6; ///< single.force_weight: ½ w ‖λ‖² regularises the decision forces
  bool singleGiven = false;
  Where where, singleWhere;
};

struct ProblemSpec {
  std::string path;     ///< the file read ("" for a string)
  std::string baseDir;  ///< folder relative paths are resolved against
  RobotSpec robot;
  HorizonSpec horizon;
  InitialStateSpec initialState;
  std::vector<PhaseSpec> phases;  ///< never empty after parsing (a gait's phases once expanded)
  std::optional<GaitSpec> gait;   ///< gait: (instead of phases), expanded by buildProblem
  std::vector<CostSpec> costs;    ///< global costs
  SolverOptions solver;
  std::vector<std::string> outputFrames;
  Where outputWhere;
  Box2DSpec box2d;
  FormulationSpec formulation;
};

struct BuiltProblem {
  ProblemSpec spec;
  std::shared_ptr<const Model> model;
  std::shared_ptr<ocp::ShootingProblem> problem;
  SolverOptions solver;
  std::vector<std::string> outputFrames;
  std::vector<VectorX> xs0;  ///< T + 1: the initial guess
  std::vector<VectorX> us0;  ///< T
  ocp::Actuation actuation;  ///< τ = S u of every knot (u = the first nu entries of a knot's control)
  /// The single formulation's augmented Lagrangian (null for hierarchical problems); makeSolver
  /// gives it to the solver.
  std::shared_ptr<solvers::OuterLoop> outer;
};

/// Contact knots of a problem: for each running knot k, the contacts its dynamics holds (empty for
/// free and impulse knots), as frame ids and planar flags.
struct HeldPoint {
  int frame = 0;
  bool planar = false;  ///< x and z only
};
/// Physical consistency of a trajectory (m): over every run of consecutive contact knots that hold
/// the same points, the largest drift ‖p(x_k) − p(x_first)‖∞ of a held point from where the run
/// began (slip along the ground and penetration or lift), for the states of the run and the one
/// after it. 0 when nothing is held. The hierarchical formulation keeps it at the integrator's drift
/// at every iterate; the single one only once its augmented Lagrangian has converged.
double physicalConsistency(const BuiltProblem& b, const std::vector<VectorX>& xs);
/// Same with the held points of heldPoints().
double physicalConsistency(const Model& model, const std::vector<std::vector<HeldPoint>>& held,
                           const std::vector<VectorX>& xs);
/// The points each running knot holds (T entries).
std::vector<std::vector<HeldPoint>> heldPoints(const BuiltProblem& b);

/// Ranges beyond which a problem can only diverge, refused when it is read: horizon.dt ≤ 1 s, a
/// cost's weight ≤ 1e12.
inline constexpr double kMaxDt = 1.0;
inline constexpr double kMaxWeight = 1e12;
/// Deepest nesting a problem or lesson file may have (mappings, sequences, flow brackets).
inline constexpr int kMaxYamlDepth = 64;
/// The nesting depth of YAML text, estimated by a linear scan before the YAML parser runs (block
/// indentation levels, sequence dashes and flow brackets outside quotes); throws ProblemError
/// ("", line, "nested deeper than 64 levels") beyond kMaxYamlDepth. yaml-cpp recurses per level.
void checkYamlDepth(const std::string& text);
/// YAML::Load behind checkYamlDepth, with yaml-cpp's own errors (its depth guard says only
/// "bad file") turned into ProblemError naming the line.
YAML::Node loadYaml(const std::string& text);

/// The rotation of a problem file's `rpy` (3 entries): R = Rz(yaw) Ry(pitch) Rx(roll), as URDF.
Matrix3 rotationFromRpy(const std::vector<double>& rpy);

/// Read and check a problem file (no robot loaded). Throws ProblemError.
ProblemSpec parseProblem(const std::string& path);
/// Same from YAML text; relative paths resolve against `baseDir`.
ProblemSpec parseProblemString(const std::string& yaml, const std::string& baseDir,
                               const std::string& sourceName = "<string>");
/// Load the robot, resolve names, build the shooting problem and the initial guess.
BuiltProblem buildProblem(const ProblemSpec& spec);
/// parseProblem + buildProblem.
BuiltProblem loadProblem(const std::string& path);

/// The problem with its gait expanded into phases (loads the robot for the feet's positions at
/// x0); a spec without a gait is returned as it is. Throws ProblemError naming gait keys.
ProblemSpec expandGait(const ProblemSpec& spec);
/// A problem as YAML text that parseProblemString reads back into the same problem (numbers
/// with 17 significant digits, paths absolute): what `sandbox solve FILE --expand` prints.
std::string problemYaml(const ProblemSpec& spec);

/// World positions of `frame` at each state of xs (T + 1 entries).
std::vector<Vector3> framePositions(const Model& model, const std::string& frame,
                                    const std::vector<VectorX>& xs);

}  // namespace mcop::problem
