// URDF loading of the project's own robots (assets/robots): sizes and joint order per root, masses
// against the file's <mass> values, fixed joints kept as frames with their inertia merged, the
// normalised axis of arm7's joint 7, neutral configurations, and the Model's index invariants.
#include <gtest/gtest.h>

#include <numeric>

#include "mcop/algorithms/kinematics.hpp"
#include "mcop/error.hpp"
#include "mcop/multibody/data.hpp"
#include "multibody_test_utils.hpp"

namespace mcop::test {
namespace {

using Names = std::vector<std::string>;

// Structural invariants every loaded Model must satisfy (DESIGN: depth-first, contiguous
// subtrees, sizes that add up).
void expectConsistent(const Model& m) {
  ASSERT_EQ(static_cast<int>(m.names.size()), m.njoints);
  ASSERT_EQ(static_cast<int>(m.joints.size()), m.njoints);
  int nq = 0, nv = 0;
  for (int i = 1; i < m.njoints; ++i) {
    EXPECT_LT(m.parents[i], i) << m.names[i];
    EXPECT_EQ(m.joints[i].idx_q, nq) << m.names[i];
    EXPECT_EQ(m.joints[i].idx_v, nv) << m.names[i];
    nq += m.joints[i].nq;
    nv += m.joints[i].nv;
    // The subtree's dofs are the contiguous range [idx_v, idx_v + nvSubtree).
    int sub = 0;
    for (int k = i; k < m.njoints; ++k)
      if (m.isAncestor(i, k)) sub += m.joints[k].nv;
    EXPECT_EQ(m.nvSubtree[i], sub) << m.names[i];
  }
  EXPECT_EQ(m.nq, nq);
  EXPECT_EQ(m.nv, nv);
  EXPECT_EQ(m.lowerPositionLimit.size(), m.nq);
  EXPECT_EQ(m.upperPositionLimit.size(), m.nq);
  EXPECT_EQ(m.velocityLimit.size(), m.nv);
  EXPECT_EQ(m.effortLimit.size(), m.nv);
  EXPECT_EQ(static_cast<int>(m.jointOfDof.size()), m.nv);
  EXPECT_EQ(static_cast<int>(m.parentDof.size()), m.nv);
  for (const Frame& f : m.frames) {
    EXPECT_GE(f.parentJoint, 0) << f.name;
    EXPECT_LT(f.parentJoint, m.njoints) << f.name;
  }
}

double fileMovingMass(const std::string& asset, bool fixedRoot) {
  return scanUrdf(readFile(assetPath(asset))).movingMass(fixedRoot);
}

struct AssetCase {
  std::string file;
  RootJoint root;
  int nq, nv;
  Names dofJoints;
};

class AssetSizes : public ::testing::TestWithParam<AssetCase> {};

TEST_P(AssetSizes, SizesJointOrderAndMass) {
  const AssetCase& c = GetParam();
  const Model m = loadAsset(c.file, c.root);
  expectConsistent(m);
  EXPECT_EQ(m.nq, c.nq);
  EXPECT_EQ(m.nv, c.nv);
  EXPECT_EQ(m.dofJointNames(), c.dofJoints);
  if (c.root != RootJoint::Fixed) {
    ASSERT_GE(m.njoints, 2);
    EXPECT_EQ(m.names[1], "root_joint");
    EXPECT_EQ(m.joints[1].type,
              c.root == RootJoint::Free ? JointType::FreeFlyer : JointType::Planar);
  }
  // Total mass: the URDF's <mass> values of the moving links (a fixed root's link is welded).
  EXPECT_NEAR(m.totalMass(), fileMovingMass(c.file, c.root == RootJoint::Fixed), 1e-12);
}

Names quadrupedJoints() {
  Names n;
  for (const char* leg : {"FL", "FR", "HL", "HR"})
    for (const char* j : {"_HAA", "_HFE", "_KFE"}) n.push_back(std::string(leg) + j);
  return n;
}

Names humanoidJoints() {
  // Depth-first from the pelvis, siblings alphabetical by joint name.
  Names n;
  for (const char* s : {"left", "right"})
    for (const char* j : {"_hip_yaw", "_hip_roll", "_hip_pitch", "_knee", "_ankle_pitch",
                          "_ankle_roll"})
      n.push_back(std::string(s) + j);
  n.push_back("torso_yaw");
  for (const char* s : {"left", "right"})
    for (const char* j : {"_shoulder_pitch", "_shoulder_roll", "_elbow"})
      n.push_back(std::string(s) + j);
  return n;
}

Names withRoot(Names n) {
  n.insert(n.begin(), "root_joint");
  return n;
}

Names arm7Joints() {
  Names n;
  for (int k = 1; k <= 7; ++k) n.push_back("arm_joint" + std::to_string(k));
  return n;
}

INSTANTIATE_TEST_SUITE_P(
    Assets, AssetSizes,
    ::testing::Values(
        AssetCase{"pendulum.urdf", RootJoint::Fixed, 1, 1, {"joint1"}},
        AssetCase{"two_link_pendulum.urdf", RootJoint::Fixed, 2, 2, {"joint1", "joint2"}},
        AssetCase{"offset_pendulum.urdf", RootJoint::Fixed, 2, 2, {"joint1", "joint2"}},
        AssetCase{"cart_pole.urdf", RootJoint::Fixed, 2, 2, {"slider", "hinge"}},
        AssetCase{"planar_hopper.urdf", RootJoint::Planar, 7, 6,
                  {"root_joint", "hip", "knee", "ankle"}},
        AssetCase{"planar_hopper.urdf", RootJoint::Fixed, 3, 3, {"hip", "knee", "ankle"}},
        AssetCase{"quadruped.urdf", RootJoint::Free, 19, 18, withRoot(quadrupedJoints())},
        AssetCase{"humanoid.urdf", RootJoint::Free, 26, 25, withRoot(humanoidJoints())},
        AssetCase{"arm7.urdf", RootJoint::Fixed, 7, 7, arm7Joints()}),
    [](const auto& info) {
      std::string n = info.param.file.substr(0, info.param.file.find('.'));
      return n + "_" + rootJointName(info.param.root);
    });

TEST(UrdfAssets, MassesMatchTheReadme) {
  // README summary: totals including the base; a fixed root welds the base to the world.
  EXPECT_NEAR(loadAsset("pendulum.urdf", RootJoint::Fixed).totalMass(), 1.0, 1e-12);
  EXPECT_NEAR(loadAsset("pendulum.urdf", RootJoint::Free).totalMass(), 1.5, 1e-12);
  EXPECT_NEAR(loadAsset("cart_pole.urdf", RootJoint::Fixed).totalMass(), 1.1, 1e-12);
  EXPECT_NEAR(loadAsset("planar_hopper.urdf", RootJoint::Planar).totalMass(), 7.8, 1e-12);
  EXPECT_NEAR(loadAsset("arm7.urdf", RootJoint::Fixed).totalMass(), 11.1, 1e-12);
  EXPECT_NEAR(loadAsset("arm7.urdf", RootJoint::Free).totalMass(), 15.1, 1e-12);
  EXPECT_NEAR(loadAsset("quadruped.urdf", RootJoint::Free).totalMass(), 2.5, 1e-12);
  EXPECT_NEAR(loadAsset("humanoid.urdf", RootJoint::Free).totalMass(), 50.0, 1e-12);
}

TEST(UrdfAssets, JointKindsAndLimits) {
  const Model cp = loadAsset("cart_pole.urdf", RootJoint::Fixed);
  EXPECT_EQ(cp.joints[cp.getJointId("slider")].type, JointType::Prismatic);
  EXPECT_EQ(cp.joints[cp.getJointId("hinge")].type, JointType::Revolute);
  EXPECT_TRUE(cp.joints[cp.getJointId("slider")].axis.isApprox(Vector3::UnitX()));
  EXPECT_DOUBLE_EQ(cp.lowerPositionLimit[0], -2.5);
  EXPECT_DOUBLE_EQ(cp.upperPositionLimit[0], 2.5);
  EXPECT_DOUBLE_EQ(cp.velocityLimit[0], 5.0);
  EXPECT_DOUBLE_EQ(cp.effortLimit[0], 100.0);
  const Model arm = loadAsset("arm7.urdf", RootJoint::Fixed);
  const JointModel& j1 = arm.joints[arm.getJointId("arm_joint1")];
  EXPECT_DOUBLE_EQ(arm.lowerPositionLimit[j1.idx_q], -2.9);
  EXPECT_DOUBLE_EQ(arm.upperPositionLimit[j1.idx_q], 2.9);
  EXPECT_DOUBLE_EQ(arm.velocityLimit[j1.idx_v], 2.0);
  EXPECT_DOUBLE_EQ(arm.effortLimit[j1.idx_v], 150.0);
  const Model hop = loadAsset("planar_hopper.urdf", RootJoint::Planar);
  EXPECT_EQ(hop.joints[1].nq, 4);
  EXPECT_EQ(hop.joints[1].nv, 3);
}

TEST(UrdfAssets, Arm7Joint7AxisIsNormalised) {
  // The URDF writes axis "0 0 2" on purpose.
  const Model m = loadAsset("arm7.urdf", RootJoint::Fixed);
  const JointModel& j7 = m.joints[m.getJointId("arm_joint7")];
  EXPECT_NEAR(j7.axis.norm(), 1.0, 1e-15);
  EXPECT_TRUE(j7.axis.isApprox(Vector3::UnitZ(), 1e-15)) << j7.axis.transpose();
  // A rotation by 0.5 about it is 0.5 rad, not a distorted matrix.
  VectorX q = neutral(m);
  q[j7.idx_q] = 0.5;
  const SE3 X = j7.transform(q);
  EXPECT_TRUE(X.R.isApprox(Eigen::AngleAxisd(0.5, Vector3::UnitZ()).toRotationMatrix(), 1e-14));
  EXPECT_NEAR((X.R.transpose() * X.R - Matrix3::Identity()).norm(), 0.0, 1e-14);
}

// Hand composition of arm7's chain from the README's joint origins and axes.
Eigen::Isometry3d arm7Tool(const VectorX& q) {
  const double dz[7] = {0.1, 0.15, 0.15, 0.25, 0.15, 0.25, 0.08};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 7; ++k) {
    T.translate(Vector3(0, 0, dz[k]));
    T.rotate(Eigen::AngleAxisd(q[k], k % 2 == 0 ? Vector3::UnitZ() : Vector3::UnitY()));
  }
  T.translate(Vector3(0, 0, 0.14));
  return T;
}

TEST(UrdfAssets, FixedJointsKeepTheirChildAsFrame) {
  const Model m = loadAsset("arm7.urdf", RootJoint::Fixed);
  ASSERT_TRUE(m.existFrame("tool"));
  ASSERT_TRUE(m.existFrame("tool_joint"));
  const Frame& tool = m.frames[m.getFrameId("tool")];
  EXPECT_EQ(tool.type, FrameType::Body);
  EXPECT_EQ(tool.parentJoint, m.getJointId("arm_joint7"));
  EXPECT_TRUE(tool.placement.isApprox(SE3(Matrix3::Identity(), Vector3(0, 0, 0.14))));
  EXPECT_EQ(m.frames[m.getFrameId("tool_joint")].type, FrameType::FixedJoint);
  EXPECT_FALSE(m.existJoint("tool_joint"));  // fixed joints add no joint

  Data d(m);
  for (const VectorX& q : {VectorX(neutral(m)),
                           VectorX((VectorX(7) << 0.3, -0.7, 1.1, 0.4, -0.2, 0.9, 2.0).finished())}) {
    forwardKinematics(m, d, q);
    updateFramePlacements(m, d);
    const Eigen::Isometry3d ref = arm7Tool(q);
    const SE3& oMf = d.oMf[m.getFrameId("tool")];
    EXPECT_LT((oMf.p - ref.translation()).norm(), 1e-12) << oMf.p.transpose();
    EXPECT_LT((oMf.R - ref.rotation()).norm(), 1e-12);
  }
  forwardKinematics(m, d, neutral(m));
  updateFramePlacements(m, d);
  EXPECT_TRUE(d.oMf[m.getFrameId("tool")].isApprox(SE3(Matrix3::Identity(), Vector3(0, 0, 1.27))));
}

TEST(UrdfAssets, FootSoleAndHandFrames) {
  const Model quad = loadAsset("quadruped.urdf", RootJoint::Free);
  for (const char* leg : {"FL", "FR", "HL", "HR"}) {
    const Frame& f = quad.frames[quad.getFrameId(std::string(leg) + "_FOOT")];
    EXPECT_EQ(f.type, FrameType::Body) << leg;
    EXPECT_EQ(f.parentJoint, quad.getJointId(std::string(leg) + "_KFE")) << leg;
    EXPECT_TRUE(f.placement.isApprox(SE3(Matrix3::Identity(), Vector3(0, 0, -0.16)))) << leg;
  }
  const Model hum = loadAsset("humanoid.urdf", RootJoint::Free);
  for (const char* side : {"left", "right"}) {
    const std::string s(side);
    const Frame& sole = hum.frames[hum.getFrameId(s + "_sole")];
    EXPECT_EQ(sole.parentJoint, hum.getJointId(s + "_ankle_roll"));
    EXPECT_TRUE(sole.placement.isApprox(SE3(Matrix3::Identity(), Vector3(0.03, 0, -0.07))));
    const Frame& hand = hum.frames[hum.getFrameId(s + "_hand")];
    EXPECT_EQ(hand.parentJoint, hum.getJointId(s + "_elbow"));
    EXPECT_TRUE(hand.placement.isApprox(SE3(Matrix3::Identity(), Vector3(0, 0, -0.24))));
  }
  // Every URDF link is a Body frame.
  const UrdfScan scan = scanUrdf(readFile(assetPath("humanoid.urdf")));
  for (const auto& l : scan.links) {
    ASSERT_TRUE(hum.existFrame(l.name)) << l.name;
    EXPECT_EQ(hum.frames[hum.getFrameId(l.name)].type, FrameType::Body) << l.name;
  }
}

TEST(UrdfAssets, FixedChildInertiaIsMergedIntoItsParentBody) {
  // humanoid: head (3 kg) hangs on torso by the fixed head_joint at (0, 0, 0.38).
  const Model m = loadAsset("humanoid.urdf", RootJoint::Free);
  const UrdfScan scan = scanUrdf(readFile(assetPath("humanoid.urdf")));
  const auto& torso = scan.link("torso");
  const auto& head = scan.link("head");
  ASSERT_GT(head.mass, 0.0);
  const Inertia& I = m.inertias[m.getJointId("torso_yaw")];
  EXPECT_NEAR(I.mass, torso.mass + head.mass, 1e-12);
  const Vector3 ct(torso.com[0], torso.com[1], torso.com[2]);
  const Vector3 ch = Vector3(head.com[0], head.com[1], head.com[2]) + Vector3(0, 0, 0.38);
  EXPECT_LT((I.lever - (torso.mass * ct + head.mass * ch) / (torso.mass + head.mass)).norm(),
            1e-12);
  EXPECT_NEAR(m.totalMass(), scan.movingMass(false), 1e-12);
  EXPECT_EQ(m.frames[m.getFrameId("head")].parentJoint, m.getJointId("torso_yaw"));
}

TEST(UrdfAssets, FixedRootWeldsTheRootLink) {
  const Model m = loadAsset("arm7.urdf", RootJoint::Fixed);
  EXPECT_EQ(m.frames[m.getFrameId("arm_base")].parentJoint, 0);
  EXPECT_NEAR(m.inertias[0].mass, 0.0, 0.0);
  double sum = 0.0;
  for (int i = 1; i < m.njoints; ++i) sum += m.inertias[i].mass;
  EXPECT_NEAR(sum, 11.1, 1e-12);
}

TEST(UrdfAssets, SiblingsAreOrderedByJointNameNotFileOrder) {
  // Declared z, then a (with a grandchild), then m: loaded depth-first as a, a_sub, m, z.
  const char* xml = R"(<robot name="order">
    <link name="base"/><link name="lz"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
    <link name="la"/><link name="la2"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
    <link name="lm"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
    <joint name="z" type="revolute"><parent link="base"/><child link="lz"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
    <joint name="a" type="continuous"><parent link="base"/><child link="la"/><axis xyz="0 0 1"/></joint>
    <joint name="m" type="prismatic"><parent link="base"/><child link="lm"/><axis xyz="1 0 0"/>
      <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
    <joint name="a_sub" type="revolute"><parent link="la"/><child link="la2"/><axis xyz="0 1 0"/>
      <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  </robot>)";
  const Model m = buildModelFromUrdfString(xml);
  expectConsistent(m);
  EXPECT_EQ(m.dofJointNames(), (Names{"a", "a_sub", "m", "z"}));
  EXPECT_EQ(m.nq, 5);  // continuous takes 2
  EXPECT_EQ(m.nv, 4);
  EXPECT_EQ(m.parents[m.getJointId("a_sub")], m.getJointId("a"));
  EXPECT_EQ(m.nvSubtree[m.getJointId("a")], 2);
}

TEST(UrdfAssets, NeutralConfiguration) {
  const Model quad = loadAsset("quadruped.urdf", RootJoint::Free);
  VectorX expected = VectorX::Zero(19);
  expected[6] = 1.0;  // identity quaternion (x y z w)
  EXPECT_EQ(neutral(quad), expected);
  const Model hop = loadAsset("planar_hopper.urdf", RootJoint::Planar);
  EXPECT_EQ(neutral(hop), (VectorX(7) << 0, 0, 1, 0, 0, 0, 0).finished());
  const Model arm = loadAsset("arm7.urdf", RootJoint::Fixed);
  EXPECT_EQ(neutral(arm), VectorX::Zero(7));
  // The neutral root transform is the identity.
  EXPECT_TRUE(quad.joints[1].transform(neutral(quad)).isApprox(SE3()));
  EXPECT_TRUE(hop.joints[1].transform(neutral(hop)).isApprox(SE3()));
}

TEST(UrdfAssets, RootJointNames) {
  EXPECT_EQ(parseRootJoint("fixed"), RootJoint::Fixed);
  EXPECT_EQ(parseRootJoint("planar"), RootJoint::Planar);
  EXPECT_EQ(parseRootJoint("free"), RootJoint::Free);
  EXPECT_THROW(parseRootJoint("bad"), Error);
  EXPECT_THROW(parseRootJoint(""), Error);
  try {
    parseRootJoint("bad");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad"), std::string::npos) << e.what();
  }
  for (RootJoint r : {RootJoint::Fixed, RootJoint::Planar, RootJoint::Free})
    EXPECT_EQ(parseRootJoint(rootJointName(r)), r);
}

TEST(UrdfAssets, OwnAssetsLoadWithoutWarnings) {
  for (const char* f : {"pendulum.urdf", "two_link_pendulum.urdf", "offset_pendulum.urdf", "cart_pole.urdf",
                        "planar_hopper.urdf", "planar_biped.urdf", "arm7.urdf", "quadruped.urdf",
                        "humanoid.urdf"}) {
    std::vector<std::string> warnings;
    const Model m = loadAsset(f, RootJoint::Free, &warnings);
    EXPECT_TRUE(warnings.empty()) << f << ": " << warnings.front();
    EXPECT_FALSE(m.visuals.empty()) << f;
    EXPECT_EQ(m.visuals.size(), m.collisions.size()) << f;  // README: visual = collision
  }
}

}  // namespace
}  // namespace mcop::test
