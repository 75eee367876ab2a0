#pragma once
/// \file friction.hpp
/// Contact-force feasibility as residuals r(λ) ≤ 0 with their Jacobians ∂r/∂λ, for costs and
/// constraints later: linearised friction cones (unilateral normal force included) and the
/// centre-of-pressure region of a flat foot.
#include "mcop/fwd.hpp"

namespace mcop {

/// Linearised Coulomb cone for a 3D point force f (world axes, LOCAL_WORLD_ALIGNED contact),
/// around the normal n = R e_z. The pyramid has nf facets; `inner` (default) inscribes it in the
/// true cone (μ_eff = μ cos(π/nf)) so that every feasible force is truly feasible. Rows:
///   i < nf:  (cos θ_i t₁ + sin θ_i t₂)·f − μ_eff n·f ≤ 0,   θ_i = 2π i / nf
///   nf:      −n·f ≤ 0 (unilateral), with t₁ = R e_x, t₂ = R e_y.
struct FrictionCone {
  FrictionCone(double mu, int nf = 4, const Matrix3& R = Matrix3::Identity(), bool inner = true);
  int nr() const { return static_cast<int>(A.rows()); }
  /// r = A f (nr).
  void calc(const Vector3& f, Eigen::Ref<VectorX> r) const { r.noalias() = A * f; }
  double mu, muEffective;
  int nf;
  Eigen::Matrix<double, Eigen::Dynamic, 3> A;  ///< ∂r/∂f, nr × 3
};

/// Friction "cone" of a planar contact force (fx, fz) with the ground normal +z:
///   fx − μ fz ≤ 0,  −fx − μ fz ≤ 0,  −fz ≤ 0.
struct FrictionCone2D {
  explicit FrictionCone2D(double mu);
  int nr() const { return 3; }
  void calc(const Vector2& f, Eigen::Ref<VectorX> r) const { r.noalias() = A * f; }
  double mu;
  Eigen::Matrix<double, 3, 2> A;  ///< ∂r/∂f
};

/// Centre-of-pressure region of a rectangular flat foot (half lengths lx, ly about the contact
/// frame's origin), for a 6D wrench w = [f; τ] in the LOCAL contact frame. The CoP is
/// p = (−τ_y / f_z, τ_x / f_z); staying inside the rectangle with f_z ≥ 0 is linear in w:
///   τ_x − ly f_z ≤ 0, −τ_x − ly f_z ≤ 0, −τ_y − lx f_z ≤ 0, τ_y − lx f_z ≤ 0.
struct CenterOfPressureRegion {
  CenterOfPressureRegion(double lx, double ly);
  int nr() const { return 4; }
  void calc(const Vector6& w, Eigen::Ref<VectorX> r) const { r.noalias() = A * w; }
  double lx, ly;
  Eigen::Matrix<double, 4, 6> A;  ///< ∂r/∂w
};

/// The contact wrench cone of a rectangular flat foot (half lengths X = lx, Y = ly about the
/// contact frame's origin; Caron, Pham & Nakamura, "Stability of surface contacts for humanoid
/// robots", ICRA 2015), for w = [f; τ] in the LOCAL contact frame, all rows ≤ 0:
///   friction    FrictionCone(mu, nf) on f (nf rows and the unilateral −f_z ≤ 0);
///   CoP         the four CenterOfPressureRegion rows (|τ_x| ≤ Y f_z, |τ_y| ≤ X f_z);
///   yaw torque  τ_min ≤ τ_z ≤ τ_max, the torsional friction of the sole, with
///               τ_max = μ(X+Y) f_z − |Y f_x + μ τ_x| − |X f_y + μ τ_y| and
///               τ_min = −μ(X+Y) f_z + |Y f_x − μ τ_x| + |X f_y − μ τ_y|, i.e. for s₁, s₂ = ±1
///                 τ_z + s₁(Y f_x + μ τ_x) + s₂(X f_y + μ τ_y) − μ(X+Y) f_z ≤ 0   (4 rows)
///                −τ_z + s₁(Y f_x − μ τ_x) + s₂(X f_y − μ τ_y) − μ(X+Y) f_z ≤ 0   (4 rows).
/// Every wrench of four corner forces inside their Coulomb pyramids |f_x|, |f_y| ≤ μ f_z is in it.
struct WrenchCone {
  WrenchCone(double mu, double lx, double ly, int nf = 4, bool inner = true);
  int nr() const { return static_cast<int>(A.rows()); }
  void calc(const Vector6& w, Eigen::Ref<VectorX> r) const { r.noalias() = A * w; }
  /// first rows of each block: friction 0, CoP nf + 1, yaw nf + 5 (8 rows)
  int copRow() const { return nf + 1; }
  int yawRow() const { return nf + 5; }
  double mu, lx, ly;
  int nf;
  Eigen::Matrix<double, Eigen::Dynamic, 6> A;  ///< ∂r/∂w, (nf + 13) × 6
};

/// Centre of pressure (x, y) in the contact frame of a wrench with f_z > 0, and its Jacobian
/// ∂p/∂w (2 × 6). Returns false (and leaves p, J untouched) when f_z ≤ `minNormal`.
bool centerOfPressure(const Vector6& w, Vector2& p, Eigen::Matrix<double, 2, 6>& J,
                      double minNormal = 1e-9);

}  // namespace mcop
