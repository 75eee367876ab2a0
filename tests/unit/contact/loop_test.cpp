// Loop closures (the notes' J_e λ_e): the four-bar linkage, a tree closed by one point-on-point
// constraint, simulated with the library's KKT dynamics and judged by laws that do not use its
// contact code: the loop stays closed, the frictionless mechanism keeps its energy (the loop force
// does no work), action and reaction inside the loop leave inverse dynamics balanced, and a
// one-degree-of-freedom mechanism has a Delassus matrix of full rank 2.
#include <gtest/gtest.h>

#include "contact_fixtures.hpp"
#include <Eigen/Eigenvalues>

#include "mcop/algorithms/energy.hpp"
#include "mcop/algorithms/jacobian.hpp"

namespace mcop::test {
namespace {

const Model& fourBar() { return *contactRobot("four_bar.urdf", RootJoint::Fixed); }

/// The four-bar assembled with the crank up (assets/robots/four_bar.urdf).
VectorX assembled() {
  VectorX q(3);
  q << -1.570796326795, 1.188404169350, -1.500371889495;
  return q;
}

Vector3 gap(const Model& m, const VectorX& q) {
  Data d(m);
  forwardKinematics(m, d, q);
  const Vector3 a = updateFramePlacement(m, d, m.getFrameId("coupler_end")).p;
  const Vector3 b = updateFramePlacement(m, d, m.getFrameId("rocker_end")).p;
  return a - b;
}

TEST(FourBar, TheAssembledConfigurationClosesTheLoop) {
  EXPECT_LT(gap(fourBar(), assembled()).norm(), 1e-11);
}

TEST(FourBar, FallsUnderGravityWithTheLoopClosedAndTheEnergyKept) {
  // RK4 on (q, v) with v̇ from contactDynamics, τ = 0, from rest at the assembled configuration;
  // Baumgarte gains hold the position-level drift of an acceleration-level constraint.
  const Model& m = fourBar();
  const std::vector<RigidContact> loops{makeLoop(m, "coupler_end", "rocker_end", ContactType::Planar, 100.0, 20.0)};
  Data d(m);
  ContactData cd(m, loops);
  const VectorX tau = VectorX::Zero(m.nv);
  auto accel = [&](const VectorX& q, const VectorX& v) {
    EXPECT_EQ(contactDynamics(m, d, loops, cd, q, v, tau), ContactStatus::Ok);
    return VectorX(cd.ddq);
  };
  auto energy = [&](const VectorX& q, const VectorX& v) {
    return computeKineticEnergy(m, d, q, v) + computePotentialEnergy(m, d, q);
  };
  VectorX q = assembled(), v = VectorX::Zero(m.nv);
  const double e0 = energy(q, v);
  const double h = 1e-3;
  double worstGap = 0.0, worstEnergy = 0.0, travel = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const VectorX a1 = accel(q, v);
    const VectorX q2 = q + 0.5 * h * v, v2 = v + 0.5 * h * a1;
    const VectorX a2 = accel(q2, v2);
    const VectorX q3 = q + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
    const VectorX a3 = accel(q3, v3);
    const VectorX q4 = q + h * v3, v4 = v + h * a3;
    const VectorX a4 = accel(q4, v4);
    const VectorX qn = q + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
    v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    travel = std::max(travel, std::abs(qn[0] - assembled()[0]));
    q = qn;
    worstGap = std::max(worstGap, gap(m, q).norm());
    worstEnergy = std::max(worstEnergy, std::abs(energy(q, v) - e0));
  }
  EXPECT_GT(travel, 0.5) << "the linkage should swing (the crank turned by " << travel << " rad)";
  EXPECT_LT(worstGap, 1e-7) << "the loop opened by " << worstGap << " m";
  EXPECT_LT(worstEnergy, 1e-6) << "energy drifted by " << worstEnergy << " J of " << e0;
}

TEST(FourBar, LoopForceIsActionAndReaction) {
  // Inverse dynamics with the loop's force on A and its reaction on B as external forces reproduces
  // τ: RNEA(q, v, v̇, fext) = τ, and the generalised force Jᵀλ equals J_Aᵀλ − J_Bᵀλ.
  const Model& m = fourBar();
  const std::vector<RigidContact> loops{makeLoop(m, "coupler_end", "rocker_end", ContactType::Planar)};
  Data d(m);
  ContactData cd(m, loops);
  std::mt19937 rng(5);
  const VectorX q = assembled(), v = VectorX::Zero(m.nv), tau = randomVector(rng, m.nv);
  ASSERT_EQ(contactDynamics(m, d, loops, cd, q, v, tau), ContactStatus::Ok);
  Data e(m);
  forwardKinematics(m, e, q);
  computeJointJacobians(m, e, q);
  Matrix6X JA = Matrix6X::Zero(6, m.nv), JB = Matrix6X::Zero(6, m.nv);
  updateFramePlacements(m, e);
  getFrameJacobian(m, e, m.getFrameId("coupler_end"), ReferenceFrame::LOCAL_WORLD_ALIGNED, JA);
  getFrameJacobian(m, e, m.getFrameId("rocker_end"), ReferenceFrame::LOCAL_WORLD_ALIGNED, JB);
  const Vector3 f(cd.lambda[0], 0.0, cd.lambda[1]);
  const VectorX gen = JA.topRows<3>().transpose() * f - JB.topRows<3>().transpose() * f;
  expectMatrixNear(VectorX(cd.Jc.transpose() * cd.lambda), gen, 1e-12, "Jc^T lambda vs J_A^T f - J_B^T f");
  const VectorX lhs = rnea(m, e, q, v, cd.ddq);
  expectMatrixNear(lhs, VectorX(tau + gen), 1e-9, "M vdot + h vs tau + loop forces");
  // 3 joints, 2 independent loop rows: S is 2 × 2 and positive definite.
  const Eigen::SelfAdjointEigenSolver<MatrixX> es(cd.S);
  EXPECT_GT(es.eigenvalues().minCoeff(), 1e-3);
}

}  // namespace
}  // namespace mcop::test
