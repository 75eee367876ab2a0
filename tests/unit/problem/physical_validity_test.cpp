// Every shipped example is physically valid: solved as shipped, each problem file of
// assets/problems and each lesson step with contacts has unilateral contact forces inside the
// true (circular) friction cone of a physical μ (≤ 1, stated in the file by a friction_cone cost
// on that contact), at every stance knot and for every impulse. The costs are soft (barriers on
// a linearised cone), so a small slack is allowed: 2 % of the normal force plus 0.2 % of the weight.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "mcop/algorithms/kinematics.hpp"
#include "mcop/box2d/problem_replay.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/impulse.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"
#include "mcop/problem/lesson.hpp"

namespace mcop::problem {
namespace {

namespace fs = std::filesystem;

const ocp::DiffActionContactFwd* contactModel(const ocp::ActionModel& m, const ocp::ActionData& d,
                                              const ocp::DiffActionData** dd) {
  if (auto* e = dynamic_cast<const ocp::IntegratedActionEuler*>(&m)) {
    *dd = static_cast<const ocp::IntegratedActionData&>(d).diff.get();
    return dynamic_cast<const ocp::DiffActionContactFwd*>(&e->differential());
  }
  if (auto* r = dynamic_cast<const ocp::IntegratedActionRK4*>(&m)) {
    *dd = static_cast<const ocp::ActionDataRK4&>(d).diff[0].get();
    return dynamic_cast<const ocp::DiffActionContactFwd*>(&r->differential());
  }
  return nullptr;
}

double muOf(const ProblemSpec& spec, const std::string& frame) {
  const auto cone = [&](const CostSpec& c) {
    return (c.type == "friction_cone" || c.type == "wrench_cone") && c.frame == frame;
  };
  for (const auto& c : spec.costs)
    if (cone(c)) return c.mu;
  for (const auto& p : spec.phases)
    for (const auto& c : p.costs)
      if (cone(c)) return c.mu;
  return NAN;
}

/// The contact's force (or impulse) in world axes; for a 6D contact its force part.
Vector3 worldForce(const Model& model, const Data& data, const RigidContact& k, const VectorX& lambda,
                   Eigen::Index row) {
  (void)model;
  switch (k.type) {
    case ContactType::Planar: return Vector3(lambda[row], 0.0, lambda[row + 1]);
    case ContactType::Point3D: return lambda.segment<3>(row);
    case ContactType::Flat6D: return data.oMf[static_cast<std::size_t>(k.frame)].R * lambda.segment<3>(row);
  }
  return Vector3::Zero();
}

void expectInsideCones(const std::string& what, BuiltProblem& b) {
  SCOPED_TRACE(what);
  auto solver = makeSolver(b);
  solver->setThStop(b.solver.stop);
  solver->solve(b.xs0, b.us0, b.solver.maxIterations, b.solver.initialGuess == "rollout",
                b.solver.regularization);
  b.problem->calc(solver->xs(), solver->us());
  const auto& running = b.problem->runningModels();
  Data data(*b.model);
  const double weight = b.model->totalMass() * b.model->gravity.head<3>().norm();
  int checked = 0;
  for (std::size_t k = 0; k < running.size(); ++k) {
    const VectorX& x = solver->xs()[k];
    forwardKinematics(*b.model, data, x.head(b.model->nq));
    updateFramePlacements(*b.model, data);
    const std::vector<RigidContact>* contacts = nullptr;
    const VectorX* lambda = nullptr;
    const char* kind = "force";
    if (auto* im = dynamic_cast<const ocp::ActionModelImpulse*>(running[k].get())) {
      contacts = &im->contacts();
      lambda = &static_cast<const ocp::ActionDataImpulse&>(*b.problem->runningDatas()[k]).contact.impulse;
      kind = "impulse";
    } else {
      const ocp::DiffActionData* dd = nullptr;
      if (auto* cm = contactModel(*running[k], *b.problem->runningDatas()[k], &dd); cm && dd && dd->contact) {
        contacts = &cm->contacts();
        lambda = &dd->contact->lambda;
      }
    }
    if (!contacts) continue;
    Eigen::Index row = 0;
    for (const auto& c : *contacts) {
      const double mu = muOf(b.spec, c.frameName);
      ASSERT_TRUE(std::isfinite(mu)) << c.frameName << ": no friction_cone or wrench_cone cost states its μ";
      EXPECT_LE(mu, 1.0) << c.frameName << ": not a physical μ";
      const Vector3 f = worldForce(*b.model, data, c, *lambda, row);
      // 2 % of the normal part, plus 0.2 % of the robot's weight (in N·s for an impulse: what a
      // stance foot takes when another lands is tiny, and may be a hair below zero).
      const double slack = 0.02 * std::abs(f.z()) + 0.002 * weight;
      EXPECT_GE(f.z(), -slack) << "knot " << k << " " << c.frameName << ": the " << kind
                               << " pulls on the ground: " << f.transpose();
      EXPECT_LE(std::hypot(f.x(), f.y()), mu * f.z() + slack)
          << "knot " << k << " " << c.frameName << ": the " << kind << " " << f.transpose()
          << " leaves the cone μ = " << mu;
      row += c.dim();
      ++checked;
    }
  }
  EXPECT_GT(checked, 0) << "no contact was checked";
}

bool hasContacts(const ProblemSpec& s) {
  if (s.gait) return true;  // a gait's phases are written when it is built (they have contacts)
  for (const auto& p : s.phases)
    if (p.dynamics == "contact") return true;
  return false;
}

TEST(PhysicalValidity, ShippedProblemFilesKeepTheirForcesInsideTheirCones) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MCOP_SOURCE_DIR) / "assets" / "problems")) {
    if (e.path().extension() != ".yaml") continue;
    const ProblemSpec spec = parseProblem(e.path().string());
    if (!hasContacts(spec)) continue;
    BuiltProblem b = buildProblem(spec);
    expectInsideCones(e.path().filename().string(), b);
    ++n;
  }
  EXPECT_GE(n, 2) << "the quadruped touchdown and the hop";
}

TEST(PhysicalValidity, LessonStepsKeepTheirForcesInsideTheirCones) {
  box2d::registerChecks();  // the shipped lessons use it
  const auto cat = listLessons(std::string(MCOP_SOURCE_DIR) + "/lessons");
  for (const auto& L : cat.lessons)
    for (const auto& st : L.steps) {
      const ProblemSpec spec = parseProblemString(stepProblemYaml(L, st), st.problemBaseDir, st.problemSource);
      if (!hasContacts(spec)) continue;
      BuiltProblem b = buildProblem(spec);
      expectInsideCones(L.id + " step " + std::to_string(st.number), b);
    }
}

// Crocoddyl's gaits of the benchmark (tests/bench/problems: HyQ and solo12 walking on four 3D
// feet, Talos on two 6D soles; robots from ../shared, so skipped without it): solved as timed, each
// obeys the physics every gait must — forces and impulses inside the true cone (the slack above),
// the soles' whole wrench inside their cone and the soles flat, and the centroidal momentum balance between knots
// (10 % of m g: Euler's error at touch-down and lift-off), exactly at the knots and impulses.
TEST(PhysicalValidity, BenchmarkGaitsObeyTheirPhysics) {
  const fs::path dir = fs::path(MCOP_SOURCE_DIR) / "tests" / "bench" / "problems";
  if (!fs::exists(fs::path(MCOP_SOURCE_DIR) / ".." / "shared" / "robots" / "hyq_description"))
    GTEST_SKIP() << "../shared/robots is absent: the benchmark's robots are there";
  for (const char* name : {"hyq_walk", "solo12_walk", "talos_walk"}) {
    SCOPED_TRACE(name);
    const bool soles = std::string(name) == "talos_walk";
    const Lesson l = loadLessonString(
        std::string("id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: ") + name + ".yaml\n    checks:\n" +
            "      - {kind: converged, within: 100}\n"
            "      - {kind: momentum_balance, tolerance: 0.1}\n"
            "      - {kind: stance_slip, slip: 0.01}\n" +
            // Talos' sole: the foot box of talos_reduced_box.urdf, 0.21 × 0.13 m (the costs take
            // ±0.1 × ±0.05 m of it, as the example does)
            (soles ? "      - {kind: sole_wrench_inside, mu: 0.7, half_lengths: [0.105, 0.065], tolerance: 1.0}\n"
                     "      - {kind: sole_flat, angle: 0.02}\n"
                   : ""),
        dir.string(), "t.yaml");
    const StepResult r = runStep(l, l.steps[0]);
    for (const auto& c : r.checks) EXPECT_TRUE(c.passed) << c.kind << ": " << c.detail;
    BuiltProblem b = buildProblem(parseProblem((dir / (std::string(name) + ".yaml")).string()));
    expectInsideCones(name, b);
  }
}

}  // namespace
}  // namespace mcop::problem
