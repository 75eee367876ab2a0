#pragma once
// Shared set-up of the Box2D tests: the planar models, our reference integrator (RK4 on ABA at a
// small step, torques held over each interval) and small helpers.
#include <memory>
#include <string>

#include "mcop/algorithms/aba.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/box2d/mirror.hpp"
#include "mcop/multibody/configuration.hpp"
#include "mcop/multibody/data.hpp"
#include "mcop/multibody/urdf.hpp"
#include "test_support.hpp"

namespace mcop::test {

inline std::shared_ptr<const Model> planarModel(const std::string& file, RootJoint root) {
  UrdfOptions o;
  o.root = root;
  return std::make_shared<Model>(buildModelFromUrdf(assetPath(file).string(), o));
}

/// ẋ of our free dynamics: (q̇ as a tangent vector, v̇ = ABA(q, v, τ)).
inline VectorX flow(const Model& m, Data& d, const VectorX& x, const VectorX& tau) {
  VectorX f(2 * m.nv);
  f.head(m.nv) = x.tail(m.nv);
  f.tail(m.nv) = aba(m, d, x.head(m.nq), x.tail(m.nv), tau);
  return f;
}
/// x ⊕ h·dx on the state manifold.
inline VectorX advance(const Model& m, const VectorX& x, const VectorX& dx, double h) {
  VectorX y(x.size());
  y.head(m.nq) = integrate(m, x.head(m.nq), h * dx.head(m.nv));
  y.tail(m.nv) = x.tail(m.nv) + h * dx.tail(m.nv);
  return y;
}
/// One classical RK4 step of length h with τ held (the stages as tangent vectors at x).
inline VectorX rk4(const Model& m, Data& d, const VectorX& x, const VectorX& tau, double h) {
  const VectorX k1 = flow(m, d, x, tau);
  const VectorX k2 = flow(m, d, advance(m, x, k1, h / 2), tau);
  const VectorX k3 = flow(m, d, advance(m, x, k2, h / 2), tau);
  const VectorX k4 = flow(m, d, advance(m, x, k3, h), tau);
  return advance(m, x, (k1 + 2 * k2 + 2 * k3 + k4) / 6.0, h);
}

/// The joint angle / translation coordinates of q (q itself for models without continuous
/// joints or a planar root).
inline double maxAbsDiff(const VectorX& a, const VectorX& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace mcop::test
