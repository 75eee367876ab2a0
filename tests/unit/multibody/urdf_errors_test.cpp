// Bad URDF input: every case must throw mcop::Error (never crash, never a foreign exception) with a
// message that names the source and the offending element.
#include <gtest/gtest.h>

#include "mcop/error.hpp"
#include "multibody_test_utils.hpp"

namespace mcop::test {
namespace {

constexpr const char* kSource = "inline-test.urdf";

// Two links joined by one joint written by the caller.
std::string twoLinks(const std::string& joint, const std::string& childInertial = "") {
  return "<robot name=\"bad\"><link name=\"base\"/><link name=\"child\">" + childInertial +
         "</link>" + joint + "</robot>";
}

std::string joint(const std::string& type, const std::string& extra = "") {
  return "<joint name=\"j_bad\" type=\"" + type +
         "\"><parent link=\"base\"/><child link=\"child\"/>" + extra + "</joint>";
}

constexpr const char* kLimits = "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>";
// A 1 kg body with a valid inertia (a 0.1 m cube: m a²/6).
constexpr const char* kMass =
    "<inertial><mass value=\"1\"/><inertia ixx=\"0.0016667\" ixy=\"0\" ixz=\"0\" iyy=\"0.0016667\" iyz=\"0\" izz=\"0.0016667\"/></inertial>";

struct BadCase {
  std::string name;
  std::string xml;
  std::vector<std::string> mentions;  ///< substrings the message must contain (besides kSource)
};

class BadUrdf : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadUrdf, ThrowsErrorNamingSourceAndElement) {
  const BadCase& c = GetParam();
  try {
    buildModelFromUrdfString(c.xml, {}, nullptr, kSource);
    ADD_FAILURE() << c.name << ": no exception";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(kSource), std::string::npos) << c.name << ": " << msg;
    for (const std::string& s : c.mentions)
      EXPECT_NE(msg.find(s), std::string::npos) << c.name << ": '" << s << "' not in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << c.name << ": not an mcop::Error: " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, BadUrdf,
    ::testing::Values(
        BadCase{"not_xml", "this is not < xml at all", {}},
        BadCase{"empty", "", {}},
        BadCase{"not_a_robot", "<?xml version=\"1.0\"?><scene><link name=\"a\"/></scene>",
                {"robot"}},
        BadCase{"floating_inside", twoLinks(joint("floating")), {"j_bad", "floating"}},
        // the tree, checked before urdfdom (which leaks its half-built tree on these)
        BadCase{"two_parents",
                "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
                "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>"
                "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint></robot>",
                {"'c'", "two joints", "j1", "j2"}},
        BadCase{"cycle",
                "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
                "<joint name=\"j1\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>"
                "<joint name=\"j2\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint></robot>",
                {"cycle"}},
        BadCase{"two_root_links", "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/></robot>", {"two root links"}},
        BadCase{"missing_link", twoLinks("<joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"nope\"/></joint>"),
                {"'j'", "no link 'nope'"}},
        BadCase{"self_joint", twoLinks("<joint name=\"j\" type=\"fixed\"><parent link=\"child\"/><child link=\"child\"/></joint>"),
                {"to itself"}},
        BadCase{"duplicate_link", "<robot name=\"r\"><link name=\"a\"/><link name=\"a\"/></robot>", {"two links named 'a'"}},
        BadCase{"no_parent", twoLinks("<joint name=\"j\" type=\"fixed\"><child link=\"child\"/></joint>"), {"<parent"}},
        BadCase{"planar_inside", twoLinks(joint("planar", "<axis xyz=\"0 0 1\"/>" +
                                                               std::string(kLimits))),
                {"j_bad", "planar"}},
        BadCase{"unknown_type", twoLinks(joint("banana")), {"j_bad", "banana"}},
        BadCase{"missing_child_link",
                "<robot name=\"bad\"><link name=\"base\"/>" +
                    joint("revolute", "<axis xyz=\"0 0 1\"/>" + std::string(kLimits)) + "</robot>",
                {"j_bad", "child"}},
        BadCase{"missing_parent_link",
                "<robot name=\"bad\"><link name=\"child\"/>" +
                    joint("revolute", "<axis xyz=\"0 0 1\"/>" + std::string(kLimits)) + "</robot>",
                {"j_bad", "base"}},
        BadCase{"zero_axis", twoLinks(joint("revolute", "<axis xyz=\"0 0 0\"/>" +
                                                           std::string(kLimits))),
                {"j_bad", "axis"}},
        BadCase{"zero_axis_prismatic",
                twoLinks(joint("prismatic", "<axis xyz=\"0 0 0\"/>" + std::string(kLimits))),
                {"j_bad", "axis"}},
        BadCase{"nan_mass",
                twoLinks(joint("fixed"),
                         "<inertial><mass value=\"nan\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" "
                         "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"),
                {"child", "mass"}},
        BadCase{"inf_mass",
                twoLinks(joint("fixed"),
                         "<inertial><mass value=\"inf\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" "
                         "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"),
                {"child", "mass"}},
        BadCase{"nan_inertia",
                twoLinks(joint("fixed"),
                         "<inertial><mass value=\"1\"/><inertia ixx=\"nan\" ixy=\"0\" ixz=\"0\" "
                         "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"),
                {"child"}},
        BadCase{"negative_mass",
                twoLinks(joint("fixed"),
                         "<inertial><mass value=\"-1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" "
                         "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"),
                {"child", "mass"}},
        BadCase{"lower_above_upper",
                twoLinks(joint("revolute", "<axis xyz=\"0 0 1\"/><limit lower=\"1\" upper=\"-1\" "
                                           "velocity=\"1\" effort=\"1\"/>")),
                {"j_bad", "limit"}},
        BadCase{"two_roots",
                "<robot name=\"bad\"><link name=\"base\"/><link name=\"child\"/>"
                "<link name=\"other_root\"/>" +
                    joint("revolute", "<axis xyz=\"0 0 1\"/>" + std::string(kLimits)) + "</robot>",
                {"other_root"}}),
    [](const auto& info) { return info.param.name; });

TEST(BadUrdfFile, MissingFileNamesThePath) {
  const std::string path = "/nonexistent/dir/robot_that_is_not_here.urdf";
  try {
    buildModelFromUrdf(path);
    ADD_FAILURE() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(BadUrdfFile, DirectoryIsNotAUrdf) {
  EXPECT_THROW(buildModelFromUrdf(assetPath("").string()), Error);
}

TEST(BadUrdfFile, ValidJointTypesStillLoadAfterErrors) {
  // The loader's console capture is restored after a failure: a good file still loads.
  EXPECT_THROW(buildModelFromUrdfString("<robot", {}, nullptr, kSource), Error);
  const Model m = buildModelFromUrdfString(
      twoLinks(joint("revolute", "<axis xyz=\"0 0 1\"/>" + std::string(kLimits)), kMass));
  EXPECT_EQ(m.nv, 1);
}

TEST(BadUrdfFile, ContinuousJointIgnoresPositionLimits) {
  // A continuous joint's q is (cos, sin): its bounds are [−1, 1] whatever <limit> says.
  const Model m = buildModelFromUrdfString(twoLinks(
      joint("continuous", "<axis xyz=\"0 1 0\"/><limit lower=\"5\" upper=\"-5\" effort=\"3\" "
                          "velocity=\"2\"/>"), kMass));
  ASSERT_EQ(m.nq, 2);
  EXPECT_EQ(m.lowerPositionLimit, Vector2(-1, -1));
  EXPECT_EQ(m.upperPositionLimit, Vector2(1, 1));
  EXPECT_DOUBLE_EQ(m.velocityLimit[0], 2.0);
  EXPECT_DOUBLE_EQ(m.effortLimit[0], 3.0);
}

}  // namespace
}  // namespace mcop::test
