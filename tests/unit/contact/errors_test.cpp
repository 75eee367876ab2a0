// Errors at the boundary (mcop::Error naming the culprit) and errors as values inside the solver:
// rank-deficient contact sets return ContactStatus::RankDeficient with NaN-free outputs, and a
// small damping turns them into a well-posed (regularised) solve.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "contact_fixtures.hpp"
#include "mcop/error.hpp"

namespace mcop::test {
namespace {

/// The message of the mcop::Error thrown by f, or "" (with a failure) if none is thrown.
template <class F>
std::string errorMessage(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected mcop::Error, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected mcop::Error, nothing thrown";
  return "";
}

const Model& quadruped() { return *contactRobot("quadruped.urdf", RootJoint::Free); }
const Model& hopper() { return *contactRobot("planar_hopper.urdf", RootJoint::Planar); }
const Model& humanoid() { return *contactRobot("humanoid.urdf", RootJoint::Free); }

TEST(ContactErrors, MissingFrameIsNamed) {
  const std::string msg =
      errorMessage([] { makeContact(quadruped(), "FL_TOE", ContactType::Point3D); });
  EXPECT_NE(msg.find("FL_TOE"), std::string::npos) << msg;
}

TEST(ContactErrors, FrameOfTheWorldIsRejected) {
  const Model& arm = *contactRobot("arm7.urdf", RootJoint::Fixed);
  ASSERT_TRUE(arm.existFrame("arm_base"));
  const std::string msg =
      errorMessage([&] { makeContact(arm, "arm_base", ContactType::Flat6D); });
  EXPECT_NE(msg.find("arm_base"), std::string::npos) << msg;
  EXPECT_NO_THROW(makeContact(arm, "tool", ContactType::Flat6D));
}

TEST(ContactErrors, InvalidBaumgarteGainsAreRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [kp, kd] : std::vector<std::pair<double, double>>{
           {-1.0, 0.0}, {0.0, -1.0}, {nan, 0.0}, {0.0, nan}, {inf, 0.0}}) {
    const std::string msg = errorMessage(
        [&, kp = kp, kd = kd] { makeContact(quadruped(), "FL_FOOT", ContactType::Point3D, kp, kd); });
    EXPECT_NE(msg.find("FL_FOOT"), std::string::npos) << msg;
  }
}

TEST(ContactErrors, ContactTypeNames) {
  for (const ContactType t : {ContactType::Planar, ContactType::Point3D, ContactType::Flat6D})
    EXPECT_EQ(parseContactType(contactTypeName(t)), t) << contactTypeName(t);
  const std::string msg = errorMessage([] { parseContactType("bad"); });
  EXPECT_NE(msg.find("bad"), std::string::npos) << msg;
  EXPECT_THROW(parseContactType(""), Error);
}

TEST(ContactErrors, ContactDimensions) {
  EXPECT_EQ(makeContact(hopper(), "toe", ContactType::Planar).dim(), 2);
  EXPECT_EQ(makeContact(quadruped(), "FL_FOOT", ContactType::Point3D).dim(), 3);
  EXPECT_EQ(makeContact(humanoid(), "left_sole", ContactType::Flat6D).dim(), 6);
  const std::vector<RigidContact> cs{makeContact(humanoid(), "left_sole", ContactType::Flat6D),
                                     makeContact(humanoid(), "right_hand", ContactType::Point3D),
                                     makeContact(humanoid(), "left_hand", ContactType::Planar)};
  const ContactData cd(humanoid(), cs);
  EXPECT_EQ(cd.nc, 11);
  EXPECT_EQ(cd.rowOffset, (std::vector<int>{0, 6, 9}));
}

// ---- rank-deficient contact sets ------------------------------------------------------------------

struct Deficient {
  std::string name;
  const Model* model;
  std::vector<RigidContact> contacts;
};

/// Sets whose rows are linearly dependent for every configuration: the same point twice; toe and
/// heel of the hopper's rigid foot (4 planar rows on a body with 3 planar dofs — the distance
/// between the two points is fixed); toe + heel + foot_contact (6 rows, rank 3); a 6D sole plus a
/// point of the same foot.
std::vector<Deficient> deficientSets() {
  auto c = [](const Model& m, const char* f, ContactType t) { return makeContact(m, f, t); };
  const Model &Q = quadruped(), &H = hopper(), &U = humanoid();
  using T = ContactType;
  return {
      {"same_point_twice", &Q,
       {c(Q, "FL_FOOT", T::Point3D), c(Q, "FR_FOOT", T::Point3D), c(Q, "FL_FOOT", T::Point3D)}},
      {"toe_heel_planar", &H, {c(H, "toe", T::Planar), c(H, "heel", T::Planar)}},
      {"toe_heel_center", &H,
       {c(H, "toe", T::Planar), c(H, "heel", T::Planar), c(H, "foot_contact", T::Planar)}},
      {"sole_and_point", &U, {c(U, "left_sole", T::Flat6D), c(U, "left_sole", T::Point3D)}},
  };
}

TEST(RankDeficient, WellPosedSubsetsAreOk) {
  // Control: one point of the hopper's foot, and the quadruped's four distinct feet, solve.
  std::mt19937 rng(41);
  for (const auto& [m, frames, type] :
       std::vector<std::tuple<const Model*, std::vector<std::string>, ContactType>>{
           {&hopper(), {"toe"}, ContactType::Planar},
           {&hopper(), {"foot_contact"}, ContactType::Planar},
           {&quadruped(), {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}, ContactType::Point3D}}) {
    std::vector<RigidContact> cs;
    for (const std::string& f : frames) cs.push_back(makeContact(*m, f, type));
    Data d(*m);
    ContactData cd(*m, cs);
    const State s = randomState(*m, rng);
    EXPECT_EQ(contactDynamics(*m, d, cs, cd, s.q, s.v, s.tau), ContactStatus::Ok) << frames[0];
  }
}

TEST(RankDeficient, StatusIsReportedAndOutputsStayFinite) {
  std::mt19937 rng(42);
  for (const Deficient& set : deficientSets()) {
    SCOPED_TRACE(set.name);
    const Model& m = *set.model;
    Data d(m);
    ContactData cd(m, set.contacts);
    for (int n = 0; n < 3; ++n) {
      const State s = randomState(m, rng);
      EXPECT_EQ(contactDynamics(m, d, set.contacts, cd, s.q, s.v, s.tau),
                ContactStatus::RankDeficient);
      EXPECT_TRUE(cd.ddq.allFinite());
      EXPECT_TRUE(cd.lambda.allFinite());
      EXPECT_EQ(impulseDynamics(m, d, set.contacts, cd, s.q, s.v), ContactStatus::RankDeficient);
      EXPECT_TRUE(cd.vplus.allFinite());
      EXPECT_TRUE(cd.impulse.allFinite());
    }
  }
}

TEST(RankDeficient, DampingRegularisesTheSolve) {
  // With damping μ the forces solve (S + μ I) λ = −(γ + J v̇_free), so J v̇ + γ = −μ λ.
  constexpr double mu = 1e-6;
  std::mt19937 rng(43);
  for (const Deficient& set : deficientSets()) {
    SCOPED_TRACE(set.name);
    const Model& m = *set.model;
    Data d(m);
    ContactData cd(m, set.contacts);
    const State s = randomState(m, rng);
    ASSERT_EQ(contactDynamics(m, d, set.contacts, cd, s.q, s.v, s.tau, mu), ContactStatus::Ok);
    ASSERT_TRUE(cd.lambda.allFinite());
    ASSERT_TRUE(cd.ddq.allFinite());
    // Rounding of J v̇ scales with |J| |v̇|: an inconsistent drift (toe and heel cannot both have
    // zero classical acceleration while the foot turns) makes λ = O(1/μ).
    const VectorX residual = cd.Jc * cd.ddq + cd.gamma;
    const double tol = 1e-9 * (1.0 + cd.gamma.norm() + cd.Jc.norm() * cd.ddq.norm());
    expectMatrixNear(residual, -mu * cd.lambda, tol, "J ddq + gamma vs -mu lambda");
    ASSERT_EQ(impulseDynamics(m, d, set.contacts, cd, s.q, s.v, 0.0, mu), ContactStatus::Ok);
    EXPECT_TRUE(cd.vplus.allFinite());
    EXPECT_TRUE(cd.impulse.allFinite());
  }
}

TEST(RankDeficient, DuplicatedPointSharesTheForceOfASingleContact) {
  // The damped (minimum-norm) solution splits the force of FL_FOOT evenly between its two copies;
  // their sum is the force of the well-posed set, up to O(μ).
  const Model& m = quadruped();
  const auto c = [&](const char* f) { return makeContact(m, f, ContactType::Point3D); };
  const std::vector<RigidContact> single{c("FL_FOOT"), c("FR_FOOT")};
  const std::vector<RigidContact> twice{c("FL_FOOT"), c("FR_FOOT"), c("FL_FOOT")};
  Data d(m);
  ContactData c1(m, single), c2(m, twice);
  std::mt19937 rng(44);
  const State s = randomState(m, rng);
  ASSERT_EQ(contactDynamics(m, d, single, c1, s.q, s.v, s.tau), ContactStatus::Ok);
  ASSERT_EQ(contactDynamics(m, d, twice, c2, s.q, s.v, s.tau, 1e-8), ContactStatus::Ok);
  const double scale = 1.0 + scaleOf(c1.lambda);
  expectMatrixNear(c2.lambda.head<3>(), c2.lambda.tail<3>(), 1e-6 * scale, "copies of FL_FOOT");
  expectMatrixNear(VectorX(c2.lambda.head<3>() + c2.lambda.tail<3>()), c1.lambda.head<3>(),
                   1e-5 * scale, "FL_FOOT total");
  expectMatrixNear(c2.lambda.segment<3>(3), c1.lambda.tail<3>(), 1e-5 * scale, "FR_FOOT");
  expectMatrixNear(c2.ddq, c1.ddq, 1e-5 * (1.0 + scaleOf(c1.ddq)), "ddq");
}

}  // namespace
}  // namespace mcop::test

namespace mcop::test {
namespace {

TEST(LoopErrors, BadLoopClosuresAreNamed) {
  const Model& fb = *contactRobot("four_bar.urdf", RootJoint::Fixed);
  EXPECT_NE(errorMessage([&] { makeLoop(fb, "coupler_end", "rocker_tip", ContactType::Planar); }).find("rocker_tip"),
            std::string::npos);
  EXPECT_NE(errorMessage([&] { makeLoop(fb, "coupler_end", "coupler_end", ContactType::Planar); }).find("must differ"),
            std::string::npos);
  EXPECT_NE(errorMessage([&] { makeLoop(fb, "coupler_end", "coupler", ContactType::Planar); }).find("one body"),
            std::string::npos);
  EXPECT_NE(errorMessage([&] { makeLoop(fb, "coupler_end", "rocker_end", ContactType::Flat6D); }).find("not 6d"),
            std::string::npos);
  EXPECT_NE(errorMessage([&] { makeLoop(fb, "coupler_end", "rocker_end", ContactType::Planar, -1.0); }).find("gains"),
            std::string::npos);
}

}  // namespace
}  // namespace mcop::test
