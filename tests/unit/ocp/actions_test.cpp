// Integrated (Euler, RK4) and impulse action models against ActionModelNumDiff on the four
// scenes with every residual kind; RK4's local error order; no allocation in calc / calcDiff.
// Second derivatives are compared only where Gauss–Newton is exact: Euler on the fixed arm
// (vector-space state) with the state and control residuals, both affine in (δx, u).
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "mcop/algorithms/rnea.hpp"
#include "mcop/error.hpp"
#include "mcop/lie/se3.hpp"
#include "mcop/ocp/activations.hpp"
#include "mcop/ocp/impulse.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/numdiff.hpp"
#include "mcop/ocp/residuals_contact.hpp"
#include "mcop/ocp/residuals_centroidal.hpp"
#include "mcop/ocp/residuals_frame.hpp"
#include "mcop/ocp/residuals_joint.hpp"
#include "mcop/ocp/rk4.hpp"
#include "ocp_fixtures.hpp"

namespace mcop::test {
namespace {

using namespace mcop::ocp;

// A cost with every residual kind and activation; nu = 0 builds an impulse cost (impulse
// residuals when `impulse`); `terminal` leaves out the terms that need u or contact forces.
std::shared_ptr<CostSum> richCosts(const OcpScene& s, int nu, bool impulse, bool terminal = false,
                                   ContactQuantity forces = ContactQuantity::Force) {
  auto c = std::make_shared<CostSum>(s.state, nu);
  const Model& m = *s.model;
  VectorX xref = s.state->zero();
  xref.head(m.nq) = s.posture;
  c->add("state", std::make_shared<ResidualState>(s.state, xref, nu), 0.3);
  Data d(m);
  forwardKinematics(m, d, s.posture);
  const SE3 ref = updateFramePlacement(m, d, s.frame) *
                  lie::exp6((Vector6() << 0.05, -0.02, 0.03, 0.1, 0.2, -0.1).finished());
  c->add("placement", std::make_shared<ResidualFramePlacement>(s.state, s.frame, ref, nu), 2.0);
  c->add("rotation", std::make_shared<ResidualFrameRotation>(s.state, s.frame, ref.R, nu),
         std::make_shared<ActivationSmoothAbs>(3, 1e-2), 0.5);
  c->add("velocity", std::make_shared<ResidualFrameVelocity>(
      s.state, s.frame, Vector6::Zero(), ReferenceFrame::LOCAL_WORLD_ALIGNED, nu), 0.1);
  c->add("com", std::make_shared<ResidualCoMPosition>(s.state, Vector3(0.0, 0.0, 0.2), nu), 1.0);
  c->add("momentum", std::make_shared<ResidualCentroidalMomentum>(s.state, Vector6::Constant(0.1), nu), 0.5);
  const VectorX qlo = VectorX::Constant(m.nv, -0.1), qhi = VectorX::Constant(m.nv, 0.1);
  c->add("joint_limits", std::make_shared<ResidualJointPosition>(s.state, nu),
         std::make_shared<ActivationQuadraticBarrier>(qlo, qhi), 10.0);
  if (terminal) return c;
  if (nu > 0) {
    c->add("control", std::make_shared<ResidualControl>(s.state, VectorX::Zero(nu)), 1e-3);
    c->add("torque_limits", std::make_shared<ResidualJointTorque>(s.state, nu),
           std::make_shared<ActivationQuadraticBarrier>(VectorX::Constant(nu, -1.0),
                                                        VectorX::Constant(nu, 1.0)), 1.0);
  }
  if (nu == 0 && !impulse) return c;
  const std::vector<int> dofs = nu > 0 ? s.actuation->dofs() : std::vector<int>{};
  const ContactQuantity qty = impulse ? ContactQuantity::Impulse : forces;
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const int ci = static_cast<int>(k);
    const std::string tag = std::to_string(k);
    c->add("force" + tag, std::make_shared<ResidualContactForce>(
        s.state, s.contacts, ci, VectorX::Zero(s.contacts[k].dim()), dofs, qty), 1e-4);
    const int nr = s.contacts[k].type == ContactType::Planar ? 3 : 5;
    c->add("cone" + tag, std::make_shared<ResidualContactFrictionCone>(s.state, s.contacts, ci,
                                                                       0.5, dofs, 4, Matrix3::Identity(),
                                                                       true, qty),
           std::make_shared<ActivationQuadraticBarrier>(
               VectorX::Constant(nr, -std::numeric_limits<double>::infinity()), VectorX::Zero(nr)),
           1e-3);
    if (impulse) continue;
    if (s.contacts[k].type == ContactType::Flat6D)
      c->add("cop" + tag, std::make_shared<ResidualContactCoP>(s.state, s.contacts, ci, 0.1,
                                                               0.05, dofs, qty), 1e-3);
  }
  return c;
}

std::shared_ptr<ActionModel> makeIntegrated(const OcpScene& s, const std::string& kind,
                                            double dt, bool terminal) {
  auto diff = makeDiff(s, richCosts(s, s.actuation->nu(), false, terminal));
  if (kind == "euler") return std::make_shared<IntegratedActionEuler>(diff, dt);
  return std::make_shared<IntegratedActionRK4>(diff, dt);
}

void compareWithNumDiff(const ActionModel& model, const VectorX& x, const VectorX* u,
                        const std::string& what, bool hessians = false) {
  auto nd = std::make_shared<ActionModelNumDiff>(
      std::shared_ptr<ActionModel>(const_cast<ActionModel*>(&model), [](ActionModel*) {}), 1e-6,
      1e-4, hessians);
  auto d = model.createData();
  auto dn = nd->createData();
  if (u) {
    model.calc(*d, x, *u);
    model.calcDiff(*d, x, *u);
    nd->calc(*dn, x, *u);
    nd->calcDiff(*dn, x, *u);
  } else {
    model.calc(*d, x);
    model.calcDiff(*d, x);
    nd->calc(*dn, x);
    nd->calcDiff(*dn, x);
  }
  EXPECT_NEAR(d->cost, dn->cost, 1e-14 * (1.0 + std::abs(d->cost))) << what;
  const double h = 1e-6;
  auto tol = [&](const MatrixX& m) { return fdTolerance(h, scaleOf(m)); };
  expectMatrixNear(d->Fx, dn->Fx, tol(dn->Fx), what + " Fx");
  expectMatrixNear(d->Lx, dn->Lx, tol(dn->Lx), what + " Lx");
  if (u) {
    expectMatrixNear(d->Fu, dn->Fu, tol(dn->Fu), what + " Fu");
    expectMatrixNear(d->Lu, dn->Lu, tol(dn->Lu), what + " Lu");
  }
  if (!hessians) return;
  // Second differences with h₂ = 1e-4: truncation O(h₂²), rounding O(ε ℓ / h₂²).
  auto tol2 = [&](const MatrixX& m) { return 1e-5 * (1.0 + scaleOf(m) + std::abs(d->cost)); };
  expectMatrixNear(d->Lxx, dn->Lxx, tol2(dn->Lxx), what + " Lxx");
  if (u) {
    expectMatrixNear(d->Lxu, dn->Lxu, tol2(dn->Lxu), what + " Lxu");
    expectMatrixNear(d->Luu, dn->Luu, tol2(dn->Luu), what + " Luu");
  }
}

class ActionScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(ActionScenes, EulerAndRK4MatchNumDiff) {
  const OcpScene s = makeOcpScene(GetParam());
  std::mt19937 rng(5);
  const VectorX x = randomStateNear(s, rng);
  const VectorX u = randomVector(rng, s.actuation->nu(), 2.0);
  for (const char* kind : {"euler", "rk4"}) {
    compareWithNumDiff(*makeIntegrated(s, kind, 0.02, false), x, &u, s.name + " " + kind);
    compareWithNumDiff(*makeIntegrated(s, kind, 0.0, true), x, nullptr,
                       s.name + " " + kind + " terminal");
  }
}

// The quasi-static controls of a contact model hold the robot still: at (x = [posture; 0], u) the
// contact dynamics give v̇ = 0, and the contact forces carry the whole weight (their sum along z is
// m g, the closed-form statics of a body at rest). A free model's hold v̇ = 0 on its actuated dofs.
TEST_P(ActionScenes, QuasiStaticControlsHoldStill) {
  const OcpScene s = makeOcpScene(GetParam());
  auto costs = std::make_shared<ocp::CostSum>(s.state, s.actuation->nu());
  auto diff = makeDiff(s, costs);
  auto d = diff->createData();
  VectorX x = VectorX::Zero(s.state->nx());
  x.head(s.model->nq) = s.posture;
  VectorX u = VectorX::Zero(s.actuation->nu());
  diff->quasiStatic(*d, u, x);
  diff->calc(*d, x, u);
  const double mg = s.model->totalMass() * 9.81;
  if (!s.contacts.empty()) {
    // Does a static equilibrium exist at all? S u + Jcᵀ λ = g solvable (SVD least squares, an
    // independent solver): not for the hopper's posture, whose centre of mass is not above its
    // single point foot.
    const auto& dofs = s.actuation->dofs();
    const int nu = static_cast<int>(dofs.size()), nc = d->contact->nc;
    MatrixX A = MatrixX::Zero(s.model->nv, nu + nc);
    for (int i = 0; i < nu; ++i) A(dofs[static_cast<std::size_t>(i)], i) = 1.0;
    A.rightCols(nc) = d->contact->Jc.transpose();
    Data scratch(*s.model);
    const VectorX g = computeGeneralizedGravity(*s.model, scratch, s.posture);
    const VectorX y = A.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(g);
    if ((A * y - g).norm() > 1e-9 * mg)
      GTEST_SKIP() << s.name << ": no static equilibrium at its posture (residual "
                   << (A * y - g).norm() << " N)";
  }
  EXPECT_LT(d->xout.lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + mg)) << s.name << " v̇ = " << d->xout.transpose();
  if (s.contacts.empty()) return;
  // Σ f_z over the contacts, each force turned into the world frame.
  double fz = 0.0;
  Eigen::Index row = 0;
  for (const auto& c : s.contacts) {
    const VectorX& l = d->contact->lambda;
    switch (c.type) {
      case ContactType::Planar: fz += l[row + 1]; break;
      case ContactType::Point3D: fz += l[row + 2]; break;
      case ContactType::Flat6D: fz += (d->pin.oMf[static_cast<std::size_t>(c.frame)].R * l.segment<3>(row))[2]; break;
    }
    row += c.dim();
  }
  EXPECT_NEAR(fz, mg, 1e-8 * mg) << s.name;
}

TEST_P(ActionScenes, NoAllocationInCalcAndCalcDiff) {
  const OcpScene s = makeOcpScene(GetParam());
  std::mt19937 rng(2);
  const VectorX x = randomStateNear(s, rng);
  const VectorX u = randomVector(rng, s.actuation->nu());
  const VectorX u0(0);
  std::vector<std::pair<std::string, std::shared_ptr<ActionModel>>> models{
      {"euler", makeIntegrated(s, "euler", 0.01, false)},
      {"rk4", makeIntegrated(s, "rk4", 0.01, false)}};
  if (!s.contacts.empty())
    models.emplace_back("impulse", std::make_shared<ActionModelImpulse>(
                                       s.state, s.contacts, richCosts(s, 0, true), 0.2));
  for (const auto& [name, model] : models) {
    auto d = model->createData();
    const VectorX& uu = model->nu() ? u : u0;
    for (int warm = 0; warm < 2; ++warm) {
      model->calc(*d, x, uu);
      model->calcDiff(*d, x, uu);
      model->calc(*d, x);
      model->calcDiff(*d, x);
    }
    const AllocationCounter counter;
    model->calc(*d, x, uu);
    model->calcDiff(*d, x, uu);
    EXPECT_EQ(counter.count(), 0u) << s.name << " " << name << " running";
    const AllocationCounter counter2;
    model->calc(*d, x);
    model->calcDiff(*d, x);
    EXPECT_EQ(counter2.count(), 0u) << s.name << " " << name << " terminal";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ActionScenes, ::testing::ValuesIn(ocpSceneNames()),
                         [](const auto& info) { return info.param; });

// Impulse models exist only where there are contacts: the scenes with contacts.
class ContactActionScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(ContactActionScenes, ImpulseMatchesNumDiff) {
  const OcpScene s = makeOcpScene(GetParam());
  std::mt19937 rng(9);
  const VectorX x = randomStateNear(s, rng);
  for (double e : {0.0, 0.5}) {
    ActionModelImpulse model(s.state, s.contacts, richCosts(s, 0, true), e);
    const VectorX u0(0);
    compareWithNumDiff(model, x, &u0, s.name + " impulse e=" + std::to_string(e));
    compareWithNumDiff(model, x, nullptr, s.name + " impulse terminal");
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ContactActionScenes,
                         ::testing::Values("quadruped_3d", "humanoid_6d", "hopper_planar"),
                         [](const auto& info) { return info.param; });

// The single formulation's dynamics (forces as decision variables, u = [u_τ; λ]): Euler and RK4
// against finite differences, with every residual (the contact ones reading λ from u); at the KKT
// forces it reproduces the KKT acceleration; calc and calcDiff allocate nothing.
std::shared_ptr<DiffActionForcesFwd> makeForces(const OcpScene& s, bool terminal = false) {
  std::vector<RigidContact> contacts = s.contacts;
  int nc = 0;
  for (auto& k : contacts) {
    k.kp = k.kd = 0.0;  // gains belong to the KKT dynamics
    nc += k.dim();
  }
  OcpScene t = s;
  t.contacts = contacts;
  return std::make_shared<DiffActionForcesFwd>(
      s.state, *s.actuation,
      richCosts(t, s.actuation->nu() + nc, false, terminal, ContactQuantity::Decision), contacts);
}

TEST_P(ContactActionScenes, ForcesAsDecisionVariablesMatchNumDiff) {
  const OcpScene s = makeOcpScene(GetParam());
  std::mt19937 rng(13);
  const VectorX x = randomStateNear(s, rng);
  auto diff = makeForces(s);
  ASSERT_EQ(diff->nu(), diff->nuTorque() + diff->nc());
  const VectorX u = randomVector(rng, diff->nu(), 5.0);
  compareWithNumDiff(IntegratedActionEuler(diff, 0.02), x, &u, s.name + " forces euler");
  compareWithNumDiff(IntegratedActionRK4(diff, 0.02), x, &u, s.name + " forces rk4");
  compareWithNumDiff(IntegratedActionEuler(makeForces(s, true), 0.0), x, nullptr, s.name + " forces terminal");
  VectorX lo, hi;
  diff->controlLimits(lo, hi);
  ASSERT_EQ(lo.size(), diff->nu());
  EXPECT_TRUE(std::isinf(hi[diff->nu() - 1])) << "the forces are not bounded";
}

TEST_P(ContactActionScenes, ForcesAtTheKktSolutionGiveTheKktAcceleration) {
  const OcpScene s = makeOcpScene(GetParam());
  std::mt19937 rng(17);
  const VectorX x = randomStateNear(s, rng);
  auto forces = makeForces(s);
  DiffActionContactFwd kkt(s.state, *s.actuation, richCosts(s, s.actuation->nu(), false), forces->contacts());
  const VectorX ut = randomVector(rng, s.actuation->nu(), 2.0);
  auto dk = kkt.createData();
  kkt.calc(*dk, x, ut);
  VectorX u(forces->nu());
  u << ut, dk->contact->lambda;
  auto df = forces->createData();
  forces->calc(*df, x, u);
  EXPECT_LT((df->xout - dk->xout).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + dk->xout.norm())) << s.name;
  EXPECT_LT((df->contact->lambda - dk->contact->lambda).norm(), 1e-15) << "λ is copied for the residuals";
}

TEST_P(ContactActionScenes, ForcesModelDoesNotAllocate) {
  const OcpScene s = makeOcpScene(GetParam());
  std::mt19937 rng(19);
  const VectorX x = randomStateNear(s, rng);
  for (const char* kind : {"euler", "rk4"}) {
    std::shared_ptr<ActionModel> m;
    if (std::string(kind) == "euler") m = std::make_shared<IntegratedActionEuler>(makeForces(s), 0.01);
    else m = std::make_shared<IntegratedActionRK4>(makeForces(s), 0.01);
    const VectorX u = randomVector(rng, m->nu());
    auto d = m->createData();
    m->calc(*d, x, u);
    m->calcDiff(*d, x, u);
    const AllocationCounter counter;
    m->calc(*d, x, u);
    m->calcDiff(*d, x, u);
    EXPECT_EQ(counter.count(), 0u) << s.name << " " << kind;
  }
}

TEST(Actions, ForcesModelRefusesGains) {
  const OcpScene s = makeOcpScene("hopper_planar");
  std::vector<RigidContact> contacts = s.contacts;
  contacts[0].kd = 10.0;
  int nc = 0;
  for (const auto& k : contacts) nc += k.dim();
  const auto make = [&](const std::vector<RigidContact>& ks, int nu) {
    DiffActionForcesFwd m(s.state, *s.actuation, std::make_shared<CostSum>(s.state, nu), ks);
  };
  EXPECT_THROW(make(contacts, s.actuation->nu() + nc), mcop::Error);
  EXPECT_THROW(make(s.contacts, s.actuation->nu()), mcop::Error)
      << "costs sized for the torques only";
}

// Gauss–Newton is exact for affine residuals: Euler on the fixed arm with state and control costs.
TEST(Actions, EulerHessiansMatchNumDiffForAffineResiduals) {
  const OcpScene s = makeOcpScene("arm7");
  const int nu = s.actuation->nu();
  auto costs = std::make_shared<CostSum>(s.state, nu);
  std::mt19937 rng(4);
  VectorX xref = randomStateNear(s, rng);
  costs->add("state", std::make_shared<ResidualState>(s.state, xref, nu), 2.0);
  costs->add("control", std::make_shared<ResidualControl>(s.state, randomVector(rng, nu)), 0.1);
  auto diff = makeDiff(s, costs);
  IntegratedActionEuler euler(diff, 0.05);
  const VectorX x = randomStateNear(s, rng), u = randomVector(rng, nu);
  compareWithNumDiff(euler, x, &u, "arm7 euler affine", true);
  IntegratedActionEuler terminal(diff, 0.0);
  compareWithNumDiff(terminal, x, nullptr, "arm7 euler affine terminal", true);
}

// RK4's local error is O(dt⁵): halving dt divides the one-step error (against RK4 with 2000
// sub-steps as the reference) by ≈ 32 (Hairer, Nørsett & Wanner, Solving ODEs I, §II.3).
TEST(Actions, RK4HasFourthOrderAccuracy) {
  UrdfOptions o;
  o.root = RootJoint::Fixed;
  o.packagesFromEnvironment = false;
  auto model = std::make_shared<const Model>(
      buildModelFromUrdf(assetPath("two_link_pendulum.urdf").string(), o, nullptr));
  auto state = std::make_shared<StateMultibody>(model);
  const Actuation act = Actuation::full(*model);
  auto diff = std::make_shared<DiffActionFreeFwd>(state, act,
                                                  std::make_shared<CostSum>(state, act.nu()));
  VectorX x(state->nx());
  x << 0.8, -0.5, 1.0, -2.0;
  const VectorX u = VectorX::Constant(act.nu(), 0.3);
  auto step = [&](double dt, int n) {
    IntegratedActionRK4 rk(diff, dt / n);
    auto d = rk.createData();
    VectorX xi = x;
    for (int i = 0; i < n; ++i) {
      rk.calc(*d, xi, u);
      xi = d->xnext;
    }
    return xi;
  };
  std::vector<double> errors;
  for (double dt : {0.1, 0.05, 0.025}) errors.push_back((step(dt, 1) - step(dt, 2000)).norm());
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double ratio = errors[i] / errors[i + 1];
    EXPECT_GT(ratio, 24.0) << "error " << errors[i] << " → " << errors[i + 1];
    EXPECT_LT(ratio, 40.0) << "error " << errors[i] << " → " << errors[i + 1];
  }
  // Euler (semi-implicit) for contrast: local error O(dt²), ratio ≈ 4.
  IntegratedActionEuler eu(diff, 0.05), eu2(diff, 0.025);
  auto de = eu.createData(), de2 = eu2.createData();
  eu.calc(*de, x, u);
  eu2.calc(*de2, x, u);
  const double e1 = (de->xnext - step(0.05, 2000)).norm();
  const double e2 = (de2->xnext - step(0.025, 2000)).norm();
  EXPECT_GT(e1 / e2, 3.0);
  EXPECT_LT(e1 / e2, 5.0);
}

}  // namespace
}  // namespace mcop::test
