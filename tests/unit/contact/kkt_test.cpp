// Forward dynamics under rigid contacts (Gauss's principle / KKT), checked against oracles that do
// not use the library's contact code: the constraint J v̇ + J̇ v = 0, J̇ v as the time derivative of
// the contact velocity J(q ⊕ t v) v, the Jacobian as the derivative of the contact placement, the
// null-space solution of Gauss's least-constraint problem, inverse dynamics (RNEA), Newton–Euler
// for the whole robot (momentum rate = contact + gravity wrenches), static equilibrium (the feet
// carry the weight), and Pinocchio 3.7's numbers for solo12 (../shared/references).
#include <gtest/gtest.h>

#include <Eigen/QR>

#include "contact_fixtures.hpp"
#include <fstream>
#include <nlohmann/json.hpp>
#include "mcop/lie/se3.hpp"

namespace mcop::test {
namespace {

constexpr int kStates = 3;

class Kkt : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    scene_ = makeScene(GetParam());
    if (!scene_) GTEST_SKIP() << GetParam() << ": ../shared is absent";
  }
  const Model& model() const { return *scene_->model; }
  Scene& scene() { return *scene_; }
  std::vector<State> states(unsigned seed) const {
    std::mt19937 rng(seed);
    std::vector<State> out;
    for (int s = 0; s < kStates; ++s) out.push_back(randomState(model(), rng));
    return out;
  }

 private:
  std::optional<Scene> scene_;
};

/// One contactDynamics call on fresh workspaces.
struct Solve {
  ContactStatus status;
  VectorX ddq, lambda, gamma;
  MatrixX J;
  std::vector<int> rowOffset;
};
Solve solve(const Model& m, const std::vector<RigidContact>& contacts, const VectorX& q,
            const VectorX& v, const VectorX& tau, double damping = 0.0) {
  Data d(m);
  ContactData cd(m, contacts);
  const ContactStatus st = contactDynamics(m, d, contacts, cd, q, v, tau, damping);
  return {st, cd.ddq, cd.lambda, cd.gamma, cd.Jc, cd.rowOffset};
}

TEST_P(Kkt, ConstraintAccelerationVanishes) {
  const Model& m = model();
  for (const State& s : states(11)) {
    const Solve r = solve(m, scene().contacts, s.q, s.v, s.tau);
    ASSERT_EQ(r.status, ContactStatus::Ok);
    const VectorX Jddq = r.J * r.ddq;
    const double res = (Jddq + r.gamma).norm();
    EXPECT_LE(res, 1e-10 * (1.0 + r.gamma.norm() + Jddq.norm()))
        << "|J v̇ + J̇ v| = " << res << ", |J̇ v| = " << r.gamma.norm();
  }
}

// The contact "positions" in the rows of the constraint, whose derivative along δ is J δ: the world
// point (3D; x and z for planar) or the log of the frame relative to its placement at q0 (6D).
VectorX contactPositions(const Model& m, const std::vector<RigidContact>& contacts,
                         const std::vector<int>& rowOffset, int nc, const VectorX& q0,
                         const VectorX& q) {
  Data d0(m), d(m);
  forwardKinematics(m, d0, q0);
  forwardKinematics(m, d, q);
  VectorX out(nc);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const RigidContact& k = contacts[c];
    const int r = rowOffset[c];
    const SE3 oMf = d.oMi[k.joint] * k.placement;
    if (k.type == ContactType::Flat6D) {
      const SE3 oMf0 = d0.oMi[k.joint] * k.placement;
      out.segment<6>(r) = lie::log6(oMf0.inverse() * oMf);
    } else {
      // A point; for a loop closure the relative position p_A − p_B.
      Vector3 p = oMf.p;
      if (k.isLoop()) p -= (d.oMi[k.joint2] * k.placement2).p;
      if (k.type == ContactType::Point3D) {
        out.segment<3>(r) = p;
      } else {
        out[r] = p.x();
        out[r + 1] = p.z();
      }
    }
  }
  return out;
}

TEST_P(Kkt, JacobianIsTheDerivativeOfTheContactPlacement) {
  const Model& m = model();
  for (const State& s : states(12)) {
    const Solve r = solve(m, scene().contacts, s.q, s.v, s.tau);
    const int nc = static_cast<int>(r.J.rows());
    const MatrixX fd = fdConfiguration(m, s.q, 1e-6, [&](const VectorX& qq) {
      return contactPositions(m, scene().contacts, r.rowOffset, nc, s.q, qq);
    });
    expectMatrixNear(r.J, fd, 1e-7 * (1.0 + scaleOf(r.J)), "Jc vs d(placement)/dq");
  }
}

TEST_P(Kkt, DriftIsTheTimeDerivativeOfTheContactVelocity) {
  // Along q(t) = q ⊕ t v (constant tangent velocity v, so v̇ = 0): d/dt [J(q(t)) v] = J̇ v, which is
  // the classical acceleration for 3D / planar rows and the spatial one for 6D rows.
  const Model& m = model();
  for (const State& s : states(13)) {
    const Solve r = solve(m, scene().contacts, s.q, s.v, s.tau);
    const VectorX fd = fdTime(1e-3, [&](double t) {
      return VectorX(solve(m, scene().contacts, integrate(m, s.q, t * s.v), s.v, s.tau).J * s.v);
    });
    expectMatrixNear(r.gamma, fd, 1e-10 * (1.0 + scaleOf(fd)), "gamma (zero gains) vs d/dt(J v)");
  }
}

TEST_P(Kkt, BaumgarteTermsAddToTheDrift) {
  // γ(kp, kd) − γ(0, 0) = kd · J v + kp · err, err = p − p_ref (3D, planar x z) or
  // log6(refᵀ oMf) (6D).
  const Model& m = model();
  const double kp = 10.0, kd = 3.0;
  std::mt19937 rng(14);
  for (int n = 0; n < kStates; ++n) {
    const State s = randomState(m, rng);
    const VectorX qref = integrate(m, s.q, randomVector(rng, m.nv, 0.05));
    Scene g = *makeScene(GetParam(), kp, kd);
    setReferencesAt(m, g.contacts, qref);
    const Solve r0 = solve(m, scene().contacts, s.q, s.v, s.tau);
    const Solve r = solve(m, g.contacts, s.q, s.v, s.tau);
    const VectorX err = contactPositions(m, g.contacts, r.rowOffset, int(r.J.rows()), qref, s.q);
    VectorX expected = kd * (r0.J * s.v) + kp * err;
    // contactPositions gives p itself on point rows: subtract p_ref there.
    const VectorX pref = contactPositions(m, g.contacts, r.rowOffset, int(r.J.rows()), qref, qref);
    for (std::size_t c = 0; c < g.contacts.size(); ++c)
      if (g.contacts[c].type != ContactType::Flat6D) {
        const int row = r.rowOffset[c], dim = g.contacts[c].dim();
        expected.segment(row, dim) -= kp * pref.segment(row, dim);
      }
    expectMatrixNear(r.gamma - r0.gamma, expected, 1e-10 * (1.0 + scaleOf(expected)),
                     "gamma(kp, kd) - gamma(0, 0)");
  }
}

TEST_P(Kkt, AccelerationIsTheMinimiserOfGaussProblem) {
  const Model& m = model();
  Data d(m);
  const VectorX zero = VectorX::Zero(m.nv);
  for (const State& s : states(15)) {
    const Solve r = solve(m, scene().contacts, s.q, s.v, s.tau);
    const MatrixX M = crba(m, d, s.q);
    const VectorX h = rnea(m, d, s.q, s.v, zero);
    const VectorX ddqFree = M.ldlt().solve(s.tau - h);
    const VectorX ref = gaussMinimiser(M, r.J, r.gamma, ddqFree);
    expectMatrixNear(r.ddq, ref, 1e-9 * (1.0 + scaleOf(ref)), "ddq vs null-space Gauss minimiser");
  }
}

TEST_P(Kkt, InverseDynamicsBalancesTheContactForces) {
  // M v̇ + h = τ + Jᵀ λ, the left side by RNEA.
  const Model& m = model();
  Data d(m);
  for (const State& s : states(16)) {
    const Solve r = solve(m, scene().contacts, s.q, s.v, s.tau);
    const VectorX lhs = rnea(m, d, s.q, s.v, r.ddq);
    const VectorX rhs = s.tau + r.J.transpose() * r.lambda;
    expectMatrixNear(lhs, rhs, 1e-9 * (1.0 + scaleOf(lhs) + scaleOf(s.tau)),
                     "rnea(q, v, ddq) vs tau + J^T lambda");
  }
}

TEST_P(Kkt, NewtonEulerForTheWholeRobot) {
  // With no actuation on the root, the rate of the robot's momentum about the world origin equals
  // the sum of the contact wrenches and the weight [m g; c × m g]. For a planar root only the
  // in-plane components (fx, fz, ny) hold: the joint supplies the others.
  const Model& m = model();
  Data d(m);
  for (const State& s0 : states(17)) {
    State s = s0;
    s.tau.head(scene().unactuated).setZero();
    const Solve r = solve(m, scene().contacts, s.q, s.v, s.tau);
    const VectorX rate = fdTime(1e-3, [&](double t) {
      return VectorX(momentumAtOrigin(m, integrate(m, s.q, t * s.v), s.v + t * r.ddq));
    });
    ContactData cd(m, scene().contacts);
    Vector6 wrench = contactWrenchAtOrigin(m, scene().contacts, cd, s.q, r.lambda);
    const Vector3 c = centerOfMass(m, d, s.q);
    const Vector3 weight = m.totalMass() * m.gravity.head<3>();
    wrench.head<3>() += weight;
    wrench.tail<3>() += c.cross(weight);
    VectorX got = rate, expected = wrench;
    if (scene().unactuated == 3) {
      got = Eigen::Vector3d(rate[0], rate[2], rate[4]);
      expected = Eigen::Vector3d(wrench[0], wrench[2], wrench[4]);
    }
    expectMatrixNear(got, expected, 1e-9 * (1.0 + scaleOf(expected)),
                     "momentum rate vs contact + gravity wrench");
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Kkt, ::testing::ValuesIn(sceneNames()),
                         [](const auto& info) { return info.param; });

// ---- static equilibrium --------------------------------------------------------------------------

/// The hopper's standing posture pitched about the root so that its centre of mass is exactly
/// above foot_contact (one point foot can only hold the robot still there).
VectorX balancedHopper(const Scene& s) {
  const Model& m = *s.model;
  Data d(m);
  auto offset = [&](double th) {
    VectorX q = s.posture;
    q[2] = std::cos(th), q[3] = std::sin(th);
    forwardKinematics(m, d, q);
    const RigidContact& k = s.contacts[0];
    return centerOfMass(m, d, q).x() - (d.oMi[k.joint] * k.placement).p.x();
  };
  double a = 0.0, b = 0.1, fa = offset(a), fb = offset(b);
  for (int it = 0; it < 50 && std::abs(fb) > 1e-15; ++it) {
    const double c = b - fb * (b - a) / (fb - fa);
    a = b, fa = fb, b = c, fb = offset(b);
  }
  VectorX q = s.posture;
  q[2] = std::cos(b), q[3] = std::sin(b);
  return q;
}

/// Solve g(q) = Sᵀ τ_a + Jᵀ λ by least squares over [Sᵀ Jᵀ] (S selects the actuated dofs), apply
/// those torques at rest, and check that the robot stays still and its contacts carry its weight.
/// With damping μ (rank-deficient sets) the constraint holds up to μ λ, so the tolerance is looser
/// and the split of λ between redundant rows is not unique (not compared).
void checkEquilibrium(const Scene& s, const VectorX& q, double damping) {
  const Model& m = *s.model;
  const VectorX zero = VectorX::Zero(m.nv);
  Data d(m);
  const VectorX g = rnea(m, d, q, zero, zero);
  const MatrixX J = solve(m, s.contacts, q, zero, zero).J;
  const int na = m.nv - s.unactuated, nc = static_cast<int>(J.rows());
  MatrixX A = MatrixX::Zero(m.nv, na + nc);
  A.bottomLeftCorner(na, na).setIdentity();
  A.rightCols(nc) = J.transpose();
  const VectorX x = A.completeOrthogonalDecomposition().solve(g);
  ASSERT_LE((A * x - g).norm(), 1e-10 * g.norm()) << "no equilibrium at this posture";
  VectorX tau = zero;
  tau.tail(na) = x.head(na);
  const Solve r = solve(m, s.contacts, q, zero, tau, damping);
  ASSERT_EQ(r.status, ContactStatus::Ok);
  const double tol = damping > 0.0 ? 1e-6 : 1e-8;
  const MatrixX M = crba(m, d, q);
  expectMatrixNear(r.ddq, zero, tol * scaleOf(M.ldlt().solve(g)), "ddq at equilibrium");
  if (damping == 0.0)
    expectMatrixNear(r.lambda, x.tail(nc), tol * (1.0 + scaleOf(x)), "lambda vs static forces");
  ContactData cd(m, s.contacts);
  const Vector6 w = contactWrenchAtOrigin(m, s.contacts, cd, q, r.lambda);
  const double weight = m.totalMass() * 9.81;
  EXPECT_NEAR(w[2], weight, tol * weight) << "sum of vertical contact forces vs m g";
  EXPECT_NEAR(w[0], 0.0, tol * weight);
  EXPECT_NEAR(w[1], 0.0, tol * weight);
}

class Equilibrium : public ::testing::TestWithParam<std::string> {};

TEST_P(Equilibrium, EquilibriumTorquesHoldTheRobotAndFeetCarryTheWeight) {
  const Scene s = *makeScene(GetParam());
  checkEquilibrium(s, GetParam() == "hopper_planar" ? balancedHopper(s) : s.posture, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Postures, Equilibrium,
                         ::testing::Values("hopper_planar", "quadruped_3d", "humanoid_6d"),
                         [](const auto& info) { return info.param; });

TEST(EquilibriumFlatFoot, HopperStandsOnToeAndHeelWithDamping) {
  // In its `standing` posture the hopper's COM lies between heel and toe (not above
  // foot_contact): flat on toe + heel it can stand still, but those 4 planar rows have rank 3,
  // so the solve needs damping.
  Scene s = *makeScene("hopper_planar");
  s.contacts = {makeContact(*s.model, "toe", ContactType::Planar),
                makeContact(*s.model, "heel", ContactType::Planar)};
  const VectorX zero = VectorX::Zero(s.model->nv);
  EXPECT_EQ(solve(*s.model, s.contacts, s.posture, zero, zero).status,
            ContactStatus::RankDeficient);
  checkEquilibrium(s, s.posture, 1e-9);
}

// ---- Pinocchio reference -------------------------------------------------------------------------

TEST(KktReference, Solo12MatchesPinocchio) {
  const auto path = sharedReference("contact-solo12-8.json");
  const auto scene = makeScene("solo12_3d");
  if (path.empty() || !scene) GTEST_SKIP() << "../shared is absent";
  std::ifstream in(path);
  const nlohmann::json ref = nlohmann::json::parse(in);
  const Model& m = *scene->model;
  VectorX q(m.nq), v(m.nv), tau(m.nv);
  // By name: the root's slices, then each joint's.
  const auto& root = ref["root"];
  const JointModel& rj = m.joints[m.getJointId("root_joint")];
  for (int k = 0; k < 7; ++k) q[rj.idx_q + k] = root["q"][k].get<double>();
  for (int k = 0; k < 6; ++k) {
    v[rj.idx_v + k] = root["v"][k].get<double>();
    tau[rj.idx_v + k] = root["tau"][k].get<double>();
  }
  std::vector<int> pinocchioIdx(static_cast<std::size_t>(m.nv), -1);
  for (int k = 0; k < 6; ++k) pinocchioIdx[rj.idx_v + k] = k;
  int offset = 6;
  for (const auto& name : ref["joints"]) {
    const std::string jname = name.get<std::string>();
    const auto& jv = ref["by_joint"][jname];
    const JointModel& jm = m.joints[m.getJointId(jname)];
    ASSERT_EQ(static_cast<int>(jv["v"].size()), jm.nv) << jname;
    for (int k = 0; k < jm.nq; ++k) q[jm.idx_q + k] = jv["q"][k].get<double>();
    for (int k = 0; k < jm.nv; ++k) {
      v[jm.idx_v + k] = jv["v"][k].get<double>();
      tau[jm.idx_v + k] = jv["tau"][k].get<double>();
      pinocchioIdx[jm.idx_v + k] = offset++;
    }
  }
  ASSERT_EQ(offset, m.nv);
  std::vector<RigidContact> contacts;
  for (const auto& c : ref["contacts"])
    contacts.push_back(makeContact(m, c.get<std::string>(), ContactType::Point3D));
  const Solve r = solve(m, contacts, q, v, tau);
  ASSERT_EQ(r.status, ContactStatus::Ok);
  const std::vector<double> aba = ref["contact_aba"].get<std::vector<double>>();
  VectorX expected(m.nv);
  for (int k = 0; k < m.nv; ++k) expected[k] = aba[static_cast<std::size_t>(pinocchioIdx[k])];
  expectMatrixNear(r.ddq, expected, 1e-9 * scaleOf(expected), "contact_aba vs Pinocchio");
  VectorX forces(r.lambda.size());
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const std::vector<double> f = ref["forces"][contacts[c].frameName].get<std::vector<double>>();
    ASSERT_EQ(f.size(), 3u);
    forces.segment<3>(r.rowOffset[c]) = Eigen::Vector3d(f[0], f[1], f[2]);
  }
  expectMatrixNear(r.lambda, forces, 1e-9 * scaleOf(forces), "forces (LWA) vs Pinocchio");
}

}  // namespace
}  // namespace mcop::test
