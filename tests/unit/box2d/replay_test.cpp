// Replays of solved problems in Box2D: the solved swing-ups and the hop still reach their goal
// closed loop, the mirror options a problem asks for, and the lesson check box2d_agrees with a
// fixture that fails.
#include <gtest/gtest.h>

#include <cmath>

#include "box2d_fixtures.hpp"
#include "mcop/box2d/problem_replay.hpp"
#include "mcop/problem/lesson.hpp"

namespace mcop::test {
namespace {

namespace mp = mcop::problem;
constexpr double kPi = 3.14159265358979323846;

struct Solved {
  mp::BuiltProblem built;
  std::unique_ptr<solvers::SolverDDP> solver;
  bool converged = false;
};

Solved solve(const std::string& file) {
  Solved s;
  s.built = mp::loadProblem((sourceDir() / file).string());
  s.solver = mp::makeSolver(s.built);
  s.solver->setThStop(s.built.solver.stop);
  s.converged = s.solver->solve(s.built.xs0, s.built.us0, s.built.solver.maxIterations,
                                s.built.solver.initialGuess == "rollout", s.built.solver.regularization);
  return s;
}

double wrapped(double a) { return std::atan2(std::sin(a), std::cos(a)); }

TEST(Box2DReplay, SolvedSwingUpsStillReachUprightClosedLoop) {
  // The plan ends upright; Box2D, fed u_k + K_k (x ⊖ x_ref) at 1 kHz, ends within 0.1 rad of
  // upright too (Box2D's final angle = ours − the deviation). Open loop the deviation is only
  // reported: the plans are integrated by semi-implicit Euler at 10–20 ms, Box2D at 1 ms.
  struct Case {
    const char* file;
    std::vector<std::pair<std::string, double>> upright;  ///< joint, its upright angle (mod 2π)
  };
  const std::vector<Case> cases{
      {"lessons/02-backward-pass/pendulum.yaml", {{"joint1", kPi}}},
      {"assets/problems/cart_pole_swingup.yaml", {{"hinge", 0.0}}},
      {"assets/problems/offset_pendulum_swingup.yaml", {{"joint1", kPi}, {"joint2", 0.0}}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    Solved s = solve(c.file);
    ASSERT_TRUE(s.converged);
    const auto r = box2d::replayProblem(s.built, *s.solver);
    ASSERT_TRUE(r.closedLoop.finite);
    const Model& m = *s.built.model;
    const VectorX& xT = r.closedLoop.xs.back();
    for (const auto& [joint, up] : c.upright) {
      const int iq = m.joints[static_cast<std::size_t>(m.getJointId(joint))].idx_q;
      EXPECT_LT(std::abs(wrapped(s.solver->xs().back()[iq] - up)), 0.02) << joint << ": the plan is not upright";
      EXPECT_LT(std::abs(wrapped(xT[iq] - up)), 0.1) << joint << ": Box2D's closed loop is not upright";
    }
    EXPECT_LT(r.closedLoop.finalJointError, 0.1);
    EXPECT_TRUE(std::isfinite(r.openLoop.maxJointError));
    EXPECT_LT(r.closedLoop.maxJointError, r.openLoop.maxJointError + 1e-12);
  }
}

TEST(Box2DReplay, TheHopReachesItsPlannedApexClosedLoop) {
  // The planar hopper pushes off and flies: Box2D's apex of the root (closed loop, unilateral
  // contact with friction) within 10 % of the planned rise above the start.
  Solved s = solve("assets/problems/hopper_hop.yaml");
  ASSERT_TRUE(s.converged);
  const auto r = box2d::replayProblem(s.built, *s.solver);
  ASSERT_TRUE(r.closedLoop.finite);
  const double z0 = s.solver->xs().front()[1];
  double planned = -1e9, replayed = -1e9;
  for (const auto& x : s.solver->xs()) planned = std::max(planned, x[1]);
  for (const auto& x : r.closedLoop.xs) replayed = std::max(replayed, x[1]);
  ASSERT_GT(planned - z0, 0.02) << "the plan must hop";
  EXPECT_NEAR(replayed - z0, planned - z0, 0.1 * (planned - z0));
  // Box2D's unilateral contact carries the stance and lets go in flight, as planned
  const auto& running = s.built.problem->runningModels();
  std::size_t stance = 0;
  while (stance < running.size() && s.built.spec.phases[0].knots > static_cast<int>(stance)) ++stance;
  for (std::size_t k = 0; k + 3 < stance; ++k) EXPECT_TRUE(r.closedLoop.touching[k][0]) << "knot " << k;
  for (std::size_t k = stance + 3; k < running.size(); ++k) EXPECT_FALSE(r.closedLoop.touching[k][0]) << "knot " << k;
  EXPECT_LT(r.closedLoop.maxForceError, 20.0) << "Box2D's stance force follows ours (N)";
  // a physically valid example: our planned forces unilateral and inside the true friction cone
  // (μ = 0.8 of the file's friction_cone cost; a soft cost, so 1e-6 N of slack)
  const auto traj = box2d::trajectoryFor(s.built, *s.solver);
  int stanceKnots = 0;
  for (std::size_t k = 0; k < traj.forces.size(); ++k) {
    const Vector3& f = traj.forces[k][0];
    if (!f.allFinite()) continue;
    ++stanceKnots;
    EXPECT_GT(f.z(), 0.0) << "knot " << k;
    EXPECT_LE(std::abs(f.x()), 0.8 * f.z() + 1e-6) << "knot " << k << ": " << f.transpose();
  }
  EXPECT_EQ(stanceKnots, s.built.spec.phases[0].knots);
}

TEST(Box2DReplay, MirrorOptionsFollowTheProblem) {
  const auto pend = mp::loadProblem((sourceDir() / "lessons/02-backward-pass/pendulum.yaml").string());
  const auto o = box2d::mirrorOptionsFor(pend);
  EXPECT_FALSE(o.ground) << "a fixed pendulum hangs below z = 0: no ground";
  EXPECT_TRUE(o.contacts.empty());
  EXPECT_EQ(o.actuation.rows(), 1);
  const auto hop = mp::loadProblem((sourceDir() / "assets/problems/hopper_hop.yaml").string());
  const auto h = box2d::mirrorOptionsFor(hop);
  EXPECT_TRUE(h.ground);
  ASSERT_FALSE(h.contacts.empty());
  for (const auto& c : h.contacts) EXPECT_LE(c.mu, 1.0) << c.frame << ": a physical μ";
  EXPECT_EQ(h.actuation.cols(), 3) << "the root is unactuated";
  // not planar: a clear error naming the joint
  const auto arm = mp::loadProblem((sourceDir() / "assets/problems/arm_reach.yaml").string());
  try {
    (void)box2d::mirrorOptionsFor(arm);
    FAIL() << "the arm is not planar";
  } catch (const box2d::MirrorError& e) {
    EXPECT_NE(std::string(e.what()).find("not planar"), std::string::npos) << e.what();
  }
}

/// A one-step lesson on the pendulum problem with the given checks.
mp::Lesson pendulumLesson(const std::string& checks, const std::string& problem = "pendulum.yaml") {
  const std::string yaml = "id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: " + problem +
                           "\n    checks:\n" + checks;
  return mp::loadLessonString(yaml, (sourceDir() / "lessons/02-backward-pass").string(), "t.yaml");
}

TEST(Box2DReplay, CheckBox2dAgreesPassesAndItsFixtureFails) {
  box2d::registerChecks();
  const mp::Lesson L = pendulumLesson(
      "      - {kind: box2d_agrees, replay: closed_loop, joint: 0.1, frame: 0.1}\n"
      "      - {kind: box2d_agrees, replay: open_loop, joint: 0.001}\n"     // the fixture: fails
      "      - {kind: box2d_agrees, replay: closed_loop, force: 1.0}\n"     // no contacts: fails
      "      - {kind: box2d_agrees}\n"                                     // no tolerance: fails
      "      - {kind: box2d_agrees, replay: sideways, joint: 1}\n");       // bad replay: fails
  const mp::StepResult r = mp::runStep(L, L.steps[0]);
  ASSERT_EQ(r.checks.size(), 5u);
  EXPECT_TRUE(r.checks[0].passed) << r.checks[0].detail;
  EXPECT_LE(r.checks[0].measured, 1.0);
  EXPECT_FALSE(r.checks[1].passed) << r.checks[1].detail;
  EXPECT_GT(r.checks[1].measured, 1.0);
  EXPECT_NE(r.checks[1].detail.find("open_loop"), std::string::npos) << r.checks[1].detail;
  EXPECT_FALSE(r.checks[2].passed);
  EXPECT_NE(r.checks[2].detail.find("nothing to compare"), std::string::npos) << r.checks[2].detail;
  EXPECT_FALSE(r.checks[3].passed);
  EXPECT_NE(r.checks[3].detail.find("tolerance"), std::string::npos) << r.checks[3].detail;
  EXPECT_FALSE(r.checks[4].passed);
  EXPECT_NE(r.checks[4].detail.find("open_loop or closed_loop"), std::string::npos) << r.checks[4].detail;
  // an unknown argument is refused when the lesson loads, with its key
  EXPECT_THROW(pendulumLesson("      - {kind: box2d_agrees, joints: 0.1}\n"), mp::LessonError);
}

TEST(Box2DReplay, CheckBox2dAgreesOnAModelThatIsNotPlanarFailsWithTheReason) {
  box2d::registerChecks();
  const mp::Lesson L = pendulumLesson("      - {kind: box2d_agrees, joint: 0.1}\n",
                                      "../../assets/problems/arm_reach.yaml");
  const mp::StepResult r = mp::runStep(L, L.steps[0]);
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_FALSE(r.checks[0].passed);
  EXPECT_NE(r.checks[0].detail.find("not planar"), std::string::npos) << r.checks[0].detail;
}

}  // namespace
}  // namespace mcop::test
