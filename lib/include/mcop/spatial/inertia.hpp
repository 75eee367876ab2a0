#pragma once
/// \file inertia.hpp
/// Spatial inertia of a rigid body, expressed in the body's frame.
#include "mcop/spatial/se3.hpp"

namespace mcop {

/// Spatial inertia: mass m, centre of mass c (in the body frame) and rotational inertia Ic about
/// the centre of mass (axes of the body frame). As a 6×6 matrix on motions [v; ω]:
///   [[ m I,      −m [c]×          ],
///    [ m [c]×,   Ic − m [c]× [c]× ]].
struct Inertia {
  double mass = 0.0;
  Vector3 lever = Vector3::Zero();
  Matrix3 inertia = Matrix3::Zero();  ///< about the centre of mass

  Inertia() = default;
  Inertia(double m, const Vector3& c, const Matrix3& Ic) : mass(m), lever(c), inertia(Ic) {}
  static Inertia Zero() { return Inertia(); }

  /// Rotational inertia about the frame origin: Ic − m [c]×².
  Matrix3 inertiaAtOrigin() const {
    const Matrix3 cx = skew(lever);
    return inertia - mass * cx * cx;
  }
  Matrix6 matrix() const {
    Matrix6 I;
    toMatrix(I);
    return I;
  }
  /// matrix() written into I (no temporary 6 × 6), with −m [c]×² = m (|c|² I − c cᵀ).
  void toMatrix(Matrix6& I) const {
    const Matrix3 mcx = mass * skew(lever);
    I.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
    I.topRightCorner<3, 3>() = -mcx;
    I.bottomLeftCorner<3, 3>() = mcx;
    const Vector3 mc = mass * lever;
    I.bottomRightCorner<3, 3>() = inertia - mc * lever.transpose();
    I.bottomRightCorner<3, 3>().diagonal().array() += mc.dot(lever);
  }
  /// Momentum h = I m: f = m (v − c × ω), n = c × f + Ic ω.
  Vector6 apply(const Vector6& m) const {
    Vector6 h;
    h.head<3>() = mass * (m.head<3>() - lever.cross(m.tail<3>()));
    h.tail<3>() = lever.cross(h.head<3>()) + inertia * m.tail<3>();
    return h;
  }
  /// The inertia moved to frame a, given aMb (this inertia is expressed in b).
  Inertia transformed(const SE3& aMb) const {
    return Inertia(mass, aMb.act(lever), aMb.R * inertia * aMb.R.transpose());
  }
  /// Sum of two inertias expressed in the same frame.
  Inertia operator+(const Inertia& o) const {
    const double m = mass + o.mass;
    if (m <= 0.0) return Inertia();
    const Vector3 c = (mass * lever + o.mass * o.lever) / m;
    const Vector3 d1 = lever - c, d2 = o.lever - c;
    const Matrix3 s1 = skew(d1), s2 = skew(d2);
    return Inertia(m, c, inertia - mass * s1 * s1 + o.inertia - o.mass * s2 * s2);
  }
  /// Kinetic energy ½ mᵀ I m.
  double kineticEnergy(const Vector6& m) const { return 0.5 * m.dot(apply(m)); }
};

/// Transform a 6×6 spatial inertia matrix expressed in b to a: Ad(aMb)⁻ᵀ I Ad(aMb)⁻¹.
inline Matrix6 transformInertiaMatrix(const SE3& aMb, const Matrix6& I_b) {
  const Matrix6 X = aMb.toActionMatrixInverse();
  return X.transpose() * I_b * X;
}

}  // namespace mcop
