// The backward pass that uses semi-implicit Euler's structure (Fx = E + P G, Fu = P H:
// ocp::DynamicsStructure, SolverDDP::structuredQ) gives the dense sweep's numbers to rounding:
// every Q term, gain and value function of the sweep, at the guess and after a few iterations, on
// models with every kind of root — fixed (cart-pole, the arm), planar (the hopper: a 3-dof Lie
// block), free-flyer (lesson 11's trot with its impulse knots, which have no structure, and lesson
// 12's humanoid with box-FDDP) — and state sizes below and above the symmetric-product switch (24).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mcop/ocp/integrator.hpp"
#include "mcop/problem/lesson.hpp"
#include "mcop/solvers/ddp.hpp"
#include "mcop/solvers/fddp.hpp"
#include "sweep_compare.hpp"
#include "test_support.hpp"

namespace mcop::problem {
namespace {

namespace fs = std::filesystem;

// The structure a knot declares is the one its Fx and Fu have: E + P G and P H, rebuilt densely.
void expectDeclaredStructure(const ocp::ShootingProblem& p, const std::string& where) {
  for (int k = 0; k < p.T(); ++k) {
    const ocp::ActionData& d = *p.runningDatas()[k];
    const ocp::DynamicsStructure st = d.structure();
    if (st.nv == 0) continue;
    const Eigen::Index nv = st.nv, L = st.lie;
    MatrixX Jq = MatrixX::Identity(nv, nv), Jv = MatrixX::Identity(nv, nv);
    Jq.topLeftCorner(L, L) = st.Jq->topLeftCorner(L, L);
    Jv.topLeftCorner(L, L) = st.Jv->topLeftCorner(L, L);
    MatrixX P(2 * nv, nv), E = MatrixX::Zero(2 * nv, 2 * nv);
    P << st.dt * Jv, MatrixX::Identity(nv, nv);
    E.topLeftCorner(nv, nv) = Jq;
    const MatrixX Fx = E + P * d.Fx.bottomRows(nv);
    const MatrixX Fu = P * d.Fu.bottomRows(nv);
    EXPECT_LT(relErr(Fx, d.Fx), 1e-14) << where << ", knot " << k << ": Fx is not E + P G";
    EXPECT_LT(relErr(Fu, d.Fu), 1e-14) << where << ", knot " << k << ": Fu is not P H";
  }
}

void check(BuiltProblem b, const std::string& file, int iterations, int minStructured) {
  // how many knots have the structure (the impulse knots do not)
  int structured = 0;
  for (const auto& d : b.problem->runningDatas()) structured += d->structure().nv > 0;
  EXPECT_GE(structured, minStructured) << file;
  auto s = makeSolver(b);
  auto d = makeSolver(b);
  EXPECT_TRUE(s->exploitStructure());
  d->setExploitStructure(false);
  const bool feasible = b.solver.initialGuess == "rollout";
  s->setCandidate(b.xs0, b.us0, feasible);
  d->setCandidate(b.xs0, b.us0, feasible);
  for (double reg : {1e-9, 1e-3}) {
    s->setReg(reg);
    d->setReg(reg);
    d->calcDerivatives();
    expectDeclaredStructure(*b.problem, file);
    const bool ok = d->backwardPass();
    s->calcDerivatives();
    ASSERT_EQ(s->backwardPass(), ok);
    if (ok) expectSameSweep(*s, *d, file + " at the guess, reg " + std::to_string(reg));
  }
  // a few iterations of the structured solve, then both sweeps at its iterate. Plain FDDP there:
  // Box-FDDP's iterates put controls exactly on their bounds, where clamped or free is decided
  // by the sign of a gain at the level of rounding — a tie either sweep may break its own way
  // (the hopper's knot 56 does), after which the two value functions differ upstream.
  s->solve(b.xs0, b.us0, iterations, feasible, b.solver.regularization);
  solvers::SolverFDDP fs(b.problem), fd(b.problem);
  fd.setExploitStructure(false);
  fs.setCandidate(s->xs(), s->us(), false);
  fd.setCandidate(s->xs(), s->us(), false);
  fs.setReg(1e-6);
  fd.setReg(1e-6);
  ASSERT_TRUE(fs.computeDirection());
  expectDeclaredStructure(*b.problem, file + " after " + std::to_string(iterations) + " iterations");
  ASSERT_TRUE(fd.computeDirection());
  ASSERT_EQ(fs.reg(), fd.reg());
  expectSameSweep(fs, fd, file + " after " + std::to_string(iterations) + " iterations");
}

std::string lesson(const std::string& path) { return std::string(MCOP_SOURCE_DIR) + "/lessons/" + path; }
void check(const std::string& file, int iterations, int minStructured) {
  ASSERT_TRUE(fs::exists(file)) << file;
  check(loadProblem(file), file, iterations, minStructured);
}

std::string problem(const std::string& name) { return std::string(MCOP_SOURCE_DIR) + "/assets/problems/" + name; }

// A problem file integrated by semi-implicit Euler instead of its RK4 (whose knots have no
// structure).
BuiltProblem withEuler(const std::string& name) {
  std::ifstream in(problem(name));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find("integrator: rk4");
  EXPECT_NE(at, std::string::npos) << name;
  if (at != std::string::npos) yaml.replace(at, 15, "integrator: euler");
  return buildProblem(parseProblemString(yaml, std::string(MCOP_SOURCE_DIR) + "/assets/problems", name));
}

TEST(StructuredBackwardPass, CartPoleFixedBaseSmallState) { check(withEuler("cart_pole_swingup.yaml"), "cart_pole_swingup.yaml (euler)", 5, 100); }
TEST(StructuredBackwardPass, ArmFixedBase) { check(problem("arm_reach.yaml"), 5, 50); }
TEST(StructuredBackwardPass, HopperPlanarRootLandingImpulse) { check(withEuler("hopper_hop_land.yaml"), "hopper_hop_land.yaml (euler)", 5, 50); }
TEST(StructuredBackwardPass, BipedPlanarRootWalk) { check(withEuler("biped_walk.yaml"), "biped_walk.yaml (euler)", 5, 100); }
TEST(StructuredBackwardPass, QuadrupedTrotFreeFlyerWithImpulses) {
  check(lesson("11-quadruped-gaits/gait.yaml"), 8, 60);
}
TEST(StructuredBackwardPass, HumanoidWalkBoxFddp) { check(lesson("12-humanoid-walk/walk.yaml"), 12, 90); }

// The structured sweep is the one taken, and it reads the structure: with one knot's declared Jv
// changed after calcDiff (its Fx and Fu left as they are), the structured sweep no longer agrees
// with the dense one upstream of that knot, and agrees again once the structure is turned off.
TEST(StructuredBackwardPass, ReadsTheDeclaredStructure) {
  BuiltProblem b = loadProblem(std::string(MCOP_SOURCE_DIR) + "/lessons/11-quadruped-gaits/gait.yaml");
  auto s = makeSolver(b);
  auto d = makeSolver(b);
  d->setExploitStructure(false);
  s->setCandidate(b.xs0, b.us0, b.solver.initialGuess == "rollout");
  d->setCandidate(b.xs0, b.us0, b.solver.initialGuess == "rollout");
  s->setReg(1e-3);
  d->setReg(1e-3);
  s->calcDerivatives();
  auto* knot = dynamic_cast<ocp::IntegratedActionData*>(b.problem->runningDatas()[30].get());
  ASSERT_NE(knot, nullptr);
  ASSERT_EQ(knot->structure().lie, 6);
  knot->Jv(0, 1) += 0.5;  // a wrong declaration of the structure
  ASSERT_TRUE(s->backwardPass());
  ASSERT_TRUE(d->backwardPass());
  EXPECT_LT(relErr(s->Vxx()[31], d->Vxx()[31]), 1e-12);  // downstream: untouched
  EXPECT_GT(relErr(s->Vxx()[30], d->Vxx()[30]), 1e-3);   // at and upstream of the knot: wrong
  EXPECT_GT(relErr(s->Vxx()[0], d->Vxx()[0]), 1e-6);
  s->setExploitStructure(false);
  ASSERT_TRUE(s->backwardPass());
  EXPECT_EQ(relErr(s->Vxx()[0], d->Vxx()[0]), 0.0);  // the same dense sweep, bit for bit
}

// The structured sweep works in the solver's preallocated workspace: a backward pass on the
// quadruped's trot (free-flyer knots, structured) and on the humanoid's walk allocates nothing.
TEST(StructuredBackwardPass, AllocatesNothing) {
  if (!mcop::test::countsMalloc()) GTEST_SKIP() << "malloc-level allocations are not counted in this build";
  for (const char* file : {"/lessons/11-quadruped-gaits/gait.yaml", "/lessons/12-humanoid-walk/walk.yaml"}) {
    BuiltProblem b = loadProblem(std::string(MCOP_SOURCE_DIR) + file);
    solvers::SolverFDDP s(b.problem);
    s.setCandidate(b.xs0, b.us0, b.solver.initialGuess == "rollout");
    s.setReg(1e-3);
    s.calcDerivatives();
    ASSERT_TRUE(s.backwardPass()) << file;  // warm-up
    mcop::test::AllocationCounter counter;
    const bool ok = s.backwardPass();
    EXPECT_EQ(counter.count(), 0u) << file << ": the backward pass allocated";
    EXPECT_TRUE(ok) << file;
  }
}

}  // namespace
}  // namespace mcop::problem
