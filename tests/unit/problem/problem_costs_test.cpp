// Problem files (lib/problem): the cost types frame_rotation, frame_velocity, contact_force,
// friction_cone, center_of_pressure, joint_limits and torque_limits. Each built cost equals the
// residual + activation built by hand at random states, and the bad files give key + line.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "mcop/contact/contact_model.hpp"
#include "mcop/multibody/configuration.hpp"
#include "mcop/ocp/activations.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/residuals_centroidal.hpp"
#include "mcop/ocp/residuals_contact.hpp"
#include "mcop/ocp/residuals_frame.hpp"
#include "mcop/ocp/residuals_joint.hpp"
#include "mcop/problem/problem.hpp"
#include "test_support.hpp"

using namespace mcop;
using namespace mcop::problem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string problemsDir() { return (test::sourceDir() / "assets" / "problems").string(); }
std::string robot(const std::string& name) { return test::assetPath(name).string(); }

std::string armHeader() {
  return "robot: {urdf: " + robot("arm7.urdf") + "}\n"  // line 1
         "horizon: {knots: 2, dt: 0.01}\n";               // line 2
}
/// Quadruped, one contact phase with four 3d feet (lines 3–6; phase costs go on line 7).
std::string quadHeader() {
  return "robot: {urdf: " + robot("quadruped.urdf") + ", root: free}\n"
         "horizon: {knots: 2, dt: 0.01}\n"
         "phases:\n"
         "  - knots: 2\n"
         "    dynamics: contact\n"
         "    contacts: [{frame: FL_FOOT}, {frame: FR_FOOT}, {frame: HL_FOOT}, {frame: HR_FOOT}]\n";
}
/// Humanoid, both soles 6d (lines 3–6; phase costs go on line 7).
std::string humanoidHeader() {
  return "robot: {urdf: " + robot("humanoid.urdf") + ", root: free}\n"
         "horizon: {knots: 2, dt: 0.01}\n"
         "phases:\n"
         "  - knots: 2\n"
         "    dynamics: contact\n"
         "    contacts: [{frame: left_sole, type: 6d}, {frame: right_sole, type: 6d}]\n";
}

BuiltProblem buildString(const std::string& yaml) {
  return buildProblem(parseProblemString(yaml, problemsDir()));
}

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

const ocp::DiffActionModel& runningDiff(const BuiltProblem& b, int k = 0) {
  const auto* m = dynamic_cast<const ocp::IntegratedActionEuler*>(b.problem->runningModels()[k].get());
  EXPECT_NE(m, nullptr);
  return m->differential();
}
const ocp::DiffActionModel& terminalDiff(const BuiltProblem& b) {
  const auto* m = dynamic_cast<const ocp::IntegratedActionEuler*>(b.problem->terminalModel().get());
  EXPECT_NE(m, nullptr);
  return m->differential();
}

/// ℓ of a differential model at (x, u), running or terminal.
double costAt(const ocp::DiffActionModel& m, const VectorX& x, const VectorX& u, bool terminal) {
  auto d = m.createData();
  if (terminal) {
    m.calcTerminal(*d, x);
  } else {
    m.calc(*d, x, u);
  }
  return d->cost;
}

/// The hand-built twin of `built`: same dynamics (contacts made again from the model by name and
/// type), one cost term `residual` with `activation` (null: ½‖r‖²) and `weight`.
std::shared_ptr<ocp::DiffActionModel> handTwin(const ocp::DiffActionModel& built,
                                              std::shared_ptr<ocp::Residual> residual,
                                              std::shared_ptr<ocp::Activation> activation, double weight,
                                              const std::vector<RigidContact>& contacts = {}) {
  auto costs = std::make_shared<ocp::CostSum>(built.statePtr(), built.nu());
  if (activation) {
    costs->add("hand", residual, activation, weight);
  } else {
    costs->add("hand", residual, weight);
  }
  if (contacts.empty())
    return std::make_shared<ocp::DiffActionFreeFwd>(built.statePtr(), built.actuation(), costs);
  return std::make_shared<ocp::DiffActionContactFwd>(built.statePtr(), built.actuation(), costs, contacts);
}

/// Compares the built and hand costs at 5 random states; returns the sum of the hand costs.
double compare(const ocp::DiffActionModel& built, const ocp::DiffActionModel& hand, const Model& model,
               bool terminal, double uScale = 1.0) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  double total = 0.0;
  for (int s = 0; s < 5; ++s) {
    VectorX x(model.nq + model.nv);
    x.head(model.nq) = randomConfiguration(model, rng);
    for (int i = model.nq; i < x.size(); ++i) x[i] = n(rng);
    const VectorX u = VectorX::NullaryExpr(built.nu(), [&] { return uScale * n(rng); });
    const double ours = costAt(built, x, u, terminal);
    const double ref = costAt(hand, x, u, terminal);
    EXPECT_NEAR(ours, ref, 1e-12 * (1.0 + std::abs(ref)));
    total += ref;
  }
  return total;
}

Matrix3 rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Vector3::UnitZ()) * Eigen::AngleAxisd(p, Vector3::UnitY()) *
          Eigen::AngleAxisd(r, Vector3::UnitX()))
      .toRotationMatrix();
}

std::vector<RigidContact> quadFeet(const Model& model) {
  std::vector<RigidContact> k;
  for (const char* f : {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"})
    k.push_back(makeContact(model, f, ContactType::Point3D));
  return k;
}
std::vector<RigidContact> soles(const Model& model) {
  return {makeContact(model, "left_sole", ContactType::Flat6D),
          makeContact(model, "right_sole", ContactType::Flat6D)};
}

}  // namespace

TEST(ProblemCosts, FrameRotationRunningAndTerminal) {
  const auto b = buildString(armHeader() + "costs:\n"
                             "  - {type: frame_rotation, frame: tool, target: {rpy: [0.1, -0.2, 0.3]}, weight: 2}\n"
                             "  - {type: frame_rotation, frame: tool, target: {rpy: [0.1, -0.2, 0.3]}, weight: 5, "
                             "stage: terminal}\n");
  const auto& built = runningDiff(b);
  auto r = std::make_shared<ocp::ResidualFrameRotation>(built.statePtr(), b.model->getFrameId("tool"),
                                                        rpy(0.1, -0.2, 0.3), built.nu());
  EXPECT_GT(compare(built, *handTwin(built, r, nullptr, 2.0), *b.model, false), 0.0);
  const auto& term = terminalDiff(b);
  EXPECT_GT(compare(term, *handTwin(term, r, nullptr, 5.0), *b.model, true), 0.0);
}

TEST(ProblemCosts, FrameVelocityLocalAndWorldAligned) {
  for (const std::string rf : {"local", "local_world_aligned"}) {
    const auto b = buildString(armHeader() + "costs:\n  - {type: frame_velocity, frame: tool, "
                               "reference: [0.1, 0, 0, 0, 0.2, 0], frame_ref: " + rf + ", weight: 3}\n");
    const auto& built = runningDiff(b);
    Vector6 ref;
    ref << 0.1, 0, 0, 0, 0.2, 0;
    auto r = std::make_shared<ocp::ResidualFrameVelocity>(
        built.statePtr(), b.model->getFrameId("tool"), ref,
        rf == "local" ? ReferenceFrame::LOCAL : ReferenceFrame::LOCAL_WORLD_ALIGNED, built.nu());
    EXPECT_GT(compare(built, *handTwin(built, r, nullptr, 3.0), *b.model, false), 0.0) << rf;
  }
  // default reference: zeros, default frame: local
  const auto b = buildString(armHeader() + "costs:\n  - {type: frame_velocity, frame: tool}\n");
  const auto& built = runningDiff(b);
  auto r = std::make_shared<ocp::ResidualFrameVelocity>(built.statePtr(), b.model->getFrameId("tool"),
                                                        Vector6::Zero(), ReferenceFrame::LOCAL, built.nu());
  compare(built, *handTwin(built, r, nullptr, 1.0), *b.model, false);
}

TEST(ProblemCosts, CentroidalMomentumAndCoMVelocity) {
  // in a contact phase of the quadruped (running) and at the terminal knot
  const auto b = buildString(quadHeader() +
                             "    costs: [{type: centroidal_momentum, reference: [0.5, 0, 0, 0, 0, 0.1], weight: 2},\n"
                             "            {type: com_velocity, reference: [0.2, 0, 0], weight: 3, stage: terminal}]\n");
  const auto& built = runningDiff(b);
  Vector6 h;
  h << 0.5, 0, 0, 0, 0, 0.1;
  auto r = std::make_shared<ocp::ResidualCentroidalMomentum>(built.statePtr(), h, built.nu());
  EXPECT_GT(compare(built, *handTwin(built, r, nullptr, 2.0, quadFeet(*b.model)), *b.model, false), 0.0);
  const auto& term = terminalDiff(b);
  auto rv = std::make_shared<ocp::ResidualCoMVelocity>(term.statePtr(), Vector3(0.2, 0, 0), term.nu());
  EXPECT_GT(compare(term, *handTwin(term, rv, nullptr, 3.0, quadFeet(*b.model)), *b.model, true), 0.0);
  // default references: zeros; the emitted file reads back with the same costs
  const auto spec = parseProblemString(armHeader() + "costs: [{type: centroidal_momentum}, {type: com_velocity}]\n",
                                       problemsDir());
  const auto again = parseProblemString(problemYaml(spec), problemsDir());
  ASSERT_EQ(again.costs.size(), 2u);
  EXPECT_EQ(again.costs[0].type, "centroidal_momentum");
  EXPECT_EQ(again.costs[1].type, "com_velocity");
  const auto a = buildString(armHeader() + "costs: [{type: centroidal_momentum}]\n");
  auto r0 = std::make_shared<ocp::ResidualCentroidalMomentum>(runningDiff(a).statePtr(), Vector6::Zero(),
                                                              runningDiff(a).nu());
  compare(runningDiff(a), *handTwin(runningDiff(a), r0, nullptr, 1.0), *a.model, false);
  // a reference of the wrong size names the key and line
  expectError(armHeader() + "costs: [{type: centroidal_momentum, reference: [1, 2, 3]}]\n",
              "costs[0].reference", 3, "6");
  expectError(armHeader() + "costs: [{type: com_velocity, reference: [1, 2, 3, 4, 5, 6]}]\n",
              "costs[0].reference", 3, "3");
}

TEST(ProblemCosts, JointAndTorqueLimits) {
  const auto b = buildString(armHeader() + "costs:\n  - {type: joint_limits, weight: 4}\n"
                             "  - {type: joint_limits, stage: terminal}\n");
  const Model& model = *b.model;
  const auto& built = runningDiff(b);
  VectorX lb = model.lowerPositionLimit, ub = model.upperPositionLimit;  // arm7: 7 revolute joints
  EXPECT_DOUBLE_EQ(ub[0], 2.9);
  auto r = std::make_shared<ocp::ResidualJointPosition>(built.statePtr(), built.nu());
  auto a = std::make_shared<ocp::ActivationQuadraticBarrier>(lb, ub);
  // random configurations lie inside the limits (cost 0): check one outside by hand too
  compare(built, *handTwin(built, r, a, 4.0), model, false);
  VectorX x = VectorX::Zero(14);
  x.head(7) << 3.4, 0, 0, 0, 0, -2.5, 0;  // 0.5 above joint 1's limit, 0.5 below joint 6's
  EXPECT_NEAR(costAt(built, x, VectorX::Zero(7), false), 4.0 * 0.5 * (0.25 + 0.25), 1e-12);
  EXPECT_NEAR(costAt(terminalDiff(b), x, VectorX::Zero(7), true), 0.5 * (0.25 + 0.25), 1e-12);

  const auto bt = buildString(armHeader() + "costs:\n  - {type: torque_limits, weight: 2}\n");
  const auto& bd = runningDiff(bt);
  VectorX lo, hi;
  bd.actuation().effortLimits(*bt.model, lo, hi);
  EXPECT_DOUBLE_EQ(hi[0], 150.0);
  auto rt = std::make_shared<ocp::ResidualJointTorque>(bd.statePtr(), bd.nu());
  auto at = std::make_shared<ocp::ActivationQuadraticBarrier>(lo, hi);
  EXPECT_GT(compare(bd, *handTwin(bd, rt, at, 2.0), *bt.model, false, 100.0), 0.0);
}

TEST(ProblemCosts, JointLimitsOfAFreeRootStayUnbounded) {
  const auto b = buildString(quadHeader() + "costs:\n  - {type: joint_limits}\n");
  const Model& model = *b.model;
  const auto& built = runningDiff(b);
  VectorX lb = VectorX::Constant(model.nv, -kInf), ub = VectorX::Constant(model.nv, kInf);
  lb.tail(12) = model.lowerPositionLimit.tail(12);
  ub.tail(12) = model.upperPositionLimit.tail(12);
  auto r = std::make_shared<ocp::ResidualJointPosition>(built.statePtr(), built.nu());
  auto a = std::make_shared<ocp::ActivationQuadraticBarrier>(lb, ub);
  compare(built, *handTwin(built, r, a, 1.0, quadFeet(model)), model, false);
  VectorX x = VectorX::Zero(model.nq + model.nv);
  x.head(model.nq) = neutral(model);
  x.head(3) << 100.0, -50.0, 30.0;  // the base far away costs nothing
  EXPECT_NEAR(costAt(built, x, VectorX::Zero(built.nu()), false), 0.0, 1e-12);
}

TEST(ProblemCosts, ContactForce) {
  const auto b = buildString(quadHeader() + "    costs: [{type: contact_force, frame: HL_FOOT, "
                             "reference: [0, 0, 10], weight: 0.5}]\n");
  const Model& model = *b.model;
  const auto& built = runningDiff(b);
  const auto feet = quadFeet(model);
  auto r = std::make_shared<ocp::ResidualContactForce>(built.statePtr(), feet, 2, Vector3(0, 0, 10),
                                                       built.actuation().dofs());
  EXPECT_GT(compare(built, *handTwin(built, r, nullptr, 0.5, feet), model, false), 0.0);
  // global contact costs go into every (contact) phase; reference defaults to zeros
  const auto g = buildString(quadHeader() + "costs:\n  - {type: contact_force, frame: FR_FOOT}\n");
  const auto& gd = runningDiff(g);
  auto r0 = std::make_shared<ocp::ResidualContactForce>(gd.statePtr(), feet, 1, VectorX::Zero(3),
                                                        gd.actuation().dofs());
  compare(gd, *handTwin(gd, r0, nullptr, 1.0, feet), model, false);
}

TEST(ProblemCosts, FrictionCone) {
  const auto b = buildString(quadHeader() + "    costs: [{type: friction_cone, frame: FL_FOOT, mu: 0.7, "
                             "facets: 6, weight: 10}]\n");
  const Model& model = *b.model;
  const auto& built = runningDiff(b);
  const auto feet = quadFeet(model);
  auto r = std::make_shared<ocp::ResidualContactFrictionCone>(built.statePtr(), feet, 0, 0.7,
                                                              built.actuation().dofs(), 6);
  EXPECT_EQ(r->nr(), 7);
  auto a = std::make_shared<ocp::ActivationQuadraticBarrier>(VectorX::Constant(7, -kInf), VectorX::Zero(7));
  EXPECT_GT(compare(built, *handTwin(built, r, a, 10.0, feet), model, false, 5.0), 0.0);
  // default: 4 facets (5 rows)
  const auto d = buildString(quadHeader() + "    costs: [{type: friction_cone, frame: FL_FOOT, mu: 0.7}]\n");
  EXPECT_EQ(runningDiff(d).costs().terms()[0].residual->nr(), 5);
}

TEST(ProblemCosts, CenterOfPressure) {
  const auto b = buildString(humanoidHeader() + "    costs: [{type: center_of_pressure, frame: right_sole, "
                             "half_lengths: [0.1, 0.05], weight: 3}]\n");
  const Model& model = *b.model;
  const auto& built = runningDiff(b);
  const auto k = soles(model);
  auto r = std::make_shared<ocp::ResidualContactCoP>(built.statePtr(), k, 1, 0.1, 0.05,
                                                     built.actuation().dofs());
  auto a = std::make_shared<ocp::ActivationQuadraticBarrier>(VectorX::Constant(4, -kInf), VectorX::Zero(4));
  EXPECT_GT(compare(built, *handTwin(built, r, a, 3.0, k), model, false, 5.0), 0.0);
}

TEST(ProblemCosts, WrenchCone) {
  const auto b = buildString(humanoidHeader() + "    costs: [{type: wrench_cone, frame: left_sole, mu: 0.7, "
                             "half_lengths: [0.1, 0.05], facets: 6, weight: 2}]\n");
  const Model& model = *b.model;
  const auto& built = runningDiff(b);
  const auto k = soles(model);
  auto r = std::make_shared<ocp::ResidualContactWrenchCone>(built.statePtr(), k, 0, 0.7, 0.1, 0.05,
                                                            built.actuation().dofs(), 6);
  ASSERT_EQ(r->nr(), 19);
  auto a = std::make_shared<ocp::ActivationQuadraticBarrier>(VectorX::Constant(19, -kInf), VectorX::Zero(19));
  EXPECT_GT(compare(built, *handTwin(built, r, a, 2.0, k), model, false, 5.0), 0.0);
  // the emitted file reads back with its parameters
  const auto spec = parseProblemString(humanoidHeader() + "    costs: [{type: wrench_cone, frame: left_sole, mu: 0.7, "
                                       "half_lengths: [0.1, 0.05]}]\n", problemsDir());
  const auto again = parseProblemString(problemYaml(spec), problemsDir());
  ASSERT_EQ(again.phases.at(0).costs.size(), 1u);
  const CostSpec& c = again.phases[0].costs[0];
  EXPECT_EQ(c.type, "wrench_cone");
  EXPECT_EQ(c.mu, 0.7);
  EXPECT_EQ(c.halfLengths, (std::vector<double>{0.1, 0.05}));
  EXPECT_EQ(c.facets, 4);
  // a 3d contact has no wrench; mu and half_lengths are required
  expectError(quadHeader() + "    costs: [{type: wrench_cone, frame: FL_FOOT, mu: 0.7, half_lengths: [0.1, 0.05]}]\n",
              "phases[0].costs[0].frame", 7, "6d contact");
  expectError(humanoidHeader() + "    costs: [{type: wrench_cone, frame: left_sole, half_lengths: [0.1, 0.05]}]\n",
              "phases[0].costs[0].mu", 7, "missing");
  expectError(humanoidHeader() + "    costs: [{type: wrench_cone, frame: left_sole, mu: 0.7}]\n",
              "phases[0].costs[0].half_lengths", 7, "missing");
}

TEST(ProblemCosts, NaiveStateDifference) {
  // difference: naive subtracts the coordinates (nx entries); the emitted file keeps the key
  const auto b = buildString(quadHeader() + "    costs: [{type: state, difference: naive, weight: 2}]\n");
  const auto& built = runningDiff(b);
  auto r = std::make_shared<ocp::ResidualStateNaive>(built.statePtr(), b.xs0.front(), built.nu());
  EXPECT_EQ(r->nr(), b.model->nq + b.model->nv);
  EXPECT_GT(compare(built, *handTwin(built, r, nullptr, 2.0, quadFeet(*b.model)), *b.model, false), 0.0);
  const auto spec = parseProblemString(quadHeader() + "    costs: [{type: state, difference: naive}]\n", problemsDir());
  EXPECT_NE(problemYaml(spec).find("difference: naive"), std::string::npos);
  // a planar root's (cos, sin) pair is refused, the key named; an unknown difference too
  expectError("robot: {urdf: " + robot("planar_hopper.urdf") + ", root: planar}\nhorizon: {knots: 2, dt: 0.01}\n"
              "costs: [{type: state, difference: naive}]\n",
              "costs[0].difference", 3, "planar");
  expectError(armHeader() + "costs: [{type: state, difference: chord}]\n", "costs[0].difference", 3, "tangent");
}

TEST(ProblemCostsErrors, KeyAndLine) {
  const std::string costs = "costs:\n  - ";  // the cost is on line 4
  // frame_rotation
  expectError(armHeader() + costs + "{type: frame_rotation, frame: tol, target: {rpy: [0, 0, 0]}}\n",
              "costs[0].frame", 4, "no frame 'tol' in arm7.urdf");
  expectError(armHeader() + costs + "{type: frame_rotation, frame: tool, target: {rpy: [0, 0]}}\n",
              "costs[0].target.rpy", 4, "expected 3 numbers");
  expectError(armHeader() + costs + "{type: frame_rotation, frame: tool, target: [0, 0, 0]}\n",
              "costs[0].target", 4, "expected a mapping");
  expectError(armHeader() + costs + "{type: frame_rotation, frame: tool}\n", "costs[0].target", 4, "missing");
  // frame_velocity
  expectError(armHeader() + costs + "{type: frame_velocity, frame: tool, reference: [0, 0, 0, 0, 0]}\n",
              "costs[0].reference", 4, "expected 6 numbers");
  expectError(armHeader() + costs + "{type: frame_velocity, frame: tool, frame_ref: world}\n",
              "costs[0].frame_ref", 4, "not one of");
  expectError(armHeader() + costs + "{type: frame_velocity, frame: tol}\n", "costs[0].frame", 4, "no frame 'tol'");
  // joint / torque limits
  expectError(armHeader() + costs + "{type: torque_limits, stage: terminal}\n", "costs[0].stage", 4,
              "cannot be terminal");
  expectError(armHeader() + costs + "{type: joint_limits, weights: [1]}\n", "costs[0].weights", 4, "unknown key");
  expectError(armHeader() + costs + "{type: joint_limits, frame: tool}\n", "costs[0].frame", 4, "unknown key");
  // contact costs: a contact of the phase, running only
  expectError(armHeader() + costs + "{type: contact_force, frame: tool}\n", "costs[0].frame", 4,
              "in the problem (no phases) it is not (free dynamics: no contacts)");
  expectError(quadHeader() + "    costs: [{type: contact_force, frame: FL_HIPP}]\n", "phases[0].costs[0].frame", 7,
              "no frame 'FL_HIPP'");
  expectError(quadHeader() + "    costs: [{type: contact_force, frame: base_link}]\n", "phases[0].costs[0].frame", 7,
              "needs frame 'base_link' in contact, but in phases[0] it is not (contacts: FL_FOOT, FR_FOOT");
  expectError(quadHeader() + "    costs: [{type: contact_force, frame: FL_FOOT, reference: [0, 0]}]\n",
              "phases[0].costs[0].reference", 7, "expected 3 numbers");
  expectError(quadHeader() + "    costs: [{type: contact_force, frame: FL_FOOT, stage: terminal}]\n",
              "phases[0].costs[0].stage", 7, "depends on the contact forces: it cannot be terminal");
  // a global contact cost must name a contact of every phase
  const std::string twoPhases = "robot: {urdf: " + robot("quadruped.urdf") + ", root: free}\n"
                                "horizon: {knots: 2, dt: 0.01}\n"
                                "phases:\n"
                                "  - {knots: 1, dynamics: contact, contacts: [{frame: FL_FOOT}, {frame: FR_FOOT}]}\n"
                                "  - {knots: 1, dynamics: free}\n"
                                "costs:\n"
                                "  - {type: friction_cone, frame: FL_FOOT, mu: 0.5}\n";
  expectError(twoPhases, "costs[0].frame", 7, "in phases[1] it is not (free dynamics: no contacts)");
  // friction_cone
  expectError(quadHeader() + "    costs: [{type: friction_cone, frame: FL_FOOT, mu: 0}]\n",
              "phases[0].costs[0].mu", 7, "must be > 0");
  expectError(quadHeader() + "    costs: [{type: friction_cone, frame: FL_FOOT, mu: -0.3}]\n",
              "phases[0].costs[0].mu", 7, "must be > 0");
  expectError(quadHeader() + "    costs: [{type: friction_cone, frame: FL_FOOT}]\n",
              "phases[0].costs[0].mu", 7, "missing");
  expectError(quadHeader() + "    costs: [{type: friction_cone, frame: FL_FOOT, mu: 0.5, facets: 2}]\n",
              "phases[0].costs[0].facets", 7, "between 3 and 1000");
  expectError(quadHeader() + "    costs: [{type: friction_cone, frame: FL_FOOT, mu: 0.5, weights: [1]}]\n",
              "phases[0].costs[0].weights", 7, "unknown key");
  // center_of_pressure
  expectError(quadHeader() + "    costs: [{type: center_of_pressure, frame: FL_FOOT, half_lengths: [0.1, 0.05]}]\n",
              "phases[0].costs[0].frame", 7, "needs a 6d contact, but 'FL_FOOT' is a 3d contact");
  expectError(humanoidHeader() + "    costs: [{type: center_of_pressure, frame: left_sole, half_lengths: [0.1]}]\n",
              "phases[0].costs[0].half_lengths", 7, "expected 2 numbers");
  expectError(humanoidHeader() + "    costs: [{type: center_of_pressure, frame: left_sole, half_lengths: [0.1, -1]}]\n",
              "phases[0].costs[0].half_lengths[1]", 7, "must be > 0");
  expectError(humanoidHeader() + "    costs: [{type: center_of_pressure, frame: left_sole}]\n",
              "phases[0].costs[0].half_lengths", 7, "missing");
}
