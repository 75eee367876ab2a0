#include "mcop/contact/friction.hpp"

#include <cmath>

#include "mcop/error.hpp"

namespace mcop {

FrictionCone::FrictionCone(double mu_, int nf_, const Matrix3& R, bool inner) : mu(mu_), nf(nf_) {
  if (!(mu > 0.0) || !std::isfinite(mu)) throw Error("friction cone: μ must be positive and finite");
  if (nf < 3) throw Error("friction cone: at least 3 facets are needed (got " + std::to_string(nf) + ")");
  muEffective = inner ? mu * std::cos(M_PI / nf) : mu;
  A.resize(nf + 1, 3);
  const Vector3 t1 = R.col(0), t2 = R.col(1), n = R.col(2);
  for (int i = 0; i < nf; ++i) {
    const double th = 2.0 * M_PI * i / nf;
    A.row(i) = (std::cos(th) * t1 + std::sin(th) * t2 - muEffective * n).transpose();
  }
  A.row(nf) = -n.transpose();
}

FrictionCone2D::FrictionCone2D(double mu_) : mu(mu_) {
  if (!(mu > 0.0) || !std::isfinite(mu)) throw Error("friction cone: μ must be positive and finite");
  A << 1.0, -mu, -1.0, -mu, 0.0, -1.0;
}

CenterOfPressureRegion::CenterOfPressureRegion(double lx_, double ly_) : lx(lx_), ly(ly_) {
  if (!(lx > 0.0) || !(ly > 0.0) || !std::isfinite(lx) || !std::isfinite(ly))
    throw Error("centre-of-pressure region: half lengths must be positive and finite");
  A.setZero();
  A(0, 2) = -ly; A(0, 3) = 1.0;
  A(1, 2) = -ly; A(1, 3) = -1.0;
  A(2, 2) = -lx; A(2, 4) = -1.0;
  A(3, 2) = -lx; A(3, 4) = 1.0;
}

WrenchCone::WrenchCone(double mu_, double lx_, double ly_, int nf_, bool inner)
    : mu(mu_), lx(lx_), ly(ly_), nf(nf_) {
  const FrictionCone cone(mu, nf, Matrix3::Identity(), inner);  // checks μ and nf
  const CenterOfPressureRegion cop(lx, ly);                      // checks the half lengths
  A = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(nf + 13, 6);
  A.topLeftCorner(nf + 1, 3) = cone.A;
  A.block<4, 6>(nf + 1, 0) = cop.A;
  const double X = lx, Y = ly;
  int row = nf + 5;
  for (const double s1 : {1.0, -1.0})
    for (const double s2 : {1.0, -1.0}) {
      // τ_z ≤ τ_max
      A(row, 5) = 1.0;
      A(row, 0) = s1 * Y;
      A(row, 3) = s1 * mu;
      A(row, 1) = s2 * X;
      A(row, 4) = s2 * mu;
      A(row, 2) = -mu * (X + Y);
      ++row;
      // τ_z ≥ τ_min
      A(row, 5) = -1.0;
      A(row, 0) = s1 * Y;
      A(row, 3) = -s1 * mu;
      A(row, 1) = s2 * X;
      A(row, 4) = -s2 * mu;
      A(row, 2) = -mu * (X + Y);
      ++row;
    }
}

bool centerOfPressure(const Vector6& w, Vector2& p, Eigen::Matrix<double, 2, 6>& J,
                      double minNormal) {
  const double fz = w[2];
  if (!(fz > minNormal)) return false;
  p << -w[4] / fz, w[3] / fz;
  J.setZero();
  J(0, 4) = -1.0 / fz;
  J(0, 2) = w[4] / (fz * fz);
  J(1, 3) = 1.0 / fz;
  J(1, 2) = -w[3] / (fz * fz);
  return true;
}

}  // namespace mcop
