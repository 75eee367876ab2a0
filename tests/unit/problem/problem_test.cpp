// Problem files (lib/problem): the example of issue 4, the built problem against a hand-built one,
// and the error messages (key path + line) of bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mcop/multibody/configuration.hpp"
#include "mcop/multibody/urdf.hpp"
#include "mcop/algorithms/com.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/impulse.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/residual.hpp"
#include "mcop/problem/problem.hpp"
#include "test_support.hpp"

using namespace mcop;
using namespace mcop::problem;

namespace {

std::string problemsDir() { return (test::sourceDir() / "assets" / "problems").string(); }
std::string arm7() { return test::assetPath("arm7.urdf").string(); }
std::string arm7Srdf() { return test::assetPath("arm7.srdf").string(); }

/// A minimal valid file body for the error tests (robot given by absolute path).
std::string header() {
  return "robot: {urdf: " + arm7() + ", srdf: " + arm7Srdf() + "}\n"  // line 1
         "horizon: {knots: 10, dt: 0.01}\n";                            // line 2
}

BuiltProblem buildString(const std::string& yaml) {
  return buildProblem(parseProblemString(yaml, problemsDir()));
}

/// Expects a ProblemError with this key and line whose message contains `part`.
void expectError(const std::string& yaml, const std::string& key, int line, const std::string& part) {
  try {
    buildString(yaml);
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const ProblemError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ProblemFile, ParsesTheExampleOfTheIssue) {
  const ProblemSpec s = parseProblem(problemsDir() + "/arm_reach.yaml");
  EXPECT_EQ(s.robot.root, "fixed");
  EXPECT_EQ(s.robot.urdf, test::assetPath("arm7.urdf").lexically_normal().string());
  EXPECT_EQ(s.horizon.knots, 100);
  EXPECT_DOUBLE_EQ(s.horizon.dt, 0.01);
  EXPECT_EQ(s.horizon.integrator, "euler");
  EXPECT_EQ(s.initialState.qName, "neutral");
  ASSERT_EQ(s.phases.size(), 1u);
  EXPECT_EQ(s.phases[0].knots, 100);
  EXPECT_EQ(s.phases[0].dynamics, "free");
  ASSERT_EQ(s.costs.size(), 4u);
  EXPECT_EQ(s.costs[0].type, "frame_translation");
  EXPECT_EQ(s.costs[0].frame, "tool");
  EXPECT_EQ(s.costs[3].stage, "terminal");
  EXPECT_DOUBLE_EQ(s.costs[3].weight, 1000.0);
  EXPECT_EQ(s.costs[2].where.line, 11);
  EXPECT_EQ(s.solver.name, "fddp");
  EXPECT_EQ(s.solver.maxIterations, 100);
  EXPECT_EQ(s.solver.initialGuess, "rollout");
  ASSERT_EQ(s.outputFrames.size(), 1u);
  EXPECT_EQ(s.outputFrames[0], "tool");
}

TEST(ProblemFile, BuiltSizesAndGuess) {
  const BuiltProblem b = loadProblem(problemsDir() + "/arm_reach.yaml");
  EXPECT_EQ(b.problem->T(), 100);
  EXPECT_EQ(b.model->nq, 7);
  EXPECT_EQ(b.problem->terminalModel()->state().nx(), 14);
  EXPECT_EQ(b.problem->terminalModel()->state().ndx(), 14);
  EXPECT_EQ(b.problem->runningModels()[0]->nu(), 7);
  EXPECT_DOUBLE_EQ(b.problem->runningModels()[0]->dt(), 0.01);
  ASSERT_EQ(b.xs0.size(), 101u);
  ASSERT_EQ(b.us0.size(), 100u);
  EXPECT_TRUE(b.xs0[0].isApprox(b.problem->x0()));
  // rollout: the guess has no gaps
  auto p = b.problem;
  p->calc(b.xs0, b.us0);
  for (int k = 0; k < p->T(); ++k) EXPECT_TRUE(p->runningDatas()[k]->xnext.isApprox(b.xs0[k + 1]));
  EXPECT_EQ(framePositions(*b.model, "tool", b.xs0).size(), 101u);
}

TEST(ProblemFile, CostEqualsAHandBuiltProblem) {
  const BuiltProblem b = loadProblem(problemsDir() + "/arm_reach.yaml");
  auto model = std::make_shared<const Model>(buildModelFromUrdf(arm7()));
  auto state = std::make_shared<ocp::StateMultibody>(model);
  const ocp::Actuation act = ocp::Actuation::floatingBase(*model);
  VectorX x0 = VectorX::Zero(model->nq + model->nv);
  x0.head(model->nq) = neutral(*model);
  const int tool = model->getFrameId("tool");
  const Vector3 target(0.4, 0.0, 0.4);
  auto running = std::make_shared<ocp::CostSum>(state, act.nu());
  running->add("reach", std::make_shared<ocp::ResidualFrameTranslation>(state, tool, target, act.nu()), 1.0);
  running->add("xreg", std::make_shared<ocp::ResidualState>(state, x0, act.nu()), 0.1);
  running->add("ureg", std::make_shared<ocp::ResidualControl>(state, VectorX::Zero(act.nu())), 0.1);
  auto terminal = std::make_shared<ocp::CostSum>(state, act.nu());
  terminal->add("reach", std::make_shared<ocp::ResidualFrameTranslation>(state, tool, target, act.nu()), 1000.0);
  auto rm = std::make_shared<ocp::IntegratedActionEuler>(
      std::make_shared<ocp::DiffActionFreeFwd>(state, act, running), 0.01);
  auto tm = std::make_shared<ocp::IntegratedActionEuler>(
      std::make_shared<ocp::DiffActionFreeFwd>(state, act, terminal), 0.0);
  ocp::ShootingProblem hand(x0, std::vector<std::shared_ptr<ocp::ActionModel>>(100, rm), tm);

  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<VectorX> xs(101), us(100);
  for (auto& x : xs) {
    x.resize(14);
    x.head(7) = randomConfiguration(*model, rng);
    for (int i = 7; i < 14; ++i) x[i] = n(rng);
  }
  for (auto& u : us) u = VectorX::NullaryExpr(7, [&] { return n(rng); });
  const double ours = b.problem->calc(xs, us);
  const double ref = hand.calc(xs, us);
  EXPECT_NEAR(ours, ref, 1e-12 * std::abs(ref));
  EXPECT_GT(ref, 0.0);
}

TEST(ProblemFile, PostureWeightsPhasesAndContacts) {
  const BuiltProblem b = buildString(header() +
      "initial_state: {q: arm_up}\n"
      "phases:\n"
      "  - {knots: 4, costs: [{type: state, reference: arm_up, weights: [1,1,1,1,1,1,1, 2,2,2,2,2,2,2]}]}\n"
      "  - {knots: 6}\n"
      "costs:\n"
      "  - {type: control, reference: [0,0,0,0,0,0,0]}\n"
      "  - {type: state, stage: terminal}\n"
      "solver: {initial_guess: quasi_static, regularization: 0.001, stop: 1e-8}\n");
  EXPECT_EQ(b.problem->T(), 10);
  EXPECT_EQ(b.solver.initialGuess, "quasi_static");
  EXPECT_DOUBLE_EQ(b.solver.regularization, 1e-3);
  EXPECT_DOUBLE_EQ(b.solver.stop, 1e-8);
  const auto* m0 = dynamic_cast<const ocp::IntegratedActionEuler*>(b.problem->runningModels()[0].get());
  const auto* m9 = dynamic_cast<const ocp::IntegratedActionEuler*>(b.problem->runningModels()[9].get());
  ASSERT_TRUE(m0 && m9);
  EXPECT_EQ(m0->differential().costs().terms().size(), 2u);
  EXPECT_EQ(m9->differential().costs().terms().size(), 1u);
  for (const auto& x : b.xs0) EXPECT_TRUE(x.isApprox(b.problem->x0()));
}

// Contact dynamics, the unactuated free root, and Baumgarte gains that reach the contact they
// are written on (and only that one).
TEST(ProblemFile, ContactPhaseBuildsContactDynamics) {
  const std::string quad = test::assetPath("quadruped.urdf").string();
  const BuiltProblem b = buildString(
      "robot: {urdf: " + quad + ", root: free}\n"
      "horizon: {knots: 3, dt: 0.01}\n"
      "phases:\n"
      "  - {knots: 3, dynamics: contact, contacts: [{frame: FL_FOOT, type: 3d, gains: [4, 50]},\n"
      "                                            {frame: FR_FOOT}]}\n");
  const auto* m = dynamic_cast<const ocp::IntegratedActionEuler*>(b.problem->runningModels()[0].get());
  ASSERT_TRUE(m);
  const auto* contact = dynamic_cast<const ocp::DiffActionContactFwd*>(&m->differential());
  ASSERT_NE(contact, nullptr);
  EXPECT_EQ(m->nu(), b.model->nv - 6);  // the free root is unactuated by default
  ASSERT_EQ(contact->contacts().size(), 2u);
  EXPECT_EQ(contact->contacts()[0].kp, 4.0);
  EXPECT_EQ(contact->contacts()[0].kd, 50.0);
  EXPECT_EQ(contact->contacts()[1].kp, 0.0);  // no gains unless asked
  EXPECT_EQ(contact->contacts()[1].kd, 0.0);
}

TEST(ProblemFileErrors, KeyAndLine) {
  expectError(header() + "costs:\n  - {type: state}\n  - {type: control}\n"
              "  - {type: frame_translation, frame: tol, target: [0, 0, 1]}\n",
              "costs[2].frame", 6, "no frame 'tol' in arm7.urdf");
  expectError(header() + "costs:\n  - {type: stat}\n", "costs[0].type", 4, "'stat' is not one of");
  expectError(header() + "costs:\n  - {type: state, wieght: 2}\n", "costs[0].wieght", 4, "unknown key");
  expectError(header() + "solvr: {name: ddp}\n", "solvr", 3, "unknown key");
  expectError(header() + "costs:\n  - {type: state, weight: .nan}\n", "costs[0].weight", 4, "finite");
  expectError(header() + "costs:\n  - {type: state, weight: .inf}\n", "costs[0].weight", 4, "finite");
  expectError(header() + "costs:\n  - {type: state, weight: heavy}\n", "costs[0].weight", 4, "expected a number");
  expectError("robot: {urdf: " + arm7() + "}\nhorizon: {knots: 10, dt: 0}\n", "horizon.dt", 2, "> 0");
  expectError("robot: {urdf: " + arm7() + "}\nhorizon: {knots: 10, dt: -0.1}\n", "horizon.dt", 2, "> 0");
  expectError("robot: {urdf: " + arm7() + "}\nhorizon: {knots: 0, dt: 0.01}\n", "horizon.knots", 2, "between 1 and 100000");
  expectError("robot: {urdf: " + arm7() + "}\nhorizon: {knots: 1000000, dt: 0.01}\n", "horizon.knots", 2, "between 1 and 100000");
  expectError("robot: {urdf: " + arm7() + "}\nhorizon: {knots: 2.5, dt: 0.01}\n", "horizon.knots", 2, "whole number");
  expectError(header() + "phases:\n  - {knots: 4}\n  - {knots: 5}\n", "horizon.knots", 2, "add up to 9");
  expectError(header() + "initial_state: {q: crouch}\n", "initial_state.q", 3, "no posture 'crouch' in arm7.srdf");
  expectError("robot: {urdf: " + arm7() + "}\nhorizon: {knots: 10, dt: 0.01}\ninitial_state: {q: arm_up}\n",
              "initial_state.q", 3, "needs robot.srdf");
  expectError(header() + "costs:\n  - {type: state, reference: crouch}\n", "costs[0].reference", 4, "no posture 'crouch'");
  expectError(header() + "costs:\n  - {type: control, stage: terminal}\n", "costs[0].stage", 4, "cannot be terminal");
  expectError(header() + "costs:\n  - {type: control, weights: [1, 2]}\n", "costs[0].weights", 4, "expected 7 weights");
  expectError(header() + "initial_state: {q: [0, 0]}\n", "initial_state.q", 3, "nq = 7");
  expectError(header() + "output: {frames: [tol]}\n", "output.frames[0]", 3, "no frame 'tol'");
  expectError(header() + "horizon2: 3\n", "horizon2", 3, "unknown key");
  expectError("robot: {urdf: " + arm7() + "}\nhorizon: {knots: 10, dt: 0.01, integrator: rk5}\n",
              "horizon.integrator", 2, "not one of");
  expectError("robot: {urdf: nowhere.urdf}\nhorizon: {knots: 10, dt: 0.01}\n", "robot.urdf", 1, "no file");
  expectError("horizon: {knots: 10, dt: 0.01}\n", "robot", 1, "missing");
  expectError(header() + "phases:\n  - {knots: 10, dynamics: contact}\n", "phases[0].contacts", 4, "at least one contact");
  expectError(header() + "solver: {name: ilqr}\n", "solver.name", 3, "not one of");
  const std::string quadPhase = "robot: {urdf: " + test::assetPath("quadruped.urdf").string() +
                                ", root: free}\nhorizon: {knots: 2, dt: 0.01}\nphases:\n"
                                "  - {knots: 2, dynamics: contact, contacts: [{frame: FL_FOOT, gains: ";
  expectError(quadPhase + "[-1, 0]}]}\n", "phases[0].contacts[0].gains", 4, "≥ 0");
  expectError(quadPhase + "[50]}]}\n", "phases[0].contacts[0].gains", 4, "expected 2 numbers");
  expectError(quadPhase + "[0, .nan]}]}\n", "phases[0].contacts[0].gains[1]", 4, "finite");
  expectError(header() + "costs: [\n", "", 4, "YAML syntax error");
  expectError(header() + "robot: {urdf: x}\n", "robot", 3, "key given twice");
}

TEST(ProblemFile, ImpulseKnotWhereAPhaseAddsAContact) {
  const std::string quad = test::assetPath("quadruped.urdf").string();
  const std::string body = "robot: {urdf: " + quad + ", root: free}\n"
                           "horizon: {knots: 4, dt: 0.01}\n"
                           "phases:\n"
                           "  - {knots: 2, dynamics: contact, contacts: [{frame: FL_FOOT}]}\n"
                           "  - {knots: 2, dynamics: contact, contacts: [{frame: FL_FOOT}, {frame: FR_FOOT}], impulse: ";
  // auto: one extra impulse knot (nu 0) before the phase that makes contact with FR_FOOT.
  const auto withImpulse = buildString(body + "auto}\n");
  ASSERT_EQ(withImpulse.problem->T(), 5);
  const auto& models = withImpulse.problem->runningModels();
  EXPECT_EQ(models[2]->name(), "impulse");
  EXPECT_EQ(models[2]->nu(), 0);
  EXPECT_EQ(withImpulse.us0[2].size(), 0);
  EXPECT_EQ(models[1]->name(), "euler");
  // none: no impulse knot.
  EXPECT_EQ(buildString(body + "none}\n").problem->T(), 4);
}

TEST(ProblemFile, Rk4Integrator) {
  const auto b = buildString("robot: {urdf: " + arm7() + "}\nhorizon: {knots: 10, dt: 0.01, integrator: rk4}\n");
  ASSERT_EQ(b.problem->T(), 10);
  EXPECT_EQ(b.problem->runningModels()[0]->name(), "rk4");
}

namespace {

std::string fourBar(const std::string& loops) {
  return "robot:\n  urdf: " + test::assetPath("four_bar.urdf").string() + "\n  loops: " + loops + "\n" +  // lines 1-3
         "horizon: {knots: 10, dt: 0.01}\n";                                                               // line 4
}

TEST(ProblemFile, LoopClosuresAndDampingAreReadAndChecked) {
  const BuiltProblem b = buildString(fourBar("[{frames: [coupler_end, rocker_end], type: planar, gains: [10, 2]}]"));
  // A loop makes every knot constrained: contact (KKT) dynamics with the loop as its only row pair.
  const auto* e = dynamic_cast<const ocp::IntegratedActionEuler*>(b.problem->runningModels()[0].get());
  ASSERT_NE(e, nullptr);
  const auto* c = dynamic_cast<const ocp::DiffActionContactFwd*>(&e->differential());
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->contacts().size(), 1u);
  EXPECT_TRUE(c->contacts()[0].isLoop());
  EXPECT_EQ(c->contacts()[0].frame2Name, "rocker_end");
  EXPECT_EQ(c->contacts()[0].kp, 10.0);
  expectError(fourBar("[{frames: [coupler_end]}]"), "robot.loops[0].frames", 3, "two frames");
  expectError(fourBar("[{frames: [coupler_end, rocker_tip]}]"), "robot.loops[0].frames", 3, "rocker_tip");
  expectError(fourBar("[{frames: [coupler_end, coupler]}]"), "robot.loops[0].frames", 3, "one body");
  expectError(fourBar("[{frames: [coupler_end, rocker_end], type: 6d}]"), "robot.loops[0].type", 3, "not one of");
  expectError(fourBar("[{frames: [coupler_end, rocker_end], gains: [-1, 0]}]"), "robot.loops[0].gains", 3, "≥ 0");
  expectError(fourBar("[{frames: [coupler_end, rocker_end], spring: 3}]"), "robot.loops[0].spring", 3, "unknown key");
  expectError(fourBar("{frames: [coupler_end, rocker_end]}"), "robot.loops", 3, "list");
  const std::string hop = "robot: {urdf: " + test::assetPath("planar_hopper.urdf").string() + ", root: planar}\n"
                          "horizon: {knots: 10, dt: 0.01}\n"
                          "phases:\n  - {knots: 10, dynamics: contact, contacts: [{frame: heel, type: planar}], damping: ";
  const BuiltProblem d = buildString(hop + "1.0e-6}\n");
  const auto* de = dynamic_cast<const ocp::IntegratedActionEuler*>(d.problem->runningModels()[0].get());
  ASSERT_NE(de, nullptr);
  EXPECT_EQ(dynamic_cast<const ocp::DiffActionContactFwd&>(de->differential()).damping(), 1e-6);
  expectError(hop + "-1}\n", "phases[0].damping", 4, "[0, 1]");
  expectError(hop + "2}\n", "phases[0].damping", 4, "[0, 1]");
}

}  // namespace

namespace {

std::string biped(const std::string& gait, int knots) {
  return "robot: {urdf: " + test::assetPath("planar_walker.urdf").string() + ", root: planar}\n" +  // line 1
         "horizon: {knots: " + std::to_string(knots) + ", dt: 0.01}\n" +                              // line 2
         "initial_state: {q: [0, 0.814269, 1, 0, -0.3, 0.6, -0.3, -0.3, 0.6, -0.3]}\n" +            // line 3
         "gait:\n"                                                                                    // line 4
         "  feet:\n"                                                                                  // line 5
         "    - {name: left, frames: [left_heel, left_toe]}\n"                                        // line 6
         "    - {name: right, frames: [right_heel, right_toe]}\n" +                                   // line 7
         gait;
}

TEST(ProblemGait, ExpandsIntoPhasesWithArcsTouchDownsAndImpulses) {
  const ProblemSpec s = expandGait(parseProblemString(
      biped("  sequence: [{knots: 3}, {swing: [left], knots: 4, length: 0.2, height: 0.1}, {knots: 2}]\n"
            "  mu: 0.5\n  damping: 1.0e-6\n", 9),
      problemsDir()));
  EXPECT_FALSE(s.gait);
  // support (3 knots) · 4 one-knot swing phases · touch-down knot · support (1 knot)
  ASSERT_EQ(s.phases.size(), 7u);
  EXPECT_EQ(s.phases[0].knots, 3);
  EXPECT_EQ(s.phases[0].contacts.size(), 4u);
  EXPECT_EQ(s.phases[0].damping, 1e-6);
  EXPECT_EQ(s.phases[1].contacts.size(), 2u);  // the right foot only
  EXPECT_EQ(s.phases[1].contacts[0].frame, "right_heel");
  // swing knot k of 4: the arc's target p0 + s L x̂ + 4 H s (1 − s) ẑ, s = k / 4 (heel at x = −0.06)
  const auto target = [&](std::size_t phase, const std::string& frame) {
    for (const auto& c : s.phases[phase].costs)
      if (c.type == "frame_translation" && c.frame == frame) return c.target;
    ADD_FAILURE() << "no target for " << frame << " in phase " << phase;
    return std::vector<double>{};
  };
  const auto heel2 = target(3, "left_heel");  // k = 2: s = 1/2, at the top of the arc
  ASSERT_EQ(heel2.size(), 3u);
  EXPECT_NEAR(heel2[0], -0.06 + 0.1, 1e-9);
  EXPECT_NEAR(heel2[2], 0.1, 1e-6);  // (the sole starts 2e-7 m below z = 0: q is rounded)
  // the touch-down knot holds all four points again (an impulse knot comes before it) and puts the
  // left foot where its step ends
  EXPECT_EQ(s.phases[5].knots, 1);
  EXPECT_EQ(s.phases[5].contacts.size(), 4u);
  EXPECT_NEAR(target(5, "left_toe")[0], 0.16 + 0.2, 1e-9);
  EXPECT_NEAR(target(5, "left_toe")[2], 0.0, 1e-6);
  // a friction cone on every stance point of every phase
  int cones = 0;
  for (const auto& c : s.phases[1].costs) cones += c.type == "friction_cone";
  EXPECT_EQ(cones, 2);
  // built: 9 knots + the impulse knot at touch-down
  const BuiltProblem b = buildProblem(s);
  EXPECT_EQ(b.problem->T(), 10);
  // the YAML written back parses into the same phases
  const ProblemSpec back = parseProblemString(problemYaml(s), problemsDir());
  ASSERT_EQ(back.phases.size(), s.phases.size());
  EXPECT_EQ(back.phases[3].costs.size(), s.phases[3].costs.size());
}

TEST(ProblemGait, NamedGaitsAndErrors) {
  const ProblemSpec w = parseProblemString(
      biped("  name: walk\n  steps: 2\n  step_knots: 5\n  support_knots: 2\n  step_length: 0.1\n", 16), problemsDir());
  ASSERT_TRUE(w.gait);
  ASSERT_EQ(w.gait->sequence.size(), 5u);  // support, swing left, support, swing right, support
  EXPECT_EQ(w.gait->sequence[1].swing, std::vector<std::string>{"left"});
  EXPECT_EQ(w.gait->sequence[3].swing, std::vector<std::string>{"right"});
  expectError(biped("  name: walk\n  steps: 2\n  step_knots: 5\n  support_knots: 2\n  step_length: 0.1\n", 17),
              "horizon.knots", 2, "add up to 16");
  expectError(biped("  name: trot\n  steps: 2\n  step_knots: 5\n  support_knots: 2\n  step_length: 0.1\n", 16),
              "gait.name", 8, "four feet");
  expectError(biped("  sequence: [{knots: 4, swing: [middle]}]\n", 4), "gait.sequence[0].swing", 8, "no foot 'middle'");
  expectError(biped("  sequence: [{knots: 4, length: 0.1}]\n", 4), "gait.sequence[0]", 8, "belong to a swing");
  expectError(biped("  sequence: [{knots: 4}]\n  name: walk\n", 4), "gait", 5, "either a sequence");
  expectError(biped("  sequence: [{knots: 4}]\n  com_weights: [1, 1]\n", 4), "gait.com_weights", 9, "3");
  expectError(biped("  sequence: [{knots: 4}]\n  com_weights: [1, -1, 1]\n", 4), "gait.com_weights", 9, "[0, 1e12]");
  expectError(biped("  sequence: [{knots: 4, swing: [left]}]\n", 4), "gait.sequence", 5, "ends in a swing");
  expectError(biped("  sequence: [{knots: 4}]\nphases: [{knots: 4}]\n", 4), "gait", 5, "not both");
  expectError(biped("  sequence: [{knots: 4}]\n", 4).replace(biped("", 4).find("left_toe"), 8, "left_tip"),
              "gait.feet[0].frames", 6, "left_tip");
}

// com_weight: a com_position cost at every knot whose target is the CoM of x0 moved along x by the
// mean displacement of the feet's frames (a swinging frame interpolated), free sideways; in a flight
// lifted by the arc. impulse_weight: ‖Λ‖² of each landing frame at its touch-down (stage: impulse).
// Both written back by --expand's YAML and parsed again; horizon.knots may be left to the gait.
TEST(ProblemGait, TheCentreOfMassFollowsTheFeetAndLandingsAreSoft) {
  std::string text = biped("  sequence: [{knots: 3}, {swing: [left], knots: 4, length: 0.2, height: 0.1}, {knots: 2}]\n"
                           "  com_weight: 100\n  impulse_weight: 5\n  damping: 1.0e-6\n", 9);
  const ProblemSpec s = expandGait(parseProblemString(text, problemsDir()));
  const BuiltProblem b0 = buildProblem(parseProblemString(text, problemsDir()));
  Data d(*b0.model);
  const Vector3 c0 = centerOfMass(*b0.model, d, b0.xs0[0].head(b0.model->nq));
  const auto com = [&](std::size_t phase) {
    for (const auto& c : s.phases[phase].costs)
      if (c.type == "com_position") {
        EXPECT_EQ(c.weight, 100.0);
        EXPECT_EQ(c.weights, (std::vector<double>{1.0, 0.0, 1.0}));
        return c.target;
      }
    ADD_FAILURE() << "no com_position in phase " << phase;
    return std::vector<double>{0, 0, 0};
  };
  ASSERT_EQ(s.phases.size(), 7u);
  // four frames (two per foot), two of them swing 0.2 m: the mean moves by 0.1 over the swing
  EXPECT_NEAR(com(0)[0], c0.x(), 1e-12);
  EXPECT_NEAR(com(3)[0], c0.x() + 0.5 * 0.1, 1e-12);  // swing knot 2 of 4
  EXPECT_NEAR(com(3)[2], c0.z(), 1e-12);              // not a flight: no lift
  EXPECT_NEAR(com(5)[0], c0.x() + 0.1, 1e-12);        // landed
  EXPECT_NEAR(com(6)[0], c0.x() + 0.1, 1e-12);
  int landing = 0;
  for (const auto& c : s.phases[5].costs)
    if (c.type == "contact_force" && c.stage == "impulse") {
      ++landing;
      EXPECT_EQ(c.weight, 5.0);
      EXPECT_EQ(c.frame.rfind("left_", 0), 0u) << c.frame;  // the landing foot only
    }
  EXPECT_EQ(landing, 2);
  for (std::size_t i = 0; i < 5; ++i)
    for (const auto& c : s.phases[i].costs) EXPECT_NE(c.stage, "impulse") << "phase " << i;
  // the expanded file says the same, and solving it is solving the gait
  const ProblemSpec back = parseProblemString(problemYaml(s), problemsDir());
  ASSERT_EQ(back.phases.size(), s.phases.size());
  EXPECT_EQ(back.phases[5].costs.size(), s.phases[5].costs.size());
  const BuiltProblem b = buildProblem(back);
  EXPECT_EQ(b.problem->T(), 10);
  // the impulse knot (after the 3 support and 4 swing knots) costs more by the landing term (heel
  // and toe of a flat foot are dependent rows: the gait's damping keeps the impact solvable)
  std::string hard = text;
  hard.replace(hard.find("  impulse_weight: 5\n"), 20, "");
  const BuiltProblem h = buildProblem(parseProblemString(hard, problemsDir()));
  const auto& soft = *b.problem->runningModels()[7];
  ASSERT_NE(dynamic_cast<const ocp::ActionModelImpulse*>(&soft), nullptr);
  auto ds = soft.createData();
  auto dh = h.problem->runningModels()[7]->createData();
  VectorX x = b.xs0[7];
  x.tail(b.model->nv).setConstant(-0.5);  // falling: the impact has an impulse
  const VectorX none(0);
  soft.calc(*ds, x, none);
  h.problem->runningModels()[7]->calc(*dh, x, none);
  EXPECT_GT(ds->cost, dh->cost + 1e-6);

  // horizon.knots from the gait: the same problem without it
  std::string noKnots = text;
  noKnots.replace(noKnots.find("knots: 9, "), 10, "");
  EXPECT_EQ(parseProblemString(noKnots, problemsDir()).horizon.knots, 9);
  // and a flight (every foot swings) lifts the CoM target by the arc
  const ProblemSpec j = expandGait(parseProblemString(
      biped("  sequence: [{knots: 2}, {swing: [left, right], knots: 4, length: 0.1, height: 0.05}, {knots: 2}]\n"
            "  com_weight: 1\n", 8),
      problemsDir()));
  bool lifted = false;
  for (const auto& p : j.phases)
    for (const auto& c : p.costs)
      if (c.type == "com_position" && p.contacts.empty() && std::abs(c.target[2] - c0.z() - 0.05) < 1e-9) lifted = true;
  EXPECT_TRUE(lifted) << "no flight knot with its CoM target 0.05 m up (u = 1/2)";
  // com_weights weigh the CoM cost per axis (Crocoddyl's examples: all three), at every knot
  std::string tracked = text;
  tracked.replace(tracked.find("  com_weight: 100\n"), 18, "  com_weight: 100\n  com_weights: [2, 1, 0.5]\n");
  int weighed = 0;
  for (const auto& p : expandGait(parseProblemString(tracked, problemsDir())).phases)
    for (const auto& c : p.costs)
      if (c.type == "com_position") {
        EXPECT_EQ(c.weights, (std::vector<double>{2.0, 1.0, 0.5}));
        ++weighed;
      }
  EXPECT_EQ(weighed, 7);
}

// Soles: a 6d foot with half_lengths gets wrench_cone costs (friction, CoP, yaw) on every stance
// knot instead of friction_cone, and its touch-down impulse the same cone (the impulse knot's
// costs); half_lengths on a point foot are refused.
TEST(ProblemGait, SolesGetTheContactWrenchCone) {
  const std::string robot = "robot: {urdf: " + test::assetPath("humanoid.urdf").string() + ", srdf: " +
                            test::assetPath("humanoid.srdf").string() + ", root: free}\n" +
                            "horizon: {dt: 0.02}\ninitial_state: {q: half_sitting}\ngait:\n  feet:\n";
  const std::string feet = "    - {name: left, frames: [left_sole], type: 6d, half_lengths: [0.1, 0.05]}\n"
                           "    - {name: right, frames: [right_sole], type: 6d, half_lengths: [0.1, 0.05]}\n";
  const std::string walk = "  name: walk\n  steps: 1\n  step_knots: 4\n  support_knots: 2\n  step_length: 0.1\n  mu: 0.6\n";
  const ProblemSpec s = expandGait(parseProblemString(robot + feet + walk, problemsDir()));
  int wrench = 0, friction = 0;
  for (const auto& p : s.phases)
    for (const auto& c : p.costs) {
      if (c.type == "wrench_cone") {
        ++wrench;
        EXPECT_EQ(c.halfLengths, (std::vector<double>{0.1, 0.05}));
        EXPECT_EQ(c.mu, 0.6);
      }
      friction += c.type == "friction_cone";
    }
  EXPECT_EQ(friction, 0);
  EXPECT_GT(wrench, 0);
  const BuiltProblem b = buildProblem(s);
  bool impulseCone = false;
  for (const auto& m : b.problem->runningModels())
    if (const auto* im = dynamic_cast<const ocp::ActionModelImpulse*>(m.get()))
      for (const auto& t : im->costs().terms()) impulseCone = impulseCone || t.name.find("wrench_cone.impulse") != std::string::npos;
  EXPECT_TRUE(impulseCone) << "the touch-down impulse has no wrench cone";
  expectError(robot + "    - {name: left, frames: [left_sole], half_lengths: [0.1, 0.05]}\n" + walk,
              "gait.feet[0].half_lengths", 6, "6d foot");
  expectError(robot + "    - {name: left, frames: [left_sole], type: 6d, half_lengths: [0.1, 0]}\n" + walk,
              "gait.feet[0].half_lengths", 6, "(0, 10]");
}

// arc: smooth — the swing target p₀ + σ(s) L x̂ + 16 H s² (1 − s)² ẑ, σ = 3s² − 2s³: at the top
// (s = ½) as high as the parabola's, a quarter of the way along at s = 1/4 only 5/32 L forward and
// 9/16 H up; an unknown arc is refused.
TEST(ProblemGait, SmoothArcsLeaveAndLandWithoutVelocity) {
  const auto targetAt = [](const ProblemSpec& s, std::size_t phase) {
    for (const auto& c : s.phases[phase].costs)
      if (c.type == "frame_translation" && c.frame == "left_heel") return c.target;
    return std::vector<double>{};
  };
  const std::string seq = "  sequence: [{knots: 3}, {swing: [left], knots: 4, length: 0.2, height: 0.1}, {knots: 2}]\n";
  const ProblemSpec p = expandGait(parseProblemString(biped(seq, 9), problemsDir()));
  const ProblemSpec m = expandGait(parseProblemString(biped(seq + "  arc: smooth\n", 9), problemsDir()));
  // phase 1 + k is swing knot k (s = k / 4)
  ASSERT_EQ(targetAt(m, 3).size(), 3u);
  EXPECT_NEAR(targetAt(m, 3)[2], targetAt(p, 3)[2], 1e-12);                 // s = 1/2: the top
  EXPECT_NEAR(targetAt(m, 2)[0] - (-0.06), 5.0 / 32.0 * 0.2, 1e-9);         // s = 1/4
  EXPECT_NEAR(targetAt(m, 2)[2] - targetAt(m, 1)[2], 9.0 / 16.0 * 0.1, 1e-9);  // above s = 0
  EXPECT_NEAR(targetAt(p, 2)[2] - targetAt(p, 1)[2], 0.75 * 0.1, 1e-9);      // the parabola: 3/4 H
  expectError(biped(seq + "  arc: square\n", 9), "gait.arc", 9, "parabola");
}

TEST(ProblemCosts, ImpulseStageIsForTheContactCostsOfATouchDown) {
  const std::string robot = "robot: {urdf: " + test::assetPath("planar_hopper.urdf").string() + ", root: planar}\n";
  const std::string drop = robot +
                           "horizon: {dt: 0.01}\n"
                           "initial_state: {q: [0, 0.5, 1, 0, -0.3, 0.6, -0.3]}\n"
                           "phases:\n"
                           "  - {knots: 3}\n"
                           "  - knots: 3\n"
                           "    dynamics: contact\n"
                           "    contacts: [{frame: foot, type: planar}]\n"
                           "    costs: [{type: contact_force, frame: foot, stage: impulse, weight: 2}]\n";
  const BuiltProblem b = buildProblem(parseProblemString(drop, problemsDir()));
  EXPECT_EQ(b.spec.horizon.knots, 6);  // from the phases
  EXPECT_EQ(b.problem->T(), 7);
  expectError(robot + "horizon: {dt: 0.01}\n", "horizon.knots", 2, "required without phases or a gait");
  expectError(robot + "horizon: {knots: 3, dt: 0.01}\ncosts: [{type: state, stage: impulse}]\n", "costs[0].stage", 3,
              "only contact_force and friction_cone");
  expectError(robot + "horizon: {knots: 3, dt: 0.01}\ncosts: [{type: contact_force, frame: foot_contact, stage: impulse}]\n",
              "costs[0].stage", 3, "belongs to the phase");
  std::string standing = drop;
  standing.replace(standing.find("  - {knots: 3}\n"), 15, "");
  standing.replace(standing.find("knots: 3\n    dynamics"), 8, "knots: 6");
  expectError(standing, "phases[0].costs[0].stage", 8, "no impulse knot");
}

}  // namespace

// Found by fuzz_problem (tests/fuzz/corpus/problem/stray_comma.yaml): yaml-cpp 0.7's LoadAll never
// returns — and grows without bound — on a document that starts with a ','. loadYaml walks two
// documents at most and says what is wrong; the same text as a lesson file too.
TEST(ProblemFile, AStrayCommaIsAnErrorNotAnEndlessLoop) {
  for (const std::string text : {",", " ,", "# comment\n,", "\"x\"\n,", "--- ,"}) {
    try {
      parseProblemString(text, problemsDir());
      ADD_FAILURE() << "no error for '" << text << "'";
    } catch (const ProblemError& e) {
      EXPECT_NE(std::string(e.what()).find("stray ','"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parseProblemString("robot: {urdf: x}\n---\nhorizon: {}\n", problemsDir()), ProblemError);
}
