#pragma once
// Helpers shared by the contact tests: the contact scenes (robot + contact set + nominal posture),
// seeded random states, finite differences through mcop::integrate, an independent solution of
// Gauss's least-constraint problem, whole-body momentum, and a matrix comparison that reports the
// worst failing entry (i, j) with both values.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "mcop/algorithms/com.hpp"
#include "mcop/algorithms/crba.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/algorithms/rnea.hpp"
#include "mcop/contact/contact_dynamics.hpp"
#include "mcop/multibody/configuration.hpp"
#include "mcop/multibody/srdf.hpp"
#include "mcop/multibody/urdf.hpp"
#include "numeric.hpp"
#include "test_support.hpp"

namespace mcop::test {

/// A project robot (assets/robots/FILE.urdf) or, when `shared`, ../shared/robots/FILE; loaded
/// once; nullptr when a shared robot is absent.
inline const Model* contactRobot(const std::string& file, RootJoint root, bool shared = false) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  const std::string key = file + "#" + rootJointName(root);
  if (const auto it = cache.find(key); it != cache.end()) return it->second.get();
  std::unique_ptr<Model> m;
  const std::filesystem::path p = shared ? sharedRobot(file) : assetPath(file);
  if (!p.empty()) {
    UrdfOptions o;
    o.root = root;
    o.packagesFromEnvironment = false;
    std::vector<std::string> warnings;  // unresolved meshes: irrelevant to dynamics
    m = std::make_unique<Model>(buildModelFromUrdf(p.string(), o, &warnings));
  }
  return cache.emplace(key, std::move(m)).first->second.get();
}

/// A robot with a set of contacts and a nominal configuration (SRDF posture or neutral).
struct Scene {
  std::string name;
  const Model* model = nullptr;
  std::vector<RigidContact> contacts;
  VectorX posture;
  int unactuated = 0;  ///< leading dofs of the root joint (no actuator)
};

/// Names of the scenes the contact tests run over: each contact type on a project robot, a mixed
/// set, and the shared robots (skipped without ../shared).
inline const std::vector<std::string>& sceneNames() {
  static const std::vector<std::string> n{"hopper_planar", "quadruped_3d",      "humanoid_6d",
                                          "humanoid_mixed", "hopper_loop_planar", "humanoid_loop_3d",
                                          "solo12_3d",      "talos_6d"};
  return n;
}

/// The scene `name` with Baumgarte gains kp, kd on every contact (references left at identity;
/// see setReferencesAt). nullopt for a shared robot when ../shared is absent.
inline std::optional<Scene> makeScene(const std::string& name, double kp = 0.0, double kd = 0.0) {
  Scene s;
  s.name = name;
  std::vector<std::pair<std::string, ContactType>> frames;
  std::vector<std::pair<std::string, std::string>> loops;  // loop closures (frame A, frame B)
  ContactType loopType = ContactType::Planar;
  std::string srdf, posture;
  if (name == "hopper_planar") {
    s.model = contactRobot("planar_hopper.urdf", RootJoint::Planar);
    frames = {{"foot_contact", ContactType::Planar}};
    srdf = "planar_hopper.srdf", posture = "standing";
    s.unactuated = 3;
  } else if (name == "quadruped_3d" || name == "solo12_3d") {
    s.model = name == "solo12_3d"
                  ? contactRobot("solo_description/robots/solo12.urdf", RootJoint::Free, true)
                  : contactRobot("quadruped.urdf", RootJoint::Free);
    for (const char* f : {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"})
      frames.emplace_back(f, ContactType::Point3D);
    if (name == "quadruped_3d") srdf = "quadruped.srdf", posture = "standing";
    s.unactuated = 6;
  } else if (name == "humanoid_6d" || name == "humanoid_mixed") {
    s.model = contactRobot("humanoid.urdf", RootJoint::Free);
    if (name == "humanoid_6d")
      frames = {{"left_sole", ContactType::Flat6D}, {"right_sole", ContactType::Flat6D}};
    else
      frames = {{"left_sole", ContactType::Flat6D},
                {"right_hand", ContactType::Point3D},
                {"right_sole", ContactType::Planar}};
    srdf = "humanoid.srdf", posture = "half_sitting";
    s.unactuated = 6;
  } else if (name == "hopper_loop_planar") {
    // A planar loop closure between two bodies of a floating-base robot (heel on the torso),
    // with a ground contact beside it.
    s.model = contactRobot("planar_hopper.urdf", RootJoint::Planar);
    frames = {{"foot_contact", ContactType::Planar}};
    loops = {{"heel", "torso"}};
    srdf = "planar_hopper.srdf", posture = "standing";
    s.unactuated = 3;
  } else if (name == "humanoid_loop_3d") {
    // A 3D loop closure: the hands held together (a spherical joint), standing on one 6D sole.
    s.model = contactRobot("humanoid.urdf", RootJoint::Free);
    frames = {{"left_sole", ContactType::Flat6D}};
    loops = {{"left_hand", "right_hand"}};
    loopType = ContactType::Point3D;
    srdf = "humanoid.srdf", posture = "half_sitting";
    s.unactuated = 6;
  } else if (name == "four_bar_loop") {
    // The four-bar linkage: fixed base, one planar loop, no other contact.
    s.model = contactRobot("four_bar.urdf", RootJoint::Fixed);
    loops = {{"coupler_end", "rocker_end"}};
  } else if (name == "talos_6d") {
    s.model = contactRobot("talos_data/robots/talos_reduced.urdf", RootJoint::Free, true);
    frames = {{"left_sole_link", ContactType::Flat6D}, {"right_sole_link", ContactType::Flat6D}};
    s.unactuated = 6;
  }
  if (!s.model) return std::nullopt;
  for (const auto& [f, t] : frames) s.contacts.push_back(makeContact(*s.model, f, t, kp, kd));
  for (const auto& [a, b] : loops) s.contacts.push_back(makeLoop(*s.model, a, b, loopType, kp, kd));
  s.posture = srdf.empty() ? neutral(*s.model)
                           : srdfPosture(*s.model, assetPath(srdf).string(), posture);
  return s;
}

/// Set every contact's reference to its placement at configuration q.
inline void setReferencesAt(const Model& model, std::vector<RigidContact>& contacts,
                            const VectorX& q) {
  Data d(model);
  forwardKinematics(model, d, q);
  setContactReferences(model, d, contacts);
}

/// A random state: q within the joint limits, v and τ uniform in [−1, 1].
struct State {
  VectorX q, v, tau;
};
inline State randomState(const Model& model, std::mt19937& rng) {
  State s;
  s.q = randomConfiguration(model, rng);
  s.v = randomVector(rng, model.nv);
  s.tau = randomVector(rng, model.nv);
  return s;
}

/// Gauss's principle solved without the library's KKT code: v̇ = v̇_p + N z with N an orthonormal
/// basis of ker J (SVD), v̇_p = −J⁺ γ, z = (Nᵀ M N)⁻¹ Nᵀ M (v̇_free − v̇_p).
inline VectorX gaussMinimiser(const MatrixX& M, const MatrixX& J, const VectorX& gamma,
                              const VectorX& ddqFree) {
  const Eigen::JacobiSVD<MatrixX> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Index nv = J.cols(), r = svd.rank();
  const VectorX ddqP = svd.solve(-gamma);
  const MatrixX N = svd.matrixV().rightCols(nv - r);
  const MatrixX NtM = N.transpose() * M;
  const VectorX z = (NtM * N).ldlt().solve(NtM * (ddqFree - ddqP));
  return ddqP + N * z;
}

/// Each contact's force (impulse) as a world wrench [f; n] about the world origin.
inline Vector6 contactWrenchAtOrigin(const Model& model, const std::vector<RigidContact>& contacts,
                                     const ContactData& cd, const VectorX& q,
                                     const VectorX& lambda) {
  Data d(model);
  forwardKinematics(model, d, q);
  Vector6 total = Vector6::Zero();
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const RigidContact& k = contacts[c];
    const int r = cd.rowOffset[c];
    const SE3 oMf = d.oMi[k.joint] * k.placement;
    Vector6 w;
    if (k.type == ContactType::Flat6D) {
      w = actForce(oMf, lambda.segment<6>(r));  // local wrench moved to the world origin
    } else {
      const Vector3 f = k.type == ContactType::Point3D ? Vector3(lambda.segment<3>(r))
                                                       : Vector3(lambda[r], 0.0, lambda[r + 1]);
      w << f, oMf.p.cross(f);  // world-axes force at the contact point
      if (k.isLoop()) {  // and its reaction −f on frame B: internal, so only the couple remains
        const Vector3 pB = (d.oMi[k.joint2] * k.placement2).p;
        w.tail<3>() -= pB.cross(f);
        w.head<3>() -= f;
      }
    }
    total += w;
  }
  return total;
}

/// Spatial momentum of the whole robot about the world origin, world axes: Σ X*(oMi) I_i v_i.
inline Vector6 momentumAtOrigin(const Model& model, const VectorX& q, const VectorX& v) {
  Data d(model);
  forwardKinematics(model, d, q, v);
  Vector6 h = Vector6::Zero();
  for (int i = 1; i < model.njoints; ++i) h += actForce(d.oMi[i], model.inertias[i].apply(d.v[i]));
  return h;
}

}  // namespace mcop::test
