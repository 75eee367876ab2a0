// The centroidal momentum h_G = [m ċ; L_G] and its derivatives (algorithms/centroidal.hpp), on
// every robot: A_G v = h_G, the linear half against the CoM Jacobian, ∂h_G/∂q and ∂h_G/∂v against
// central differences through integrate, and two independent physics references:
//   - a free-flying robot's base rows of M(q) v are its total momentum in the base frame at the
//     base origin (CRBA), which moved to G must be h_G;
//   - with no joint torques and no contact, only gravity acts on a free (or planar-root) robot,
//     so ḣ_G = ∂h_G/∂q v + A_G v̇ (v̇ from ABA) = [m g; 0]: the angular momentum about G is
//     conserved and the linear momentum falls at m g.
#include <gtest/gtest.h>

#include "mcop/algorithms/aba.hpp"
#include "mcop/algorithms/centroidal.hpp"
#include "mcop/algorithms/com.hpp"
#include "mcop/algorithms/crba.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "robots.hpp"

namespace mcop::test {
namespace {

class Centroidal : public RobotTest {};

double scaleOfState(const Model& m, const VectorX& v) { return m.totalMass() * (1.0 + v.norm()); }

TEST_P(Centroidal, MapTimesVelocityIsTheMomentum) {
  const Model& m = model();
  Data d(m);
  CentroidalTerms t(m);
  std::mt19937 rng(91);
  for (int s = 0; s < 3; ++s) {
    const State st = randomState(m, rng);
    computeCentroidalMomentumDerivatives(m, d, t, st.q, st.v);
    const Vector6 hg = t.hg;
    const double tol = 1e-12 * scaleOfState(m, st.v);
    expectMatrixNear(t.Ag * st.v, hg, tol, GetParam() + ": Ag v vs hg");
    // the momentum-only call gives the same h_G
    Data d2(m);
    CentroidalTerms t2(m);
    expectMatrixNear(computeCentroidalMomentum(m, d2, t2, st.q, st.v), hg, 0.0, "hg");
    // p = m ċ = m Jcom v, and G is the centre of mass
    Data c(m);
    const Matrix3X& Jcom = jacobianCenterOfMass(m, c, st.q);
    EXPECT_NEAR(t.mass, c.mass, 1e-12 * c.mass);
    expectMatrixNear(t.com, c.com, 1e-12 * (1.0 + c.com.norm()), "com");
    expectMatrixNear(hg.head<3>(), c.mass * Jcom * st.v, tol, GetParam() + ": p vs m Jcom v");
  }
}

TEST_P(Centroidal, DerivativesMatchFiniteDifferences) {
  const Model& m = model();
  Data d(m), fd(m);
  CentroidalTerms t(m), tf(m);
  std::mt19937 rng(92);
  const double h = 1e-6;
  for (int s = 0; s < 3; ++s) {
    const State st = randomState(m, rng);
    computeCentroidalMomentumDerivatives(m, d, t, st.q, st.v);
    const MatrixX dq = fdConfiguration(m, st.q, h, [&](const VectorX& q) -> VectorX {
      return computeCentroidalMomentum(m, fd, tf, q, st.v);
    });
    const MatrixX dv = fdVector(st.v, h, [&](const VectorX& v) -> VectorX {
      return computeCentroidalMomentum(m, fd, tf, st.q, v);
    });
    const double tol = fdTolerance(h, scaleOfState(m, st.v));
    expectMatrixNear(t.dhg_dq, dq, tol, GetParam() + ": dhg/dq");
    expectMatrixNear(t.Ag, dv, tol, GetParam() + ": dhg/dv");
  }
}

bool hasFreeRoot(const Model& m) {
  return m.njoints > 1 && (m.joints[1].type == JointType::FreeFlyer || m.joints[1].type == JointType::Planar);
}

MCOP_INSTANTIATE_OVER_ROBOTS(Centroidal);

// The robots with a root that moves freely: free flyers, and the planar hopper's x–z root.
class CentroidalFree : public RobotTest {};
const std::vector<std::string> kFreeFlyers{"quadruped", "humanoid", "solo12", "talos_reduced"};

TEST_P(CentroidalFree, FreeFlyerBaseRowsOfTheMassMatrixAreTheMomentum) {
  const Model& m = model();
  ASSERT_EQ(m.joints[1].type, JointType::FreeFlyer);
  Data d(m), c(m);
  CentroidalTerms t(m);
  std::mt19937 rng(93);
  for (int s = 0; s < 3; ++s) {
    const State st = randomState(m, rng);
    const Vector6 hg = computeCentroidalMomentum(m, d, t, st.q, st.v);
    const MatrixX M = crba(m, c, st.q);
    const Vector6 hb = M.topRows<6>() * st.v;  // [f; τ] in the base frame, at the base origin
    forwardKinematics(m, c, st.q);
    const SE3& oMb = c.oMi[1];
    Vector6 ref;
    ref.head<3>() = oMb.R * hb.head<3>();
    ref.tail<3>() = oMb.R * hb.tail<3>() + (oMb.p - t.com).cross(ref.head<3>());
    expectMatrixNear(hg, ref, 1e-11 * scaleOfState(m, st.v), GetParam() + ": hg vs CRBA base rows");
  }
}

class CentroidalFreeOrPlanar : public RobotTest {};

TEST_P(CentroidalFreeOrPlanar, OnlyGravityChangesTheMomentumOfAFreeRobot) {
  const Model& m = model();
  ASSERT_TRUE(hasFreeRoot(m));
  Data d(m), a(m);
  CentroidalTerms t(m);
  std::mt19937 rng(94);
  for (int s = 0; s < 3; ++s) {
    const State st = randomState(m, rng);
    const VectorX vdot = aba(m, a, st.q, st.v, VectorX::Zero(m.nv));
    computeCentroidalMomentumDerivatives(m, d, t, st.q, st.v);
    const Vector6 rate = t.dhg_dq * st.v + t.Ag * vdot;
    Vector6 ref = Vector6::Zero();
    ref.head<3>() = t.mass * m.gravity.head<3>();
    expectMatrixNear(rate, ref, 1e-9 * scaleOfState(m, st.v) * (1.0 + st.v.squaredNorm()),
                     GetParam() + ": dh_G/dt vs m g");
  }
}

auto robotName = [](const ::testing::TestParamInfo<std::string>& info) { return info.param; };
INSTANTIATE_TEST_SUITE_P(Robots, CentroidalFree, ::testing::ValuesIn(kFreeFlyers), robotName);
INSTANTIATE_TEST_SUITE_P(Robots, CentroidalFreeOrPlanar,
                         ::testing::Values("quadruped", "humanoid", "solo12", "talos_reduced", "planar_hopper"),
                         robotName);

}  // namespace
}  // namespace mcop::test
