// URDF loading of the public robots in ../shared/robots (skipped when the folder is absent), and
// mesh resolution: package:// mappings given explicitly or through MCOP_PACKAGE_DIRS.
#include <gtest/gtest.h>

#include <cstdlib>

#include "mcop/error.hpp"
#include "multibody_test_utils.hpp"

namespace mcop::test {
namespace {

namespace fs = std::filesystem;

struct SharedCase {
  std::string name, rel;
  RootJoint root;
  int nq, nv;
  int continuous;  ///< number of continuous joints
};

class SharedRobots : public ::testing::TestWithParam<SharedCase> {};

TEST_P(SharedRobots, SizesAndMass) {
  const SharedCase& c = GetParam();
  std::vector<std::string> warnings;
  const auto m = loadShared(c.rel, c.root, &warnings);
  if (!m) GTEST_SKIP() << "../shared/robots/" << c.rel << " is absent";
  EXPECT_EQ(m->nq, c.nq);
  EXPECT_EQ(m->nv, c.nv);
  int continuous = 0;
  for (int i = 1; i < m->njoints; ++i) {
    if (m->joints[i].type == JointType::RevoluteUnbounded) {
      ++continuous;
      EXPECT_EQ(m->joints[i].nq, 2) << m->names[i];
      EXPECT_EQ(m->joints[i].nv, 1) << m->names[i];
    }
    EXPECT_NEAR(m->joints[i].axis.norm(), 1.0, 1e-14) << m->names[i];
  }
  EXPECT_EQ(continuous, c.continuous);
  if (c.root != RootJoint::Fixed) {
    EXPECT_EQ(m->names[1], "root_joint");
  }
  const UrdfScan scan = scanUrdf(readFile(sharedRobot(c.rel)));
  // Every kinematic joint of the file is either a moving joint or a fixed-joint frame.
  for (const auto& j : scan.joints) {
    if (j.type == "fixed") {
      EXPECT_TRUE(m->existFrame(j.name)) << j.name;
    } else {
      EXPECT_TRUE(m->existJoint(j.name)) << j.name;
    }
    EXPECT_TRUE(m->existFrame(j.child)) << j.child;
  }
  const double expected = scan.movingMass(c.root == RootJoint::Fixed);
  EXPECT_NEAR(m->totalMass(), expected, 1e-12 * expected);
  // Meshes were not mapped, and some published inertias break the triangle inequality by a little
  // (dummy links with a token inertia, rounded CAD values): warnings only, no error.
  for (const auto& w : warnings)
    EXPECT_TRUE(w.find("mesh") != std::string::npos || w.find("triangle inequality") != std::string::npos) << w;
}

INSTANTIATE_TEST_SUITE_P(
    Public, SharedRobots,
    ::testing::Values(
        SharedCase{"solo12", "solo_description/robots/solo12.urdf", RootJoint::Free, 19, 18, 0},
        SharedCase{"anymal", "anymal_b_simple_description/robots/anymal.urdf", RootJoint::Free,
                   19, 18, 0},
        SharedCase{"hyq", "hyq_description/robots/hyq_no_sensors.urdf", RootJoint::Free, 19, 18,
                   0},
        SharedCase{"talos_reduced", "talos_data/robots/talos_reduced.urdf", RootJoint::Free, 39,
                   38, 0},
        SharedCase{"talos_left_arm", "talos_data/robots/talos_left_arm.urdf", RootJoint::Fixed, 7,
                   7, 0},
        SharedCase{"kinova", "kinova_description/robots/kinova.urdf", RootJoint::Fixed, 9, 6, 3}),
    [](const auto& info) { return info.param.name; });

TEST(SharedRobotsOrder, Solo12JointsDepthFirstAlphabetical) {
  const auto m = loadShared("solo_description/robots/solo12.urdf", RootJoint::Free);
  if (!m) GTEST_SKIP() << "../shared/robots is absent";
  std::vector<std::string> expected{"root_joint"};
  for (const char* leg : {"FL", "FR", "HL", "HR"})
    for (const char* j : {"_HAA", "_HFE", "_KFE"}) expected.push_back(std::string(leg) + j);
  EXPECT_EQ(m->dofJointNames(), expected);
  for (const char* f : {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}) EXPECT_TRUE(m->existFrame(f));
}

// ---- meshes -------------------------------------------------------------------------------------

const char* kSolo = "solo_description/robots/solo12.urdf";

std::size_t countMeshes(const Model& m) {
  std::size_t n = 0;
  for (const auto& g : m.visuals) n += g.shape == GeometryObject::Shape::Mesh;
  for (const auto& g : m.collisions) n += g.shape == GeometryObject::Shape::Mesh;
  return n;
}

TEST(UrdfMeshes, PackageMappingResolvesSolo12Meshes) {
  if (sharedRobot(kSolo).empty()) GTEST_SKIP() << "../shared/robots is absent";
  UrdfOptions o;
  o.root = RootJoint::Free;
  o.packagesFromEnvironment = false;
  o.packages["example-robot-data"] = MCOP_SHARED_DIR;
  std::vector<std::string> warnings;
  const Model m = buildModelFromUrdf(sharedRobot(kSolo).string(), o, &warnings);
  ASSERT_GT(countMeshes(m), 0u);
  for (const auto* list : {&m.visuals, &m.collisions})
    for (const auto& g : *list) {
      if (g.shape != GeometryObject::Shape::Mesh) continue;
      EXPECT_EQ(g.meshUri.rfind("package://example-robot-data/", 0), 0u) << g.meshUri;
      ASSERT_FALSE(g.meshPath.empty()) << g.meshUri;
      EXPECT_TRUE(fs::is_regular_file(g.meshPath)) << g.meshPath;
      EXPECT_GE(g.parentJoint, 0);
      EXPECT_LT(g.parentJoint, m.njoints);
    }
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST(UrdfMeshes, UnmappedPackageWarnsAndLeavesPathEmpty) {
  if (sharedRobot(kSolo).empty()) GTEST_SKIP() << "../shared/robots is absent";
  UrdfOptions o;
  o.root = RootJoint::Free;
  o.packagesFromEnvironment = false;
  std::vector<std::string> warnings;
  Model m;
  ASSERT_NO_THROW(m = buildModelFromUrdf(sharedRobot(kSolo).string(), o, &warnings));
  ASSERT_GT(countMeshes(m), 0u);
  // One warning per unmapped package (all of solo12's meshes are in example-robot-data).
  EXPECT_EQ(warnings.size(), 1u);
  for (const auto& w : warnings)
    EXPECT_NE(w.find("example-robot-data=DIR"), std::string::npos) << w;
  for (const auto& g : m.visuals)
    if (g.shape == GeometryObject::Shape::Mesh) {
      EXPECT_TRUE(g.meshPath.empty()) << g.meshPath;
      EXPECT_FALSE(g.meshUri.empty());
    }
  // Without a warnings vector it still loads.
  EXPECT_NO_THROW(buildModelFromUrdf(sharedRobot(kSolo).string(), o));
}

// A one-link robot whose visual mesh is package://mypkg/REL (no shared folder needed).
std::string meshUrdf(const std::string& uri) {
  return "<robot name=\"m\"><link name=\"base\"><visual><geometry><mesh filename=\"" + uri +
         "\" scale=\"1 2 3\"/></geometry></visual></link></robot>";
}

// Sets an environment variable for the scope of a test and restores it afterwards.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

const std::string kMeshRel = "assets/robots/pendulum.urdf";  // any existing file will do

TEST(UrdfMeshes, ExplicitPackageAndScale) {
  UrdfOptions o;
  o.packagesFromEnvironment = false;
  o.packages["mypkg"] = MCOP_SOURCE_DIR;
  const Model m = buildModelFromUrdfString(meshUrdf("package://mypkg/" + kMeshRel), o);
  ASSERT_EQ(m.visuals.size(), 1u);
  EXPECT_EQ(m.visuals[0].shape, GeometryObject::Shape::Mesh);
  EXPECT_EQ(m.visuals[0].size, Vector3(1, 2, 3));
  EXPECT_TRUE(fs::equivalent(m.visuals[0].meshPath, sourceDir() / kMeshRel));
}

TEST(UrdfMeshes, MissingMeshFileIsAWarning) {
  UrdfOptions o;
  o.packagesFromEnvironment = false;
  o.packages["mypkg"] = MCOP_SOURCE_DIR;
  std::vector<std::string> warnings;
  const Model m =
      buildModelFromUrdfString(meshUrdf("package://mypkg/no/such/mesh.stl"), o, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no/such/mesh.stl"), std::string::npos) << warnings[0];
  EXPECT_TRUE(m.visuals[0].meshPath.empty());
}

TEST(UrdfMeshes, EnvironmentVariableMapsPackages) {
  const std::string uri = "package://mypkg/" + kMeshRel;
  {
    ScopedEnv env("MCOP_PACKAGE_DIRS", std::string("other=/nowhere:mypkg=") + MCOP_SOURCE_DIR);
    std::vector<std::string> warnings;
    const Model m = buildModelFromUrdfString(meshUrdf(uri), {}, &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    ASSERT_FALSE(m.visuals[0].meshPath.empty());
    EXPECT_TRUE(fs::equivalent(m.visuals[0].meshPath, sourceDir() / kMeshRel));

    // packagesFromEnvironment = false ignores it.
    UrdfOptions off;
    off.packagesFromEnvironment = false;
    warnings.clear();
    EXPECT_TRUE(buildModelFromUrdfString(meshUrdf(uri), off, &warnings).visuals[0].meshPath.empty());
    EXPECT_EQ(warnings.size(), 1u);
  }
  {
    // Explicit packages win over the environment.
    ScopedEnv env("MCOP_PACKAGE_DIRS", "mypkg=/nowhere");
    UrdfOptions o;
    o.packages["mypkg"] = MCOP_SOURCE_DIR;
    EXPECT_FALSE(buildModelFromUrdfString(meshUrdf(uri), o).visuals[0].meshPath.empty());
    EXPECT_TRUE(buildModelFromUrdfString(meshUrdf(uri)).visuals[0].meshPath.empty());
  }
  {
    ScopedEnv env("MCOP_PACKAGE_DIRS", "malformed-entry");
    EXPECT_THROW(buildModelFromUrdfString(meshUrdf(uri)), Error);
  }
}

TEST(UrdfMeshes, ParsePackageDirs) {
  using Map = std::map<std::string, std::string>;
  EXPECT_EQ(parsePackageDirs("a=/x:b=/y"), (Map{{"a", "/x"}, {"b", "/y"}}));
  EXPECT_EQ(parsePackageDirs("a=/x;b=/y"), (Map{{"a", "/x"}, {"b", "/y"}}));
  EXPECT_EQ(parsePackageDirs("example-robot-data=/work/shared"),
            (Map{{"example-robot-data", "/work/shared"}}));
  EXPECT_EQ(parsePackageDirs(""), Map{});
  EXPECT_EQ(parsePackageDirs("a=/x::b=/y:"), (Map{{"a", "/x"}, {"b", "/y"}}));  // empty items
  for (const char* bad : {"a", "=/x", "a=", "a=/x:b", "a=/x;=y", "noequals:b=/y"}) {
    try {
      parsePackageDirs(bad);
      ADD_FAILURE() << "'" << bad << "' accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("NAME=DIR"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace mcop::test
