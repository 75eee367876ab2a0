#pragma once
/// \file replay.hpp
/// Replays of a solved trajectory in the Box2D mirror, and their deviation from ours.
///
/// The mirror's state is set from x₀ at t = 0 only, never again (a replay that moved the bodies
/// kinematically would show no deviation). Each running knot k of duration Δt_k is n_k =
/// round(Δt_k / dt) Box2D steps of Δt_k / n_k (impulse knots last 0 s: no step).
///   open loop:   u = u_k held over the knot;
///   closed loop: at every Box2D step u = u_k + K_k (x ⊖ x_ref(t)), x_ref linearly interpolated
///                between x_k and x_{k+1} (on the configuration manifold for the root), with the
///                lecture notes' sign of K (û = u + αk + K (x̂ ⊖ x)), clamped to the control
///                bounds when the trajectory has them.
/// Deviations are ours − Box2D's per configuration coordinate: revolute angles unwrapped (rad),
/// continuous joints and the planar root's pitch wrapped to (−π, π] (rad), prismatic joints and
/// the root's x and z (m); output frames by the distance of their x–z positions (m).
#include <string>
#include <vector>

#include "mcop/box2d/mirror.hpp"

namespace mcop::box2d {

enum class ReplayMode { OpenLoop, ClosedLoop };
/// "open_loop" | "closed_loop".
const char* replayModeName(ReplayMode m);

/// What a replay follows: our solved trajectory.
struct Trajectory {
  std::vector<VectorX> xs;   ///< T + 1 states [q; v]
  std::vector<VectorX> us;   ///< T controls (size 0 at impulse knots)
  std::vector<double> dts;   ///< T knot durations (0 at impulse knots)
  std::vector<MatrixX> K;    ///< T feedback gains (nu × ndx); closed loop only
  VectorX lower, upper;      ///< control bounds (nu), empty: none
  /// Our contact forces (world axes, N) per running knot and contact of the mirror's options,
  /// NaN where that contact is not active (T × nc; empty: not compared).
  std::vector<std::vector<Vector3>> forces;
  /// Our impulses (world axes, N·s) at impulse knots per contact, NaN elsewhere (T × nc).
  std::vector<std::vector<Vector3>> impulses;
};

/// One contact's first touch in Box2D: the impulse of the step where it appeared (contacts that
/// touch from the first step on are resting, not impacts).
struct Impact {
  double t = 0.0;        ///< time at the start of that step (s)
  std::size_t contact = 0;
  Vector3 impulse = Vector3::Zero();  ///< N·s, world axes, on the robot
};

struct ReplayResult {
  ReplayMode mode = ReplayMode::OpenLoop;
  double dt = 0.0;  ///< Box2D's nominal step
  long steps = 0;
  bool finite = true;  ///< false when Box2D's state left the finite numbers (then NaN onwards)
  std::vector<double> t;      ///< T + 1 knot times
  std::vector<VectorX> xs;    ///< T + 1: Box2D's state at the knots
  std::vector<VectorX> us;    ///< T: the control applied at the start of each knot
  /// Per running knot and contact: Box2D's force averaged over the knot's steps (world axes) and
  /// whether the contact touched during the knot.
  std::vector<std::vector<Vector3>> forces;
  std::vector<std::vector<char>> touching;
  std::vector<Impact> impacts;
  /// Deviation, ours − Box2D's (see the file comment).
  std::vector<std::string> coordinates;  ///< e.g. "root_x", "root_pitch", "hip"
  std::vector<char> angular;             ///< per coordinate: rad (1) or m (0)
  std::vector<VectorX> deviation;        ///< T + 1 × coordinates
  VectorX maxAbs, finalAbs;              ///< per coordinate
  double maxJointError = 0.0, finalJointError = 0.0;  ///< rad, over the angular coordinates
  double maxTranslationError = 0.0, finalTranslationError = 0.0;  ///< m
  std::vector<std::string> frames;
  std::vector<double> frameMax;          ///< per frame (m), over time
  std::vector<double> frameFinal;        ///< per frame (m), at the last knot
  std::vector<std::vector<Vector3>> framePositions;  ///< per frame, T + 1 (Box2D)
  double maxFrameError = 0.0;
  /// Largest |f_ours − f_Box2D| (N) over knots where both touch; NaN when nothing compared.
  double maxForceError = NAN;
  /// Largest |Σ_c f_ours − Σ_c f_Box2D| (N) over knots where we have contact forces: the total the
  /// robot receives, which a redundant contact set determines even where the split between its
  /// points is not. NaN when nothing compared.
  double maxTotalForceError = NAN;
  /// Largest |Λ_ours − Λ_Box2D| (N·s) over our impulse knots, matched to Box2D's impact of the
  /// same contact nearest in time; NaN when nothing compared; +inf when Box2D never touched.
  double maxImpulseError = NAN;
  std::vector<std::string> notes;  ///< what could not be compared, and why
};

/// Replay `traj` in `mirror` (reset to traj.xs[0]). `frames` are output frames of the model.
/// Throws mcop::Error for inconsistent sizes.
ReplayResult replay(Mirror& mirror, const Trajectory& traj, ReplayMode mode,
                    const std::vector<std::string>& frames = {});

}  // namespace mcop::box2d
