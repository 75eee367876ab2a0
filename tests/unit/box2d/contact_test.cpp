// Contacts in the Box2D mirror against our contact and impulse dynamics: the planar hopper and
// the planar biped standing still (ground force and centre of pressure against our KKT forces)
// and landing (the impact impulse and the post-impact velocities against our impulse dynamics).
//
// Tolerances: Box2D 2.4.1 measured on this machine class (../shared/ANCHORS.md): standing with a
// PD hold, ground force within 8e-4 N after warm-up (we assert 1e-3·m·g after 50 steps, the
// centre of pressure within 1 mm); articulated impact impulses within 0.008 % with 50 velocity
// iterations (we assert 0.5 %) and post-impact velocities within 1e-3.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <iostream>

#include "box2d_fixtures.hpp"
#include "mcop/algorithms/jacobian.hpp"
#include "mcop/box2d/replay.hpp"
#include "mcop/algorithms/rnea.hpp"
#include "mcop/contact/contact_dynamics.hpp"
#include "mcop/ocp/actuation.hpp"

namespace mcop::test {
namespace {

using box2d::Mirror;
using box2d::MirrorOptions;

struct Scene {
  std::shared_ptr<const Model> model;
  std::vector<std::string> contacts;
  VectorX q;  ///< feet on z = 0
};

/// The hopper in its SRDF `standing` posture (heel and toe on z = 0).
Scene hopper(std::vector<std::string> contacts) {
  Scene s{planarModel("planar_hopper.urdf", RootJoint::Planar), std::move(contacts), VectorX()};
  s.q.resize(7);
  s.q << 0.0, 0.964269, 1.0, 0.0, -0.3, 0.6, -0.3;
  return s;
}

/// The biped with its legs spread (left hip 0.3, right hip −0.6, both knees 0.3: the right
/// thigh at the left shin's angle and vice versa, so both point feet are at the same height,
/// ±0.344 m from the hip) and the torso upright; the root height puts the feet on z = 0.
Scene biped() {
  Scene s{planarModel("planar_biped.urdf", RootJoint::Planar), {"left_foot", "right_foot"}, VectorX()};
  const Model& m = *s.model;
  s.q = neutral(m);
  s.q[m.joints[static_cast<std::size_t>(m.getJointId("left_hip"))].idx_q] = 0.3;
  s.q[m.joints[static_cast<std::size_t>(m.getJointId("right_hip"))].idx_q] = -0.6;
  s.q[m.joints[static_cast<std::size_t>(m.getJointId("left_knee"))].idx_q] = 0.3;
  s.q[m.joints[static_cast<std::size_t>(m.getJointId("right_knee"))].idx_q] = 0.3;
  Data d(m);
  forwardKinematics(m, d, s.q);
  s.q[1] = -updateFramePlacement(m, d, m.getFrameId("left_foot")).p.z();
  return s;
}

MirrorOptions withGround(const Scene& s, double mu) {
  MirrorOptions o;
  o.ground = true;
  for (const auto& c : s.contacts) o.contacts.push_back({c, mu, 0.0});
  o.actuation = ocp::Actuation::floatingBase(*s.model).matrix();
  return o;
}

/// Rows (x, z) of every contact's LOCAL_WORLD_ALIGNED point Jacobian (2 nc × nv).
MatrixX contactJacobian(const Model& m, const VectorX& q, const std::vector<std::string>& frames) {
  Data d(m);
  MatrixX J(2 * frames.size(), m.nv);
  Matrix6X Jf(6, m.nv);
  for (std::size_t c = 0; c < frames.size(); ++c) {
    Jf.setZero();
    computeFrameJacobian(m, d, q, m.getFrameId(frames[c]), ReferenceFrame::LOCAL_WORLD_ALIGNED, Jf);
    J.row(2 * c) = Jf.row(0);
    J.row(2 * c + 1) = Jf.row(2);
  }
  return J;
}

TEST(Box2DContacts, StandingStillGroundForceAndCentreOfPressureMatchOurKKT) {
  for (const Scene& s : {hopper({"heel", "toe"}), biped()}) {
    const Model& m = *s.model;
    SCOPED_TRACE(m.name);
    const auto act = ocp::Actuation::floatingBase(m);
    const MatrixX S = act.matrix();
    // Our static KKT solution: S u + Jcᵀ λ = g(q) at v̇ = 0 (minimum norm [u; λ]; the hopper's two
    // points on one foot leave the split of the x forces free, not their sum or the CoP).
    Data d(m);
    const VectorX g = computeGeneralizedGravity(m, d, s.q);
    const MatrixX J = contactJacobian(m, s.q, s.contacts);
    MatrixX A(m.nv, S.cols() + J.rows());
    A << S, J.transpose();
    const VectorX y = A.completeOrthogonalDecomposition().solve(g);
    ASSERT_LT((A * y - g).norm(), 1e-9) << "no static equilibrium in this posture";
    const VectorX u0 = y.head(S.cols()), lambda = y.tail(J.rows());
    Vector3 total = Vector3::Zero();
    double copOurs = 0.0, fz = 0.0;
    forwardKinematics(m, d, s.q);
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      total += Vector3(lambda[2 * c], 0.0, lambda[2 * c + 1]);
      copOurs += updateFramePlacement(m, d, m.getFrameId(s.contacts[c])).p.x() * lambda[2 * c + 1];
      fz += lambda[2 * c + 1];
    }
    copOurs /= fz;
    const double weight = m.totalMass() * 9.81;
    ASSERT_NEAR(total.z(), weight, 1e-9 * weight);  // an identity, not a check of Box2D

    // Box2D: our torques plus a small PD on the actuated joints, 50 steps of 1 ms.
    Mirror b(s.model, withGround(s, 1.0));
    VectorX x0 = VectorX::Zero(m.nq + m.nv);
    x0.head(m.nq) = s.q;
    b.reset(x0);
    const auto& dofs = act.dofs();
    for (int k = 0; k < 50; ++k) {
      const VectorX x = b.state();
      VectorX u = u0;
      for (std::size_t i = 0; i < dofs.size(); ++i) {
        const int jq = m.joints[static_cast<std::size_t>(m.jointOfDof[static_cast<std::size_t>(dofs[i])])].idx_q;
        u[static_cast<Eigen::Index>(i)] += 20.0 * (s.q[jq] - x[jq]) - 2.0 * x[m.nq + dofs[i]];
      }
      b.step(u);
    }
    Vector3 boxTotal = Vector3::Zero();
    double copBox = 0.0, fzBox = 0.0;
    for (const auto& f : b.contactForces()) {
      EXPECT_TRUE(f.active) << f.frame << " does not touch";
      boxTotal += f.force;
      copBox += f.point.x() * f.force.z();
      fzBox += f.force.z();
    }
    copBox /= fzBox;
    std::cout << "[measured] " << m.name << " standing: |F_Box2D - F_ours| " << (boxTotal - total).norm()
              << " N (m g = " << weight << " N), CoP " << std::abs(copBox - copOurs) * 1e3 << " mm\n";
    EXPECT_LT((boxTotal - total).norm(), 1e-3 * weight)
        << "Box2D " << boxTotal.transpose() << ", ours " << total.transpose();
    EXPECT_NEAR(copBox, copOurs, 1e-3);
  }
}

TEST(Box2DContacts, LandingImpulseAndPostImpactVelocitiesMatchOurImpulseDynamics) {
  // Dropped with passive joints (τ = 0) onto μ = 2 (the impulse stays inside the cone): the first
  // Box2D step in which the feet touch resolves the impact. Ours at Box2D's pre-impact state:
  // v⁻ = v + h ABA(q, v, 0) (that step's free motion), Λ and v⁺ from impulseDynamics (e = 0).
  // Box2D solves joints and contacts together by sequential impulses (Gauss–Seidel). The hopper
  // (one chain, one contact) converges within Box2D's default 50 velocity iterations; the biped,
  // whose two feet close a loop through the ground, leaves 2.2e-3 m/s there and converges below
  // 1e-3 m/s with 200 (measured), so it is checked at both: the gap is the iteration count.
  struct Case {
    Scene s;
    int iterations;
    double velocityTol;
  };
  for (const Case& cs : {Case{hopper({"foot_contact"}), 50, 1e-3}, Case{biped(), 50, 3e-3},
                         Case{biped(), 200, 1e-3}}) {
    const Scene& s = cs.s;
    const int iterations = cs.iterations;
    const Model& m = *s.model;
    SCOPED_TRACE(m.name + " with " + std::to_string(iterations) + " velocity iterations");
    MirrorOptions lo = withGround(s, 2.0);
    lo.velocityIterations = iterations;
    Mirror b(s.model, lo);
    VectorX x0 = VectorX::Zero(m.nq + m.nv);
    x0.head(m.nq) = s.q;
    x0[1] += 0.02;
    x0[m.nq + 0] = 0.3;   // forward
    x0[m.nq + 1] = -0.8;  // down
    b.reset(x0);
    VectorX pre;
    bool touched = false;
    for (int k = 0; k < 200 && !touched; ++k) {
      pre = b.state();
      b.stepTau(VectorX::Zero(m.nv));
      const auto active = b.lastActive();
      touched = std::find(active.begin(), active.end(), true) != active.end();
      if (touched) {
        for (std::size_t c = 0; c < active.size(); ++c) ASSERT_TRUE(active[c]) << "the feet touch one by one";
      }
    }
    ASSERT_TRUE(touched);
    const VectorX post = b.state();
    const auto impulses = b.lastImpulses();

    Data d(m);
    const double h = b.dt();
    const VectorX q = pre.head(m.nq);
    const VectorX vminus = pre.tail(m.nv) + h * aba(m, d, q, pre.tail(m.nv), VectorX::Zero(m.nv));
    std::vector<RigidContact> contacts;
    for (const auto& c : s.contacts) contacts.push_back(makeContact(m, c, ContactType::Planar));
    ContactData cd(m, contacts);
    ASSERT_EQ(impulseDynamics(m, d, contacts, cd, q, vminus), ContactStatus::Ok);
    VectorX theirs(2 * impulses.size());
    for (std::size_t c = 0; c < impulses.size(); ++c) theirs.segment<2>(2 * c) << impulses[c].x(), impulses[c].z();
    ASSERT_GT(cd.impulse.norm(), 0.1) << "a real impact";
    EXPECT_LT((theirs - cd.impulse).norm(), 5e-3 * cd.impulse.norm())
        << "Box2D " << theirs.transpose() << ", ours " << cd.impulse.transpose();
    for (std::size_t c = 0; c < impulses.size(); ++c)  // inside the cone, so Box2D did not slip
      EXPECT_LT(std::abs(cd.impulse[2 * c]), 2.0 * cd.impulse[2 * c + 1]);
    // post-impact velocities: of every body's centre of mass (m/s), both at the pre-impact q
    VectorX xb(m.nq + m.nv), xo(m.nq + m.nv);
    xb << q, post.tail(m.nv);
    xo << q, cd.vplus;
    double worst = 0.0;
    Data db(m), dO(m);
    forwardKinematics(m, db, q, post.tail(m.nv));
    forwardKinematics(m, dO, q, cd.vplus);
    for (int i = 1; i < m.njoints; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const Vector3& c = m.inertias[ui].lever;
      const Vector3 vb = db.oMi[ui].R * (db.v[ui].head<3>() + db.v[ui].tail<3>().cross(c));
      const Vector3 vo = dO.oMi[ui].R * (dO.v[ui].head<3>() + dO.v[ui].tail<3>().cross(c));
      worst = std::max(worst, (vb - vo).norm());
    }
    std::cout << "[measured] " << m.name << " landing (" << iterations << " iterations): impulse "
              << 100 * (theirs - cd.impulse).norm() / cd.impulse.norm() << " %, body velocities " << worst
              << " m/s\n";
    EXPECT_LT(worst, cs.velocityTol) << "Box2D v⁺ " << post.tail(m.nv).transpose() << "\nours  v⁺ "
                           << cd.vplus.transpose();
  }
}

TEST(Box2DContacts, AReplayMatchesOurImpulseKnotToBox2DsImpact) {
  // The hopper dropped from rest, its sole 4.905 cm up: with passive joints every body falls
  // together and the sole touches at t = ½-g-t² = 0.1 s, knot 10 of 10 ms knots, which we make an
  // impulse knot (dt = 0) holding our Λ = impulseDynamics at that state. The replay finds Box2D's
  // first touch nearest in time and compares: Box2D's impact step also carries that step's
  // gravity and joint impulses (O(m g dt) ≈ 0.08 N·s here), hence 5 %; our Λ doubled (a
  // fixture) or put at a knot where Box2D does not touch fails.
  Scene s = hopper({"foot_contact"});
  const Model& m = *s.model;
  const double g = 9.81, h = 0.5 * g * 0.1 * 0.1;
  box2d::Trajectory t;
  auto state = [&](double time) {
    VectorX x = VectorX::Zero(m.nq + m.nv);
    x.head(m.nq) = s.q;
    x[1] += h - 0.5 * g * time * time;
    const VectorX v = (VectorX(3) << 0.0, -g * time, 0.0).finished();  // world = local: pitch 0
    x.segment(m.nq, 3) = v;
    return x;
  };
  for (int k = 0; k <= 10; ++k) t.xs.push_back(state(0.01 * k));
  for (int k = 0; k < 10; ++k) {
    t.us.push_back(VectorX::Zero(3));
    t.dts.push_back(0.01);
  }
  // the impulse knot: x⁺ after it, then 5 knots of standing (controls zero; not compared)
  std::vector<RigidContact> contacts{makeContact(m, "foot_contact", ContactType::Planar)};
  ContactData cd(m, contacts);
  Data d(m);
  ASSERT_EQ(impulseDynamics(m, d, contacts, cd, t.xs[10].head(m.nq), t.xs[10].tail(m.nv)), ContactStatus::Ok);
  t.us.push_back(VectorX());
  t.dts.push_back(0.0);
  VectorX post = t.xs[10];
  post.tail(m.nv) = cd.vplus;
  t.xs.push_back(post);
  for (int k = 0; k < 5; ++k) {
    t.us.push_back(VectorX::Zero(3));
    t.dts.push_back(0.01);
    t.xs.push_back(post);
  }
  const std::size_t T = t.us.size();
  const Vector3 ours(cd.impulse[0], 0.0, cd.impulse[1]);
  auto withImpulseAt = [&](std::size_t knot, const Vector3& L) {
    box2d::Trajectory u = t;
    u.impulses.assign(T, std::vector<Vector3>(1, Vector3::Constant(NAN)));
    u.impulses[knot][0] = L;
    return u;
  };
  Mirror b(s.model, withGround(s, 2.0));
  const auto r = box2d::replay(b, withImpulseAt(10, ours), box2d::ReplayMode::OpenLoop);
  ASSERT_EQ(r.impacts.size(), 1u);
  EXPECT_NEAR(r.impacts[0].t, 0.1, 2e-3) << "Box2D touches when ours does";
  EXPECT_LT(r.maxImpulseError, 0.05 * ours.norm())
      << "Box2D " << r.impacts[0].impulse.transpose() << ", ours " << ours.transpose();
  std::cout << "[measured] hopper drop: |Λ_Box2D − Λ_ours| " << r.maxImpulseError << " N·s of "
            << ours.norm() << '\n';
  const auto doubled = box2d::replay(b, withImpulseAt(10, 2.0 * ours), box2d::ReplayMode::OpenLoop);
  EXPECT_GT(doubled.maxImpulseError, 0.5 * ours.norm());
  const auto early = box2d::replay(b, withImpulseAt(2, ours), box2d::ReplayMode::OpenLoop);
  EXPECT_TRUE(std::isinf(early.maxImpulseError));
  ASSERT_FALSE(early.notes.empty());
  EXPECT_NE(early.notes[0].find("does not touch"), std::string::npos) << early.notes[0];
}

}  // namespace
}  // namespace mcop::test
