#pragma once
/// \file problem_replay.hpp
/// Problem files meet Box2D: the mirror a built problem asks for, the trajectory a solver left,
/// both replays, and the lesson check kind `box2d_agrees`.
///
/// Mirror options from a problem (its `box2d:` block overrides each, README):
///   contacts     every contact frame of every phase, in order of appearance; μ from that frame's
///                friction_cone cost, else box2d.mu, else 1; restitution box2d.restitution (0)
///   ground       whether any phase has contacts (a fixed pendulum hangs below z = 0)
///   joint limits mirrored when the problem has a joint_limits cost
///   actuation    the problem's τ = S u
/// The trajectory: the solver's xs, us and K, each running knot's dt (0 at impulse knots), the
/// controls clamped to ±effort when the solver is box-fddp, and our contact forces and impulses
/// (world axes) from a calc of the problem at (xs, us).
#include <string>
#include <vector>

#include "mcop/box2d/replay.hpp"
#include "mcop/problem/problem.hpp"
#include "mcop/solvers/ddp.hpp"

namespace mcop::box2d {

/// Throws MirrorError when the problem's model is not planar.
MirrorOptions mirrorOptionsFor(const problem::BuiltProblem& built);
/// The solver's solution as a trajectory to replay. Runs problem->calc(xs, us).
/// `ourForces`: also our contact forces and impulses (runs problem->calc(xs, us), which a stepping
/// session must not do between its calls: it passes false).
Trajectory trajectoryFor(const problem::BuiltProblem& built, const solvers::SolverDDP& solver,
                         bool ourForces = true);

/// Both replays of a solved problem.
struct ProblemReplay {
  MirrorOptions options;
  std::vector<std::string> warnings;
  ReplayResult openLoop, closedLoop;
};
/// Mirror + open-loop + closed-loop replay (output frames = the problem's). Throws MirrorError
/// for a model Box2D cannot mirror.
ProblemReplay replayProblem(const problem::BuiltProblem& built, const solvers::SolverDDP& solver,
                            bool ourForces = true);

/// Registers the check kind `box2d_agrees` (idempotent):
///   box2d_agrees  [replay: open_loop | closed_loop (default closed_loop)], and one or more of
///                 joint (rad), translation (m), frame (m), force (N, per contact), total_force (N, summed over the contacts), impulse (N·s):
///                 the replay's largest deviation of each kind named is within its tolerance.
/// Its measured value is the largest ratio deviation / tolerance (≤ 1 passes). Also, on the
/// closed-loop replay:
///   box2d_advances {frame, ratio (0.8)}: Box2D's `frame` moves along x by ≥ ratio × the plan's
///                 x_T − x_0 (measured: the ratio);
///   box2d_stance_slip {slip (0.01 m)}: every contact frame stays within `slip` in x of where it
///                 stood at the start of each run of knots in which the plan holds it (measured:
///                 the largest slip; the contact frames must be output frames).
void registerChecks();

}  // namespace mcop::box2d
