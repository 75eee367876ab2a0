// Friction-cone and centre-of-pressure residuals: sign of the residual against the true cone,
// Jacobians against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mcop/contact/friction.hpp"
#include "mcop/error.hpp"
#include "mcop/spatial/se3.hpp"

namespace {

using namespace mcop;

// True (non-linearised) Coulomb condition ‖f_t‖ ≤ μ f_n about normal n.
bool insideTrueCone(const Vector3& f, const Vector3& n, double mu) {
  const double fn = n.dot(f);
  return fn >= 0.0 && (f - fn * n).norm() <= mu * fn;
}

TEST(FrictionCone, InnerPyramidIsConservative) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Matrix3 R = rpyToMatrix(0.2, -0.1, 0.7);
  const FrictionCone cone(0.7, 8, R, true);
  Eigen::VectorXd r(cone.nr());
  int inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vector3 f(u(rng), u(rng), u(rng));
    cone.calc(f, r);
    if (r.maxCoeff() <= 0.0) {
      ++inside;
      EXPECT_TRUE(insideTrueCone(f, R.col(2), 0.7)) << "pyramid admits a force outside the cone";
    }
  }
  EXPECT_GT(inside, 50);
}

TEST(FrictionCone, RowsAndSigns) {
  const FrictionCone cone(0.5, 4);
  ASSERT_EQ(cone.nr(), 5);
  Eigen::VectorXd r(5);
  cone.calc(Vector3(0.0, 0.0, 10.0), r);  // pure normal force: strictly feasible
  EXPECT_LT(r.maxCoeff(), 0.0);
  cone.calc(Vector3(0.0, 0.0, -1.0), r);  // pulling: violates unilaterality
  EXPECT_GT(r[4], 0.0);
  cone.calc(Vector3(10.0, 0.0, 1.0), r);  // sliding sideways: violates a facet
  EXPECT_GT(r.head(4).maxCoeff(), 0.0);
  EXPECT_NEAR(cone.muEffective, 0.5 * std::cos(M_PI / 4), 1e-15);
}

TEST(FrictionCone, JacobianMatchesFiniteDifferences) {
  const FrictionCone cone(0.9, 6, rpyToMatrix(0.3, 0.2, 0.1));
  const Vector3 f(0.3, -0.2, 2.0);
  Eigen::VectorXd rp(cone.nr()), rm(cone.nr());
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Vector3 e = Vector3::Zero();
    e[j] = h;
    cone.calc(f + e, rp);
    cone.calc(f - e, rm);
    const Eigen::VectorXd fd = (rp - rm) / (2 * h);
    for (int i = 0; i < cone.nr(); ++i) EXPECT_NEAR(fd[i], cone.A(i, j), 1e-8) << i << "," << j;
  }
}

TEST(FrictionCone, BadParameters) {
  EXPECT_THROW(FrictionCone(0.0), Error);
  EXPECT_THROW(FrictionCone(std::nan("")), Error);
  EXPECT_THROW(FrictionCone(0.5, 2), Error);
  EXPECT_THROW(FrictionCone2D(-1.0), Error);
  EXPECT_THROW(CenterOfPressureRegion(0.0, 0.1), Error);
}

TEST(FrictionCone2D, ExactInThePlane) {
  const FrictionCone2D cone(0.5);
  Eigen::VectorXd r(3);
  cone.calc(Vector2(0.49, 1.0), r);
  EXPECT_LE(r.maxCoeff(), 0.0);
  cone.calc(Vector2(0.51, 1.0), r);
  EXPECT_GT(r[0], 0.0);
  cone.calc(Vector2(-0.51, 1.0), r);
  EXPECT_GT(r[1], 0.0);
  cone.calc(Vector2(0.0, -1.0), r);
  EXPECT_GT(r[2], 0.0);
}

TEST(CenterOfPressure, RegionMatchesCopInsideRectangle) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const CenterOfPressureRegion region(0.1, 0.05);
  Eigen::VectorXd r(4);
  for (int k = 0; k < 500; ++k) {
    Vector6 w;
    w << u(rng), u(rng), 1.0 + std::abs(u(rng)) * 50.0, u(rng) * 3.0, u(rng) * 6.0, u(rng);
    Vector2 p;
    Eigen::Matrix<double, 2, 6> J;
    ASSERT_TRUE(centerOfPressure(w, p, J));
    region.calc(w, r);
    const bool inside = std::abs(p.x()) <= 0.1 && std::abs(p.y()) <= 0.05;
    EXPECT_EQ(inside, r.maxCoeff() <= 0.0) << "cop " << p.transpose();
  }
}

// The wrench cone against its physical meaning: any four forces at the sole's corners, each in
// its Coulomb pyramid (|f_x|, |f_y| ≤ μ f_z; the friction rows use the pyramid inscribed in the
// cone, so the corners use that one), sum to a wrench inside every row; a pure yaw torque is
// bounded by μ (X + Y) f_z, a hair beyond it is outside.
TEST(WrenchCone, CornerForcesInsideTheirPyramidsAreInside) {
  const double mu = 0.7, X = 0.1, Y = 0.05;
  const WrenchCone cone(mu, X, Y);
  ASSERT_EQ(cone.nr(), 17);
  const double muIn = mu * std::cos(M_PI / 4.0);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  Eigen::VectorXd r(cone.nr());
  const Vector3 corners[4] = {{X, Y, 0}, {X, -Y, 0}, {-X, Y, 0}, {-X, -Y, 0}};
  double tight = -1e9;
  for (int k = 0; k < 2000; ++k) {
    Vector6 w = Vector6::Zero();
    for (const Vector3& c : corners) {
      const double fz = 50.0 * pos(rng);
      // mostly at the pyramid's edges, where the yaw rows are tight
      const double sx = k % 2 ? (u(rng) > 0 ? 1.0 : -1.0) : u(rng);
      const double sy = k % 2 ? (u(rng) > 0 ? 1.0 : -1.0) : u(rng);
      const Vector3 f(sx * muIn * fz, sy * muIn * fz, fz);
      w.head<3>() += f;
      w.tail<3>() += c.cross(f);
    }
    cone.calc(w, r);
    EXPECT_LE(r.maxCoeff(), 1e-9 * (1.0 + w.norm())) << "w = " << w.transpose();
    tight = std::max(tight, r.segment(cone.yawRow(), 8).maxCoeff() / w[2]);
  }
  EXPECT_GT(tight, -0.05) << "the yaw rows are never close to tight: too loose a bound";

  const double fz = 100.0, limit = mu * (X + Y) * fz;
  Vector6 w;
  w << 0, 0, fz, 0, 0, 0.99 * limit;
  cone.calc(w, r);
  EXPECT_LE(r.maxCoeff(), 0.0);
  w[5] = 1.01 * limit;
  cone.calc(w, r);
  EXPECT_GT(r.segment(cone.yawRow(), 8).maxCoeff(), 0.0);
  w[5] = -1.01 * limit;
  cone.calc(w, r);
  EXPECT_GT(r.segment(cone.yawRow(), 8).maxCoeff(), 0.0);
  EXPECT_THROW(WrenchCone(mu, 0.0, Y), Error);
  EXPECT_THROW(WrenchCone(-1.0, X, Y), Error);
}

TEST(CenterOfPressure, JacobianMatchesFiniteDifferences) {
  Vector6 w;
  w << 0.1, -0.3, 40.0, 1.5, -2.0, 0.2;
  Vector2 p, pp, pm;
  Eigen::Matrix<double, 2, 6> J, Jt;
  ASSERT_TRUE(centerOfPressure(w, p, J));
  EXPECT_NEAR(p.x(), 2.0 / 40.0, 1e-15);  // x = −τ_y / f_z
  EXPECT_NEAR(p.y(), 1.5 / 40.0, 1e-15);  // y = τ_x / f_z
  const double h = 1e-6;
  for (int j = 0; j < 6; ++j) {
    Vector6 e = Vector6::Zero();
    e[j] = h;
    centerOfPressure(w + e, pp, Jt);
    centerOfPressure(w - e, pm, Jt);
    const Vector2 fd = (pp - pm) / (2 * h);
    EXPECT_NEAR(fd.x(), J(0, j), 1e-9) << j;
    EXPECT_NEAR(fd.y(), J(1, j), 1e-9) << j;
  }
  w[2] = 0.0;
  EXPECT_FALSE(centerOfPressure(w, p, J));
}

}  // namespace
