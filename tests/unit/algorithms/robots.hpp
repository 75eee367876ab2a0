#pragma once
// Shared helpers of the algorithm tests: the robot list (project assets plus the shared robots
// when ../shared is present), seeded random states, finite differences taken through
// mcop::integrate, and a matrix comparison that reports the worst failing entry once.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mcop/algorithms/kinematics.hpp"
#include "mcop/lie/se3.hpp"
#include "mcop/multibody/configuration.hpp"
#include "mcop/multibody/data.hpp"
#include "mcop/multibody/urdf.hpp"
#include "numeric.hpp"
#include "test_support.hpp"

namespace mcop::test {

inline Model loadRobot(const std::filesystem::path& path, RootJoint root) {
  UrdfOptions options;
  options.root = root;
  std::vector<std::string> warnings;  // unresolved meshes of the shared robots: irrelevant here
  return buildModelFromUrdf(path.string(), options, &warnings);
}

/// Names of the robots every algorithm test runs over: the project's fixed, planar and
/// free-flyer models, the double pendulum with `continuous` hinges (q = (cos, sin) per joint:
/// no asset has that joint kind), then solo12 and talos_reduced (free flyer) from ../shared.
inline const std::vector<std::string>& allRobotNames() {
  static const std::vector<std::string> names{
      "two_link_pendulum", "two_link_pendulum_continuous", "offset_pendulum", "cart_pole",
      "planar_hopper",     "arm7",                         "quadruped",       "humanoid",
      "solo12",            "talos_reduced"};
  return names;
}

/// The double pendulum with every revolute joint turned into a continuous one.
inline Model continuousDoublePendulum() {
  const std::filesystem::path path = assetPath("two_link_pendulum.urdf");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const std::string from = "type=\"revolute\"", to = "type=\"continuous\"";
  for (std::size_t at = xml.find(from); at != std::string::npos; at = xml.find(from, at))
    xml.replace(at, from.size(), to);
  std::vector<std::string> warnings;
  return buildModelFromUrdfString(xml, UrdfOptions{}, &warnings, "two_link_pendulum_continuous",
                                  path.parent_path().string());
}

/// The model of robot `name`, loaded once; nullptr for a shared robot when ../shared is absent.
inline const Model* findRobot(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  if (const auto it = cache.find(name); it != cache.end()) return it->second.get();
  std::unique_ptr<Model> m;
  if (name == "solo12" || name == "talos_reduced") {
    const std::filesystem::path p = sharedRobot(name == "solo12"
                                                    ? "solo_description/robots/solo12.urdf"
                                                    : "talos_data/robots/talos_reduced.urdf");
    if (!p.empty()) m = std::make_unique<Model>(loadRobot(p, RootJoint::Free));
  } else if (name == "two_link_pendulum_continuous") {
    m = std::make_unique<Model>(continuousDoublePendulum());
  } else {
    const RootJoint root = name == "planar_hopper"                      ? RootJoint::Planar
                           : (name == "quadruped" || name == "humanoid") ? RootJoint::Free
                                                                         : RootJoint::Fixed;
    m = std::make_unique<Model>(loadRobot(assetPath(name + ".urdf"), root));
  }
  return cache.emplace(name, std::move(m)).first->second.get();
}

/// The model of a project robot (these always exist).
inline const Model& robotModel(const std::string& name) { return *findRobot(name); }

/// Fixture of the tests run over every robot of allRobotNames() (skipped when absent).
class RobotTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    model_ = findRobot(GetParam());
    if (!model_) GTEST_SKIP() << GetParam() << ": ../shared is absent";
  }
  const Model& model() const { return *model_; }

 private:
  const Model* model_ = nullptr;
};

/// Instantiate a RobotTest-derived suite over every robot, named after the robot.
#define MCOP_INSTANTIATE_OVER_ROBOTS(Suite)                                          \
  INSTANTIATE_TEST_SUITE_P(Robots, Suite, ::testing::ValuesIn(::mcop::test::allRobotNames()), \
                           [](const ::testing::TestParamInfo<std::string>& info) { return info.param; })

/// A random state (q within the joint limits, v, a and τ uniform in [−1, 1]).
struct State {
  VectorX q, v, a, tau;
};
inline State randomState(const Model& model, std::mt19937& rng) {
  State s;
  s.q = randomConfiguration(model, rng);
  s.v = randomVector(rng, model.nv);
  s.a = randomVector(rng, model.nv);
  s.tau = randomVector(rng, model.nv);
  return s;
}

/// Frames worth testing: every frame carried by a moving joint (the universe's are static).
inline std::vector<int> movingFrames(const Model& model) {
  std::vector<int> out;
  for (std::size_t f = 0; f < model.frames.size(); ++f)
    if (model.frames[f].parentJoint > 0) out.push_back(static_cast<int>(f));
  return out;
}

}  // namespace mcop::test
