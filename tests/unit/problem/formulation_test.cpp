// The single formulation (problem.hpp, FormulationSpec): its keys and their errors, what it builds
// (forces among the controls, one model per contact knot, the augmented Lagrangian), that the solve
// ends physically consistent and at the hierarchical formulation's motion, the consistency
// measure against a drifting foot, and the round trip through problemYaml.
#include <gtest/gtest.h>

#include <string>

#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"
#include "mcop/ocp/state.hpp"
#include "mcop/problem/lesson.hpp"
#include "mcop/problem/problem.hpp"
#include "mcop/solvers/ddp.hpp"
#include "test_support.hpp"

using namespace mcop;
using namespace mcop::problem;

namespace {

std::string lessonFile() { return (test::sourceDir() / "lessons" / "08-formulations" / "hopper_squat.yaml").string(); }

ProblemSpec squat(const std::string& formulation) {
  ProblemSpec s = parseProblem(lessonFile());
  s.formulation.name = formulation;
  return s;
}

const ocp::DiffActionModel& differential(const ocp::ActionModel& m) {
  if (auto* e = dynamic_cast<const ocp::IntegratedActionEuler*>(&m)) return e->differential();
  return dynamic_cast<const ocp::IntegratedActionRK4&>(m).differential();
}

struct Solved {
  BuiltProblem b;
  std::vector<VectorX> xs, us;
  int iterations = 0, rounds = 0;
  bool converged = false;
};

Solved solve(const ProblemSpec& spec) {
  Solved r{buildProblem(spec), {}, {}};
  auto solver = makeSolver(r.b);
  solver->setThStop(r.b.solver.stop);
  r.converged = solver->solve(r.b.xs0, r.b.us0, r.b.solver.maxIterations, false, r.b.solver.regularization);
  r.xs = solver->xs();
  r.us = solver->us();
  r.iterations = solver->iter();
  r.rounds = solver->outerLoop() ? solver->outerLoop()->rounds() : 0;
  return r;
}

std::string hopperHeader() {
  return "robot: {urdf: " + test::assetPath("planar_hopper.urdf").string() + ", root: planar}\n"  // line 1
         "horizon: {knots: 4, dt: 0.02}\n"                                                       // line 2
         "initial_state: {q: [0, 0.963436306, 1, 0, -0.25331, 0.6, -0.34669]}\n"                  // line 3
         "formulation: single\n";                                                                // line 4
}

void expectError(const std::string& yaml, const std::string& key, const std::string& part) {
  try {
    buildProblem(parseProblemString(yaml, "/"));
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const ProblemError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Formulation, SingleBuildsForcesAmongTheControlsAndOneModelPerContactKnot) {
  const BuiltProblem h = buildProblem(squat("hierarchical"));
  const BuiltProblem s = buildProblem(squat("single"));
  EXPECT_FALSE(h.outer);
  ASSERT_TRUE(s.outer);
  const auto& rs = s.problem->runningModels();
  ASSERT_EQ(rs.size(), 40u);
  for (const auto& m : rs) {
    const auto* f = dynamic_cast<const ocp::DiffActionForcesFwd*>(&differential(*m));
    ASSERT_NE(f, nullptr) << "every contact knot decides its forces";
    EXPECT_EQ(m->nu(), 3 + 2) << "three torques and the planar foot's (f_x, f_z)";
    EXPECT_TRUE(std::isinf(m->uUpper()[4])) << "forces are not box-bounded";
  }
  EXPECT_NE(rs[0].get(), rs[1].get()) << "each knot has its own multiplier terms";
  EXPECT_EQ(h.problem->runningModels()[0].get(), h.problem->runningModels()[1].get());
  // the initial guess balances: torques and forces of the quasi-static solution (f_z = m g)
  EXPECT_NEAR(s.us0[0][4], 76.518, 0.05);
  EXPECT_EQ(heldPoints(s).size(), 40u);
  EXPECT_EQ(heldPoints(s)[7].size(), 1u);
}

TEST(Formulation, SingleEndsConsistentAndAtTheHierarchicalMotion) {
  const Solved h = solve(squat("hierarchical"));
  const Solved s = solve(squat("single"));
  ASSERT_TRUE(h.converged);
  ASSERT_TRUE(s.converged);
  EXPECT_EQ(h.rounds, 0);
  EXPECT_GE(s.rounds, 2) << "the augmented Lagrangian needed several rounds";
  EXPECT_LT(physicalConsistency(s.b, s.xs), 1e-4) << "single.tolerance";
  EXPECT_LT(physicalConsistency(h.b, h.xs), 1e-4) << "RK4's drift";
  const ocp::StateMultibody state(h.b.model);
  VectorX d(state.ndx());
  double worst = 0.0;
  for (std::size_t k = 0; k < h.xs.size(); ++k) {
    state.diff(h.xs[k], s.xs[k], d);
    worst = std::max(worst, d.head(6).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst, 0.05);
  // the single formulation's forces are its controls' tails, and they push (f_z > 0)
  for (const auto& u : s.us) EXPECT_GT(u[4], 0.0);
}

TEST(Formulation, ConsistencyMeasuresTheDriftOfAHeldPoint) {
  const BuiltProblem b = buildProblem(squat("hierarchical"));
  std::vector<VectorX> xs(41, b.problem->x0());
  EXPECT_EQ(physicalConsistency(b, xs), 0.0);
  xs[12][0] += 0.003;  // the root slides 3 mm at knot 12: so does the foot
  EXPECT_NEAR(physicalConsistency(b, xs), 0.003, 1e-12);
  xs[12][0] -= 0.003;
  xs[40][1] -= 0.002;  // the state after the last contact knot sinks 2 mm
  EXPECT_NEAR(physicalConsistency(b, xs), 0.002, 1e-12);
}

TEST(Formulation, OuterLoopResetsWithANewSolve) {
  BuiltProblem b = buildProblem(squat("single"));
  auto solver = makeSolver(b);
  solver->setThStop(b.solver.stop);
  ASSERT_TRUE(solver->solve(b.xs0, b.us0, 500, false, 1e-9));
  const int rounds = solver->outerLoop()->rounds();
  const double cost = solver->cost();
  ASSERT_TRUE(solver->solve(b.xs0, b.us0, 500, false, 1e-9));
  EXPECT_EQ(solver->outerLoop()->rounds(), rounds);
  EXPECT_DOUBLE_EQ(solver->cost(), cost) << "the second solve starts from the first round again";
}

TEST(Formulation, KeysAndTheirErrors) {
  const std::string phase =
      "phases:\n  - knots: 4\n    dynamics: contact\n    contacts: [{frame: foot_contact, type: planar}]\n";
  EXPECT_NO_THROW(buildProblem(parseProblemString(hopperHeader() + phase, "/")));
  expectError(hopperHeader() + "single: {penalty: -1}\n" + phase, "single.penalty", "must be in");
  expectError(hopperHeader() + "single: {growth: 0.5}\n" + phase, "single.growth", "must be in");
  expectError(hopperHeader() + "single: {rounds: 1e9}\n" + phase, "single.rounds", "");
  expectError(hopperHeader() + "single: {penalty: 10, max_penalty: 1}\n" + phase, "single.max_penalty", "at least");
  expectError(hopperHeader() + "single: {pnealty: 10}\n" + phase, "single.pnealty", "unknown key");
  expectError(hopperHeader() + "single: {tolerance: .nan}\n" + phase, "single.tolerance", "");
  expectError("robot: {urdf: " + test::assetPath("planar_hopper.urdf").string() +
                  ", root: planar}\nhorizon: {knots: 4, dt: 0.02}\nformulation: nested\n",
              "formulation", "not one of");
  // what the single formulation does not build, each named
  expectError(hopperHeader() +
                  "phases:\n  - knots: 4\n    dynamics: contact\n    contacts: [{frame: foot_contact, type: planar, gains: [0, 50]}]\n",
              "phases[0].contacts[0].frame", "gains");
  expectError(hopperHeader() + "phases:\n  - knots: 2\n    dynamics: free\n  - knots: 2\n    dynamics: contact\n"
                               "    contacts: [{frame: foot_contact, type: planar}]\n",
              "phases[1]", "touches down");
  expectError(hopperHeader() + "phases:\n  - knots: 4\n    dynamics: contact\n    damping: 0.001\n"
                               "    contacts: [{frame: foot_contact, type: planar}]\n",
              "phases[0]", "damping");
}

TEST(Formulation, TakeOffHoldsTheStateAfterTheLastContactKnot) {
  const std::string yaml = hopperHeader() +
                           "phases:\n  - knots: 2\n    dynamics: contact\n    contacts: [{frame: foot_contact, type: planar}]\n"
                           "  - knots: 2\n    dynamics: free\n";
  const BuiltProblem b = buildProblem(parseProblemString(yaml, "/"));
  const auto& rs = b.problem->runningModels();
  ASSERT_EQ(rs.size(), 4u);
  EXPECT_EQ(rs[2]->nu(), 3) << "a free knot: torques only";
  EXPECT_NE(rs[2].get(), rs[3].get()) << "the first free knot carries the hold of the take-off state";
  bool held = false;
  for (const auto& t : differential(*rs[2]).costs().terms()) held = held || t.name == "single.hold.foot_contact";
  EXPECT_TRUE(held);
}

TEST(Formulation, ProblemYamlKeepsTheFormulation) {
  ProblemSpec s = squat("single");
  s.formulation.penalty = 123.0;
  const ProblemSpec back = parseProblemString(problemYaml(s), "/");
  EXPECT_EQ(back.formulation.name, "single");
  EXPECT_DOUBLE_EQ(back.formulation.penalty, 123.0);
  EXPECT_DOUBLE_EQ(back.formulation.forceWeight, 0.0);
  EXPECT_EQ(back.formulation.rounds, 30);
}

namespace {

/// Lesson 08's squat as a one-step lesson with a formulation choice, a compare view on the other
/// formulation and the given checks.
Lesson squatLesson(const std::string& first, const std::string& second, const std::string& checks,
                   bool view = true) {
  const std::string yaml = "id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: hopper_squat.yaml\n"
                           "    parameters:\n"
                           "      - {name: formulation, keys: [formulation], choices: [" + first + ", " + second +
                           "], default: " + first + "}\n" +
                           (view ? "    view: {panel: compare, params: {formulation: " + second + "}}\n" : std::string()) +
                           "    checks:\n" + checks;
  return loadLessonString(yaml, (test::sourceDir() / "lessons" / "08-formulations").string(), "t.yaml");
}

}  // namespace

TEST(FormulationChecks, EachFailsWhereItsClaimDoesNotHold) {
  const std::string checks =
      "      - {kind: physically_consistent, tolerance: 2.0e-4, every_iterate: 1}\n"
      "      - {kind: physically_consistent, tolerance: 2.0e-4}\n"
      "      - {kind: inconsistent_iterates, tolerance: 1.0e-3, at_least: 10}\n"
      "      - {kind: same_motion_as_compare, tolerance: 0.05}\n"
      "      - {kind: same_motion_as_compare, tolerance: 1.0e-4}\n";
  const Lesson lh = squatLesson("hierarchical", "single", checks);
  const StepResult h = runStep(lh, lh.steps[0]);
  EXPECT_TRUE(h.checks[0].passed) << h.checks[0].detail;   // every iterate held
  EXPECT_TRUE(h.checks[1].passed) << h.checks[1].detail;
  EXPECT_FALSE(h.checks[2].passed) << h.checks[2].detail;  // no iterate slid
  EXPECT_EQ(h.checks[2].measured, 0.0);
  EXPECT_TRUE(h.checks[3].passed) << h.checks[3].detail;
  EXPECT_FALSE(h.checks[4].passed) << h.checks[4].detail;  // the same squat, not to 0.1 mrad
  const Lesson ls = squatLesson("single", "hierarchical", checks);
  const StepResult s = runStep(ls, ls.steps[0]);
  EXPECT_FALSE(s.checks[0].passed) << s.checks[0].detail;  // its iterates slid by centimetres
  EXPECT_GT(s.checks[0].measured, 0.01);
  EXPECT_TRUE(s.checks[1].passed) << s.checks[1].detail;   // but not its solution
  EXPECT_TRUE(s.checks[2].passed) << s.checks[2].detail;
  EXPECT_TRUE(s.checks[3].passed) << s.checks[3].detail;
  // a problem without contacts holds nothing to judge
  const Lesson none = loadLessonString(
      "id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: ../../assets/problems/arm_reach.yaml\n"
      "    checks:\n      - {kind: physically_consistent}\n      - {kind: inconsistent_iterates}\n",
      (test::sourceDir() / "lessons" / "08-formulations").string(), "t.yaml");
  const StepResult f = runStep(none, none.steps[0]);
  EXPECT_FALSE(f.checks[0].passed);
  EXPECT_NE(f.checks[0].detail.find("no knot holds"), std::string::npos) << f.checks[0].detail;
  EXPECT_FALSE(f.checks[1].passed);
  // same_motion_as_compare needs a compare view
  const Lesson nv = squatLesson("hierarchical", "single", "      - {kind: same_motion_as_compare}\n", false);
  const StepResult n = runStep(nv, nv.steps[0]);
  EXPECT_FALSE(n.checks[0].passed);
  EXPECT_NE(n.checks[0].detail.find("no compare view"), std::string::npos) << n.checks[0].detail;
}
