// The Box2D mirror against our dynamics: free motion and torque replays of the pendulum, the
// double pendulum with unequal links and offset centres of mass, and the cart-pole; the mapping
// of coordinates (round trip, signs); a wrong model that must deviate; bad input.
//
// Tolerances are Box2D 2.4.1's measured accuracy (../shared/ANCHORS.md, "Box2D 2.4.1 against
// exact dynamics"): first order in dt and single precision.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

#include "box2d_fixtures.hpp"
#include "mcop/algorithms/jacobian.hpp"

namespace mcop::test {
namespace {

using box2d::Mirror;
using box2d::MirrorOptions;

constexpr double kPi = 3.14159265358979323846;

/// q of our reference (RK4 at h = 0.1 ms, τ(t) held over each 1 ms interval) sampled every 1 ms.
std::vector<VectorX> reference(const Model& m, const VectorX& x0, double duration,
                               const std::function<VectorX(double)>& tau) {
  Data d(m);
  const int ms = static_cast<int>(std::lround(duration * 1000));
  std::vector<VectorX> out{x0};
  VectorX x = x0;
  for (int i = 0; i < ms; ++i) {
    const VectorX t = tau(i * 1e-3);
    for (int s = 0; s < 10; ++s) x = rk4(m, d, x, t, 1e-4);
    out.push_back(x);
  }
  return out;
}

/// Box2D at step dt (a divisor of 1 ms or a multiple of it), sampled at the reference's 1 ms grid
/// where both have a sample; returns the largest |q_ours − q_Box2D| over the samples.
double box2dError(std::shared_ptr<const Model> m, const VectorX& x0, double duration, double dt,
                  const std::function<VectorX(double)>& tau, const std::vector<VectorX>& ref,
                  const MirrorOptions& base = {}) {
  MirrorOptions o = base;
  o.dt = dt;
  Mirror b(m, o);
  b.reset(x0);
  const long steps = std::lround(duration / dt);
  double err = 0.0;
  for (long s = 1; s <= steps; ++s) {
    const double t = (s - 1) * dt;
    // torque of the 1 ms interval the step starts in (held, as in the reference)
    b.stepTau(tau(std::floor(t * 1000 + 1e-9) * 1e-3));
    const double now = s * dt * 1000;
    if (std::abs(now - std::round(now)) < 1e-6) {
      const VectorX x = b.state();
      err = std::max(err, maxAbsDiff(x.head(m->nq), ref[static_cast<std::size_t>(std::lround(now))].head(m->nq)));
    }
  }
  return err;
}

VectorX zeros(int n) { return VectorX::Zero(n); }

TEST(Box2DMirror, StateRoundTripsThroughBox2D) {
  // reset(x) then state() gives x back to single precision, for every planar model and root.
  struct Case {
    const char* file;
    RootJoint root;
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const Case c : {Case{"pendulum.urdf", RootJoint::Fixed}, Case{"offset_pendulum.urdf", RootJoint::Fixed},
                       Case{"cart_pole.urdf", RootJoint::Fixed}, Case{"planar_hopper.urdf", RootJoint::Planar},
                       Case{"planar_biped.urdf", RootJoint::Planar}}) {
    auto m = planarModel(c.file, c.root);
    Mirror b(m, {});
    for (int trial = 0; trial < 5; ++trial) {
      VectorX x(m->nq + m->nv);
      x.head(m->nq) = randomConfiguration(*m, rng);
      if (c.root == RootJoint::Planar) {
        const double th = 3.0 * U(rng);  // any pitch
        x[2] = std::cos(th), x[3] = std::sin(th);
      }
      for (int i = 0; i < m->nv; ++i) x[m->nq + i] = 2.0 * U(rng);
      b.reset(x);
      const VectorX y = b.state();
      EXPECT_LT(maxAbsDiff(x, y), 2e-5) << c.file << "\n x = " << x.transpose() << "\n y = " << y.transpose();
    }
  }
}

TEST(Box2DMirror, SignsAgreeWithOurs) {
  // A positive shoulder torque on the pendulum: hanging, it swings the tip toward −x (R_y(θ) turns
  // the rod at −z toward −x); held horizontal (θ = π/2, tip at x = −1), a torque larger than
  // gravity's turns it on toward the top, the tip rising. Both engines must move the tip the same
  // way; a sign slip in the mapping (angle, torque or x) reverses it in one of them.
  auto m = planarModel("pendulum.urdf", RootJoint::Fixed);
  const int tip = m->getFrameId("tip");
  for (const double q0 : {0.0, kPi / 2}) {
    VectorX x0 = zeros(2);
    x0[0] = q0;
    const VectorX tau = VectorX::Constant(1, 8.0);  // > m g l/2 = 4.9 N·m
    Data d(*m);
    VectorX x = x0;
    for (int s = 0; s < 50; ++s) x = rk4(*m, d, x, tau, 1e-3);
    forwardKinematics(*m, d, x0.head(1));
    const Vector3 p0 = updateFramePlacement(*m, d, tip).p;
    forwardKinematics(*m, d, x.head(1));
    const Vector3 ours = updateFramePlacement(*m, d, tip).p - p0;
    Mirror b(m, {});
    b.reset(x0);
    for (int s = 0; s < 50; ++s) b.stepTau(tau);
    const Frame& f = m->frames[static_cast<std::size_t>(tip)];
    const Vector3 theirs = b.bodyPoint(f.parentJoint, f.placement.p) - p0;
    // the direction that moves most moves the same way in both, by a comparable amount
    const int axis = std::abs(ours.x()) > std::abs(ours.z()) ? 0 : 2;
    ASSERT_GT(std::abs(ours[axis]), 1e-3);
    EXPECT_GT(ours[axis] * theirs[axis], 0.0) << "q0 " << q0 << ": ours " << ours.transpose()
                                              << ", Box2D " << theirs.transpose();
    EXPECT_NEAR(ours[axis], theirs[axis], 0.05 * std::abs(ours[axis]));
    // and x moves the same way in both, held horizontal too (there by Δθ²/2: second order)
    ASSERT_GT(std::abs(ours.x()), 1e-5);
    EXPECT_GT(ours.x() * theirs.x(), 0.0) << "q0 " << q0 << ": ours " << ours.transpose()
                                          << ", Box2D " << theirs.transpose();
    if (q0 == 0.0) {
      EXPECT_LT(ours.x(), 0.0);  // the documented sign of θ
    } else {
      EXPECT_GT(ours.z(), 0.0);
      EXPECT_GT(ours.x(), 0.0);  // past π/2 the tip comes back toward x = 0
    }
  }
}

struct FreeCase {
  const char* file;
  std::function<VectorX(int)> x0;  ///< from nq + nv
};

TEST(Box2DMirror, FreeMotionIsFirstOrderAndWithinTenDt) {
  // Free motion for 2 s against our RK4 at 0.1 ms. Box2D is first order: its angle error at
  // 1 kHz is within 10·dt = 1e-2 rad (ANCHORS: 1.2e-3 … 1.25e-2 at 45° over 2 s on 1 m rods),
  // and the error at 4 ms over the error at 1 ms is 4 ± 20 % (3.2 … 4.8), above the float floor.
  const std::vector<FreeCase> cases{
      {"offset_pendulum.urdf", [](int n) { VectorX x = zeros(n); x[0] = kPi / 4; return x; }},
      {"pendulum.urdf", [](int n) { VectorX x = zeros(n); x[0] = kPi / 4; return x; }},
      {"cart_pole.urdf", [](int n) { VectorX x = zeros(n); x[1] = kPi / 2 + kPi / 4; x[2] = 0.3; return x; }},
  };
  for (const auto& c : cases) {
    auto m = planarModel(c.file, RootJoint::Fixed);
    const VectorX x0 = c.x0(m->nq + m->nv);
    auto none = [&](double) { return zeros(m->nv); };
    const auto ref = reference(*m, x0, 2.0, none);
    const double e1 = box2dError(m, x0, 2.0, 1e-3, none, ref);
    const double e4 = box2dError(m, x0, 2.0, 4e-3, none, ref);
    EXPECT_LT(e1, 10 * 1e-3) << c.file;
    EXPECT_GT(e1, 1e-4) << c.file << ": below Box2D's float floor, the ratio means nothing";
    EXPECT_GT(e4 / e1, 3.2) << c.file << ": e(4 ms) " << e4 << ", e(1 ms) " << e1;
    EXPECT_LT(e4 / e1, 4.8) << c.file << ": e(4 ms) " << e4 << ", e(1 ms) " << e1;
    std::cout << "[measured] " << c.file << " free motion 2 s: e(1 ms) " << e1 << " rad, e(4 ms) " << e4
              << " rad, ratio " << e4 / e1 << '\n';
  }
}

TEST(Box2DMirror, TorqueReplayAndItsRichardsonExtrapolation) {
  // A torque profile held over each 1 ms for 1 s: at 1 kHz within 5e-2 rad (ANCHORS: 2.2e-2 for a
  // 1.35 rad swing); Richardson's 2 q(2 kHz) − q(1 kHz) removes the first-order term: within 1e-3.
  struct Case {
    const char* file;
    std::function<VectorX(double)> tau;
  };
  const std::vector<Case> cases{
      {"offset_pendulum.urdf",
       [](double t) { VectorX u(2); u << 12.0 * std::sin(2 * kPi * t), 4.0 * std::cos(3.0 * t); return u; }},
      {"pendulum.urdf", [](double t) { return VectorX::Constant(1, 6.0 * std::sin(4.0 * t)); }},
      {"cart_pole.urdf",
       [](double t) { VectorX u(2); u << 8.0 * std::sin(5.0 * t), 0.05 * std::cos(2.0 * t); return u; }},
  };
  for (const auto& c : cases) {
    auto m = planarModel(c.file, RootJoint::Fixed);
    const VectorX x0 = zeros(m->nq + m->nv);
    const auto ref = reference(*m, x0, 1.0, c.tau);
    double swing = 0.0;
    for (const auto& x : ref) swing = std::max(swing, maxAbsDiff(x.head(m->nq), x0.head(m->nq)));
    ASSERT_GT(swing, 0.3) << c.file << ": the profile must move it";
    // both runs sampled at the same 1 ms points
    auto run = [&](double dt) {
      Mirror b(m, [&] { MirrorOptions o; o.dt = dt; return o; }());
      b.reset(x0);
      std::vector<VectorX> qs{x0.head(m->nq)};
      const int per = static_cast<int>(std::lround(1e-3 / dt));
      for (int i = 0; i < 1000; ++i) {
        for (int s = 0; s < per; ++s) b.stepTau(c.tau(i * 1e-3));
        qs.push_back(b.state().head(m->nq));
      }
      return qs;
    };
    const auto q1 = run(1e-3), q2 = run(5e-4);
    double e1 = 0.0, eR = 0.0;
    for (std::size_t i = 0; i < q1.size(); ++i) {
      e1 = std::max(e1, maxAbsDiff(q1[i], ref[i].head(m->nq)));
      eR = std::max(eR, maxAbsDiff(2.0 * q2[i] - q1[i], ref[i].head(m->nq)));
    }
    std::cout << "[measured] " << c.file << " torque replay 1 s: e(1 kHz) " << e1 << " rad, Richardson " << eR
              << " rad\n";
    EXPECT_LT(e1, 5e-2) << c.file;
    EXPECT_LT(eR, 1e-3) << c.file << " (1 kHz error " << e1 << ")";
    EXPECT_LT(eR, 0.5 * e1) << c.file << ": the extrapolation must remove most of the error";
  }
}

TEST(Box2DMirror, AWrongModelDeviatesBeyondTheTolerance) {
  // The same free motion with link1's mass and inertia doubled in Box2D only: the deviation
  // exceeds the 10·dt tolerance the right model meets (so the test above can fail).
  auto m = planarModel("offset_pendulum.urdf", RootJoint::Fixed);
  VectorX x0 = zeros(4);
  x0[0] = kPi / 4;
  auto none = [&](double) { return zeros(2); };
  const auto ref = reference(*m, x0, 2.0, none);
  MirrorOptions wrong;
  wrong.massScale = {{"link1", 2.0}};
  const double e = box2dError(m, x0, 2.0, 1e-3, none, ref, wrong);
  EXPECT_GT(e, 10 * 1e-3);
  EXPECT_GT(e, 5.0 * box2dError(m, x0, 2.0, 1e-3, none, ref));
}

TEST(Box2DMirror, JointLimitsKeepTheirSideThroughTheSignFlip) {
  // The hopper's knee (fixed root) has limits [0, 2.5]; Box2D's angle is −q, so its limits are
  // [−2.5, 0]. Driven hard toward negative angles from 1 rad, the knee stops at 0 with limits
  // and passes it without; a slip of the flip would stop it at once or never.
  auto m = planarModel("planar_hopper.urdf", RootJoint::Fixed);
  const int knee = m->joints[static_cast<std::size_t>(m->getJointId("knee"))].idx_q;
  for (const bool limits : {true, false}) {
    MirrorOptions o;
    o.jointLimits = limits;
    Mirror b(m, o);
    VectorX x0 = VectorX::Zero(m->nq + m->nv);
    x0[knee] = 1.0;
    b.reset(x0);
    VectorX tau = VectorX::Zero(m->nv);
    tau[knee] = -30.0;
    double lowest = 1.0;
    for (int s = 0; s < 400; ++s) {
      b.stepTau(tau);
      lowest = std::min(lowest, b.state()[knee]);
    }
    if (limits)
      EXPECT_GT(lowest, -0.02) << "the knee passed its lower limit 0";
    else
      EXPECT_LT(lowest, -0.3) << "without limits the knee goes on";
    EXPECT_LT(lowest, 0.05) << "the knee reached its stop";
  }
  // a prismatic limit: the cart-pole's slider stops at +2.5 m
  auto cp = planarModel("cart_pole.urdf", RootJoint::Fixed);
  MirrorOptions o;
  o.jointLimits = true;
  Mirror b(cp, o);
  b.reset(VectorX::Zero(4));
  double highest = 0.0;
  for (int s = 0; s < 2000; ++s) {
    b.stepTau((VectorX(2) << 100.0, 0.0).finished());
    highest = std::max(highest, b.state()[0]);
  }
  EXPECT_GT(highest, 2.45);
  EXPECT_LT(highest, 2.52);
}

TEST(Box2DMirror, APushChangesVelocitiesAsOurImpulseMomentumLaw) {
  // push(link, p): a linear impulse at the link's centre of mass. Ours: Δv = M⁻¹ Jcomᵀ p with the
  // COM's point Jacobian (x, z rows); Box2D's joints carry the same impulse through the chain.
  auto m = planarModel("offset_pendulum.urdf", RootJoint::Fixed);
  VectorX x0 = VectorX::Zero(4);
  x0[0] = 0.4;
  x0[1] = -0.3;
  Mirror b(m, {});
  b.reset(x0);
  const Vector3 p(0.5, 0.0, 0.2);
  b.push("link2", p);
  b.stepTau(VectorX::Zero(2));
  Data d(*m);
  // the COM of link2 (joint 2's body) as a frame, for its Jacobian
  Model mc = *m;
  Frame f;
  f.name = "link2_com";
  f.parentJoint = 2;
  f.placement.p = m->inertias[2].lever;
  const int fid = mc.addFrame(f);
  Data dc(mc);
  Matrix6X J = Matrix6X::Zero(6, 2);
  computeFrameJacobian(mc, dc, x0.head(2), fid, ReferenceFrame::LOCAL_WORLD_ALIGNED, J);
  const VectorX dv = computeMinverse(*m, d, x0.head(2)) * (J.topRows<3>().transpose() * p);
  // one step later the push dominates: gravity adds g·dt-order terms
  const VectorX vBox = b.state().tail(2);
  const VectorX vOurs = dv + 1e-3 * aba(*m, d, x0.head(2), dv, VectorX::Zero(2));
  EXPECT_LT(maxAbsDiff(vBox, vOurs), 2e-3 * dv.norm() + 1e-4) << "Box2D " << vBox.transpose() << ", ours " << vOurs.transpose();
  EXPECT_GT(dv.norm(), 0.1);
}

TEST(Box2DMirror, RefusesWhatItCannotMirror) {
  // not planar: a free root, joint axes off y
  {
    UrdfOptions o;
    o.root = RootJoint::Free;
    auto m = std::make_shared<Model>(buildModelFromUrdf(assetPath("quadruped.urdf").string(), o));
    try {
      Mirror b(m, {});
      FAIL() << "a free root was mirrored";
    } catch (const box2d::MirrorError& e) {
      EXPECT_NE(std::string(e.what()).find("not planar"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("free"), std::string::npos) << e.what();
    }
  }
  {
    auto m = planarModel("arm7.urdf", RootJoint::Fixed);
    try {
      Mirror b(m, {});
      FAIL() << "a z axis was mirrored";
    } catch (const box2d::MirrorError& e) {
      EXPECT_NE(std::string(e.what()).find("arm_joint1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("not about y"), std::string::npos) << e.what();
    }
  }
  const std::string head = R"(<robot name="r"><link name="base"/>
    <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3" velocity="1" effort="1"/></joint>)";
  auto load = [](const std::string& xml) {
    return std::make_shared<Model>(buildModelFromUrdfString(xml, {}));
  };
  // a moving body without mass (Box2D would silently make it 1 kg): named by its link. (It carries
  // a body with mass, or the URDF loader would refuse the model first.)
  {
    auto m = load(head + R"(<link name="a"/>
      <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
        <limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
      <link name="b"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link></robot>)");
    try {
      Mirror b(m, {});
      FAIL() << "a massless body was mirrored";
    } catch (const box2d::MirrorError& e) {
      EXPECT_NE(std::string(e.what()).find("link 'a'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("no mass"), std::string::npos) << e.what();
    }
  }
  // zero rotational inertia about y
  {
    auto m = load(head + R"(<link name="a"><inertial><origin xyz="0 0 0"/><mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.1"/></inertial></link></robot>)");
    try {
      Mirror b(m, {});
      FAIL() << "a body without I_yy was mirrored";
    } catch (const box2d::MirrorError& e) {
      EXPECT_NE(std::string(e.what()).find("link 'a'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("rotational inertia"), std::string::npos) << e.what();
    }
  }
  // a mesh collision shape: mirrored as nothing, with a warning that names the link
  {
    auto m = load(head + R"(<link name="a"><inertial><origin xyz="0 0 -0.5"/><mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.01"/></inertial>
      <collision><geometry><mesh filename="shin.stl"/></geometry></collision>
      <collision><geometry><box size="0.1 0.1 1"/></geometry></collision></link></robot>)");
    MirrorOptions o;
    o.linkCollisions = true;
    o.ground = true;
    std::vector<std::string> warnings;
    Mirror b(m, o, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("link 'a'"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("not mirrored"), std::string::npos) << warnings[0];
  }
  // contacts on frames that do not exist or cannot move; bad sizes and values
  {
    auto m = planarModel("pendulum.urdf", RootJoint::Fixed);
    MirrorOptions o;
    o.contacts = {{"nope"}};
    EXPECT_THROW(Mirror(m, o), box2d::MirrorError);
    o.contacts = {{"base"}};
    EXPECT_THROW(Mirror(m, o), box2d::MirrorError);
    o.contacts = {{"tip", -1.0}};
    EXPECT_THROW(Mirror(m, o), box2d::MirrorError);
    Mirror b(m, {});
    EXPECT_THROW(b.reset(VectorX::Zero(3)), Error);
    EXPECT_THROW(b.reset(VectorX::Constant(2, NAN)), Error);
    EXPECT_THROW(b.step(VectorX::Zero(2)), Error);
    EXPECT_THROW(b.stepTau(VectorX::Constant(1, INFINITY)), Error);
    EXPECT_THROW(b.push("nowhere", Vector3::UnitX()), Error);
  }
}

}  // namespace
}  // namespace mcop::test
