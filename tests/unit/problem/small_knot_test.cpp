// The fixed-size sweep of small knots (lib/src/solvers/small_knot.cpp: ndx 12 / nu 6 and
// ndx 14 / nu 7, a fixed-base arm's) gives the generic sweep's numbers to rounding: every Q term,
// gain and value function, with and without the dynamics' structure, at the guess and after
// iterations, for FDDP and for Box-FDDP with torque limits that bind; a full solve takes the same
// iterations to the same cost; an indefinite Quu fails the sweep as the generic one does; and the
// sweep allocates nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "mcop/problem/lesson.hpp"
#include "mcop/solvers/box_fddp.hpp"
#include "mcop/solvers/fddp.hpp"
#include "sweep_compare.hpp"
#include "test_support.hpp"

namespace mcop::problem {
namespace {

const std::string kProblems = std::string(MCOP_SOURCE_DIR) + "/assets/problems";

// assets/robots/arm7.urdf (7 joints: ndx 14, nu 7), optionally with motors of `effort` N·m
BuiltProblem arm7(const std::string& solver, double effort = 0.0) {
  std::string robot = "robot: {urdf: ../robots/arm7.urdf, root: fixed}\n";
  if (effort > 0.0) {
    const std::string e = std::to_string(effort);
    robot = "robot: {urdf: ../robots/arm7.urdf, root: fixed, actuation: {effort: [" + e + ", " + e + ", " +
            e + ", " + e + ", " + e + ", " + e + ", " + e + "]}}\n";
  }
  return buildProblem(parseProblemString(robot + R"(
horizon: {knots: 100, dt: 0.01, integrator: euler}
initial_state: {q: neutral, v: zero}
phases: [{knots: 100, dynamics: free}]
costs:
  - {type: frame_translation, frame: tool, target: [0.4, 0.0, 0.4], weight: 1.0, stage: running}
  - {type: state, weight: 0.1, stage: running}
  - {type: control, weight: 0.1, stage: running}
  - {type: frame_translation, frame: tool, target: [0.4, 0.0, 0.4], weight: 1000.0, stage: terminal}
solver: {name: )" + solver + R"(, max_iterations: 100, initial_guess: rollout}
)",
                                         kProblems, "arm7"));
}

// A six-joint chain (ndx 12, nu 6): the planar walker's legs hanging from its fixed pelvis, a sole
// reaching for a point.
BuiltProblem sixJoints() {
  return buildProblem(parseProblemString(R"(
robot: {urdf: ../robots/planar_walker.urdf, root: fixed}
horizon: {knots: 80, dt: 0.01, integrator: euler}
initial_state: {q: neutral, v: zero}
phases: [{knots: 80, dynamics: free}]
costs:
  - {type: frame_translation, frame: left_sole, target: [0.3, 0.0, -0.5], weight: 10.0, stage: running}
  - {type: state, weight: 0.1, stage: running}
  - {type: control, weight: 0.01, stage: running}
  - {type: frame_translation, frame: left_sole, target: [0.3, 0.0, -0.5], weight: 1000.0, stage: terminal}
solver: {name: fddp, max_iterations: 100, initial_guess: rollout}
)",
                                         kProblems, "six joints"));
}

// The fixed-size sweep (s) against the generic one (g), both with the structure on or both off.
void checkAgainstGeneric(const BuiltProblem& b, const std::string& name, int iterations) {
  for (bool structure : {true, false}) {
    const std::string where = name + (structure ? " (structured)" : " (dense)");
    auto s = makeSolver(b);
    auto g = makeSolver(b);
    g->setSmallKnotKernels(false);
    s->setExploitStructure(structure);
    g->setExploitStructure(structure);
    ASSERT_EQ(s->smallKnotCount(), b.problem->T()) << where;
    ASSERT_EQ(g->smallKnotCount(), 0) << where;
    s->setCandidate(b.xs0, b.us0, true);
    g->setCandidate(b.xs0, b.us0, true);
    for (double reg : {1e-9, 1e-3}) {
      s->setReg(reg);
      g->setReg(reg);
      g->calcDerivatives();
      ASSERT_TRUE(g->backwardPass()) << where;
      s->calcDerivatives();
      ASSERT_TRUE(s->backwardPass()) << where;
      expectSameSweep(*s, *g, where + " at the guess, reg " + std::to_string(reg));
    }
    // after a few iterations (plain FDDP there: see structured_backward_test.cpp on Box-FDDP's ties)
    s->solve(b.xs0, b.us0, iterations, true, b.solver.regularization);
    solvers::SolverFDDP fs(b.problem), fg(b.problem);
    fg.setSmallKnotKernels(false);
    fs.setExploitStructure(structure);
    fg.setExploitStructure(structure);
    fs.setCandidate(s->xs(), s->us(), false);
    fg.setCandidate(s->xs(), s->us(), false);
    fs.setReg(1e-6);
    fg.setReg(1e-6);
    ASSERT_TRUE(fs.computeDirection()) << where;
    ASSERT_TRUE(fg.computeDirection()) << where;
    ASSERT_EQ(fs.reg(), fg.reg()) << where;
    expectSameSweep(fs, fg, where + " after " + std::to_string(iterations) + " iterations");
  }
}

TEST(SmallKnotKernels, TakenByTheKnotsOfTheirSizesOnly) {
  auto arm = makeSolver(arm7("fddp"));
  EXPECT_TRUE(arm->smallKnotKernels());
  EXPECT_EQ(arm->smallKnotCount(), 100);
  arm->setSmallKnotKernels(false);
  EXPECT_EQ(arm->smallKnotCount(), 0);
  EXPECT_EQ(makeSolver(sixJoints())->smallKnotCount(), 80);
  // the quadruped (ndx 36, nu 12) and the cart-pole (ndx 4, nu 1) have none
  EXPECT_EQ(makeSolver(loadProblem(std::string(MCOP_SOURCE_DIR) + "/lessons/11-quadruped-gaits/gait.yaml"))
                ->smallKnotCount(),
            0);
  EXPECT_EQ(makeSolver(loadProblem(kProblems + "/cart_pole_swingup.yaml"))->smallKnotCount(), 0);
}

TEST(SmallKnotKernels, SevenJointArmAgreesWithTheGenericSweep) { checkAgainstGeneric(arm7("fddp"), "arm7", 5); }
TEST(SmallKnotKernels, SixJointChainAgreesWithTheGenericSweep) { checkAgainstGeneric(sixJoints(), "six joints", 5); }

// Box-FDDP's gains come from its box QP on knots with limits; the fixed-size value update then
// uses them. With 3 N·m motors the limits bind on the solution.
TEST(SmallKnotKernels, BoxFddpWithBindingTorqueLimits) {
  const BuiltProblem b = arm7("box-fddp", 3.0);
  solvers::SolverBoxFDDP s(b.problem), g(b.problem);
  g.setSmallKnotKernels(false);
  ASSERT_EQ(s.smallKnotCount(), 100);
  ASSERT_TRUE(b.problem->runningModels()[0]->hasControlLimits());
  s.setCandidate(b.xs0, b.us0, true);
  g.setCandidate(b.xs0, b.us0, true);
  g.calcDerivatives();
  s.calcDerivatives();
  ASSERT_TRUE(g.backwardPass());
  ASSERT_TRUE(s.backwardPass());
  expectSameSweep(s, g, "arm7, box-fddp, at the guess");
  // whole solves: the same iterations, the same cost, and controls on their bounds
  s.solve(b.xs0, b.us0, 100, true, 1e-9);
  g.solve(b.xs0, b.us0, 100, true, 1e-9);
  EXPECT_EQ(s.iter(), g.iter());
  EXPECT_NEAR(s.cost(), g.cost(), 1e-9 * g.cost());
  double peak = 0.0;
  for (const auto& u : s.us()) peak = std::max(peak, u.cwiseAbs().maxCoeff());
  EXPECT_NEAR(peak, 3.0, 1e-12) << "the limits do not bind: the test does not test the box";
}

TEST(SmallKnotKernels, ASolveTakesTheSameIterationsToTheSameCost) {
  for (const BuiltProblem& b : {arm7("fddp"), sixJoints()}) {
    auto s = makeSolver(b);
    auto g = makeSolver(b);
    g->setSmallKnotKernels(false);
    const bool okS = s->solve(b.xs0, b.us0, 100, true, b.solver.regularization);
    const bool okG = g->solve(b.xs0, b.us0, 100, true, b.solver.regularization);
    EXPECT_TRUE(okS);
    EXPECT_EQ(okS, okG);
    EXPECT_EQ(s->iter(), g->iter());
    EXPECT_NEAR(s->cost(), g->cost(), 1e-10 * g->cost());
    EXPECT_GT(s->iter(), 2);
  }
}

// Quu + reg I indefinite: the Cholesky factorisation fails, and so does the sweep, in both.
TEST(SmallKnotKernels, AnIndefiniteQuuFailsTheSweep) {
  const BuiltProblem b = arm7("fddp");
  auto s = makeSolver(b);
  auto g = makeSolver(b);
  g->setSmallKnotKernels(false);
  for (auto* solver : {s.get(), g.get()}) {
    solver->setCandidate(b.xs0, b.us0, true);
    solver->calcDerivatives();
    solver->setReg(-1e4);
    EXPECT_FALSE(solver->backwardPass()) << (solver == s.get() ? "fixed-size" : "generic");
    solver->setReg(1e-9);
    EXPECT_TRUE(solver->backwardPass()) << (solver == s.get() ? "fixed-size" : "generic");
  }
}

TEST(SmallKnotKernels, AllocatesNothing) {
  if (!mcop::test::countsMalloc()) GTEST_SKIP() << "malloc-level allocations are not counted in this build";
  const BuiltProblem b = arm7("fddp");
  solvers::SolverFDDP s(b.problem);
  s.setCandidate(b.xs0, b.us0, true);
  s.calcDerivatives();
  ASSERT_TRUE(s.backwardPass());  // warm-up
  mcop::test::AllocationCounter counter;
  const bool ok = s.backwardPass();
  EXPECT_EQ(counter.count(), 0u) << "the fixed-size backward pass allocated";
  EXPECT_TRUE(ok);
}

}  // namespace
}  // namespace mcop::problem
