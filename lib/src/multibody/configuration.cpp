#include "mcop/multibody/configuration.hpp"

#include <algorithm>
#include <cmath>

#include "mcop/error.hpp"
#include "mcop/lie/se2.hpp"
#include "mcop/lie/se3.hpp"
#include "mcop/lie/so2.hpp"
#include "mcop/lie/vector_space.hpp"

namespace mcop {

namespace {

// Our planar root lives in the x–z plane with θ about +y. In (x, z) coordinates a rotation by θ
// about +y is the 2D rotation by −θ, so the joint is SE(2) through the sign map
//   q2 = (x, z, cos θ, −sin θ), v2 = (vx, vz, −ω); Jacobians J = D J2 D with D = diag(1, 1, −1).
Vector4 planarToSE2(const Eigen::Ref<const Vector4>& q) { return Vector4(q[0], q[1], q[2], -q[3]); }
Vector3 planarTangentToSE2(const Eigen::Ref<const Vector3>& v) { return Vector3(v[0], v[1], -v[2]); }
void flipJacobian(Eigen::Ref<MatrixX> J) {
  J.row(2) *= -1.0;
  J.col(2) *= -1.0;
}

enum class Op { DqI, DvI, Dq0D, Dq1D };

void planarJacobian(Op op, RefConstVector a, RefConstVector b, Eigen::Ref<MatrixX> J) {
  const Vector4 qa = planarToSE2(a.head<4>());
  switch (op) {
    case Op::DqI: lie::SE2::dIntegrate_dq(qa, planarTangentToSE2(b.head<3>()), J); break;
    case Op::DvI: lie::SE2::dIntegrate_dv(qa, planarTangentToSE2(b.head<3>()), J); break;
    case Op::Dq0D: lie::SE2::dDifference_dq0(qa, planarToSE2(b.head<4>()), J); break;
    case Op::Dq1D: lie::SE2::dDifference_dq1(qa, planarToSE2(b.head<4>()), J); break;
  }
  flipJacobian(J);
}

}  // namespace

VectorX neutral(const Model& model) {
  VectorX q = VectorX::Zero(model.nq);
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    switch (jm.type) {
      case JointType::RevoluteUnbounded: q[jm.idx_q] = 1.0; break;
      case JointType::Planar: q[jm.idx_q + 2] = 1.0; break;
      case JointType::FreeFlyer: q[jm.idx_q + 6] = 1.0; break;
      default: break;
    }
  }
  return q;
}

void integrate(const Model& model, RefConstVector q, RefConstVector v, RefVector out) {
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    const auto qi = q.segment(jm.idx_q, jm.nq);
    const auto vi = v.segment(jm.idx_v, jm.nv);
    auto oi = out.segment(jm.idx_q, jm.nq);
    switch (jm.type) {
      case JointType::Revolute:
      case JointType::Prismatic: oi[0] = qi[0] + vi[0]; break;
      case JointType::RevoluteUnbounded: lie::SO2::integrate(qi, vi, oi); break;
      case JointType::Planar: {
        Vector4 o2;
        lie::SE2::integrate(planarToSE2(qi.head<4>()), planarTangentToSE2(vi.head<3>()), o2);
        oi << o2[0], o2[1], o2[2], -o2[3];
        break;
      }
      case JointType::FreeFlyer: lie::SE3Group::integrate(qi, vi, oi); break;
    }
  }
}

VectorX integrate(const Model& model, RefConstVector q, RefConstVector v) {
  VectorX out(model.nq);
  integrate(model, q, v, out);
  return out;
}

void difference(const Model& model, RefConstVector q0, RefConstVector q1, RefVector out) {
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    const auto a = q0.segment(jm.idx_q, jm.nq);
    const auto b = q1.segment(jm.idx_q, jm.nq);
    auto oi = out.segment(jm.idx_v, jm.nv);
    switch (jm.type) {
      case JointType::Revolute:
      case JointType::Prismatic: oi[0] = b[0] - a[0]; break;
      case JointType::RevoluteUnbounded: lie::SO2::difference(a, b, oi); break;
      case JointType::Planar: {
        Vector3 d2;
        lie::SE2::difference(planarToSE2(a.head<4>()), planarToSE2(b.head<4>()), d2);
        oi << d2[0], d2[1], -d2[2];
        break;
      }
      case JointType::FreeFlyer: lie::SE3Group::difference(a, b, oi); break;
    }
  }
}

VectorX difference(const Model& model, RefConstVector q0, RefConstVector q1) {
  VectorX out(model.nv);
  difference(model, q0, q1, out);
  return out;
}

int liePrefix(const Model& model) {
  int k = 0;
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    if (jm.type == JointType::Planar || jm.type == JointType::FreeFlyer)
      k = std::max(k, jm.idx_v + jm.nv);
  }
  return k;
}

void dIntegrate(const Model& model, RefConstVector q, RefConstVector v, RefMatrix J, Argument arg) {
  J.setZero();
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    const auto qi = q.segment(jm.idx_q, jm.nq);
    const auto vi = v.segment(jm.idx_v, jm.nv);
    auto Ji = J.block(jm.idx_v, jm.idx_v, jm.nv, jm.nv);
    const bool first = arg == Argument::First;
    switch (jm.type) {
      case JointType::Revolute:
      case JointType::Prismatic:
      case JointType::RevoluteUnbounded: Ji(0, 0) = 1.0; break;
      case JointType::Planar: planarJacobian(first ? Op::DqI : Op::DvI, qi, vi, Ji); break;
      case JointType::FreeFlyer:
        if (first) lie::SE3Group::dIntegrate_dq(qi, vi, Ji);
        else lie::SE3Group::dIntegrate_dv(qi, vi, Ji);
        break;
    }
  }
}

void dDifference(const Model& model, RefConstVector q0, RefConstVector q1, RefMatrix J,
                 Argument arg) {
  J.setZero();
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    const auto a = q0.segment(jm.idx_q, jm.nq);
    const auto b = q1.segment(jm.idx_q, jm.nq);
    auto Ji = J.block(jm.idx_v, jm.idx_v, jm.nv, jm.nv);
    const bool first = arg == Argument::First;
    switch (jm.type) {
      case JointType::Revolute:
      case JointType::Prismatic:
      case JointType::RevoluteUnbounded: Ji(0, 0) = first ? -1.0 : 1.0; break;
      case JointType::Planar: planarJacobian(first ? Op::Dq0D : Op::Dq1D, a, b, Ji); break;
      case JointType::FreeFlyer:
        if (first) lie::SE3Group::dDifference_dq0(a, b, Ji);
        else lie::SE3Group::dDifference_dq1(a, b, Ji);
        break;
    }
  }
}

VectorX interpolate(const Model& model, RefConstVector q0, RefConstVector q1, double t) {
  const VectorX d = difference(model, q0, q1);
  return integrate(model, q0, t * d);
}

void normalize(const Model& model, RefVector q) {
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    switch (jm.type) {
      case JointType::RevoluteUnbounded: q.segment<2>(jm.idx_q).normalize(); break;
      case JointType::Planar: q.segment<2>(jm.idx_q + 2).normalize(); break;
      case JointType::FreeFlyer: q.segment<4>(jm.idx_q + 3).normalize(); break;
      default: break;
    }
  }
}

bool isNormalized(const Model& model, RefConstVector q, double tol) {
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    double n = 1.0;
    switch (jm.type) {
      case JointType::RevoluteUnbounded: n = q.segment<2>(jm.idx_q).norm(); break;
      case JointType::Planar: n = q.segment<2>(jm.idx_q + 2).norm(); break;
      case JointType::FreeFlyer: n = q.segment<4>(jm.idx_q + 3).norm(); break;
      default: break;
    }
    if (std::abs(n - 1.0) > tol) return false;
  }
  return true;
}

VectorX randomConfiguration(const Model& model, std::mt19937& rng) {
  VectorX q = neutral(model);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    auto qi = q.segment(jm.idx_q, jm.nq);
    switch (jm.type) {
      case JointType::Revolute:
      case JointType::Prismatic: {
        const double lo = model.lowerPositionLimit[jm.idx_q];
        const double hi = model.upperPositionLimit[jm.idx_q];
        const double scale = jm.type == JointType::Revolute ? M_PI : 1.0;
        if (std::isfinite(lo) && std::isfinite(hi))
          qi[0] = lo + 0.5 * (unit(rng) + 1.0) * (hi - lo);
        else
          qi[0] = scale * unit(rng);
        break;
      }
      case JointType::RevoluteUnbounded: lie::SO2::random(rng, qi); break;
      case JointType::Planar: {
        const double th = M_PI * unit(rng);
        qi << unit(rng), unit(rng), std::cos(th), std::sin(th);
        break;
      }
      case JointType::FreeFlyer: lie::SE3Group::random(rng, qi); break;
    }
  }
  return q;
}

void checkConfiguration(const Model& model, VectorX& q, double tol) {
  if (q.size() != model.nq)
    throw Error("q has " + std::to_string(q.size()) + " values, the model needs nq = " +
                std::to_string(model.nq));
  for (Eigen::Index k = 0; k < q.size(); ++k)
    if (!std::isfinite(q[k])) throw Error("q[" + std::to_string(k) + "] is not finite");
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    int off = -1, len = 0;
    const char* what = "";
    switch (jm.type) {
      case JointType::RevoluteUnbounded: off = jm.idx_q; len = 2; what = "(cos, sin) pair"; break;
      case JointType::Planar: off = jm.idx_q + 2; len = 2; what = "(cos, sin) pair"; break;
      case JointType::FreeFlyer: off = jm.idx_q + 3; len = 4; what = "quaternion"; break;
      default: break;
    }
    if (off < 0) continue;
    auto s = q.segment(off, len);
    const double n = s.norm();
    if (std::abs(n - 1.0) > tol)
      throw Error("joint '" + model.names[i] + "': the " + what + " has norm " +
                  std::to_string(n) + ", not within " + std::to_string(tol) + " of 1");
    s /= n;
  }
}

void checkTangent(const Model& model, const VectorX& v, const std::string& what) {
  if (v.size() != model.nv)
    throw Error(what + " has " + std::to_string(v.size()) + " values, the model needs nv = " +
                std::to_string(model.nv));
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) throw Error(what + "[" + std::to_string(k) + "] is not finite");
}

}  // namespace mcop
