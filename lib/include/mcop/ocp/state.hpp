#pragma once
/// \file state.hpp
/// State spaces of optimal-control problems: points x (size nx) and tangent vectors dx (size
/// ndx), with x ⊕ dx (integrate), x1 ⊖ x0 (diff) and their Jacobians. For a multibody state
/// x = [q; v], nx = nq + nv and ndx = 2 nv.
#include <memory>

#include "mcop/multibody/model.hpp"

namespace mcop::ocp {

/// Which argument a Jacobian is taken with respect to.
enum class Jac { First, Second };

class State {
 public:
  State(int nx, int ndx) : nx_(nx), ndx_(ndx) {}
  virtual ~State() = default;
  int nx() const { return nx_; }
  int ndx() const { return ndx_; }

  /// A neutral state (zero vector / neutral configuration with zero velocity).
  virtual VectorX zero() const = 0;
  /// out = x ⊕ dx.
  virtual void integrate(RefConstVector x, RefConstVector dx, RefVector out) const = 0;
  /// out = x1 ⊖ x0 (tangent at x0 with x0 ⊕ out = x1).
  virtual void diff(RefConstVector x0, RefConstVector x1, RefVector out) const = 0;
  /// ∂(x ⊕ dx)/∂x (First) or ∂(x ⊕ dx)/∂dx (Second), ndx × ndx.
  virtual void Jintegrate(RefConstVector x, RefConstVector dx, RefMatrix J, Jac which) const = 0;
  /// ∂(x1 ⊖ x0)/∂x0 (First) or ∂(x1 ⊖ x0)/∂x1 (Second), ndx × ndx.
  virtual void Jdiff(RefConstVector x0, RefConstVector x1, RefMatrix J, Jac which) const = 0;

 private:
  int nx_, ndx_;
};

/// R^n: ⊕ is +, ⊖ is −.
class StateVector : public State {
 public:
  explicit StateVector(int n) : State(n, n) {}
  VectorX zero() const override { return VectorX::Zero(nx()); }
  void integrate(RefConstVector x, RefConstVector dx, RefVector out) const override;
  void diff(RefConstVector x0, RefConstVector x1, RefVector out) const override;
  void Jintegrate(RefConstVector x, RefConstVector dx, RefMatrix J, Jac which) const override;
  void Jdiff(RefConstVector x0, RefConstVector x1, RefMatrix J, Jac which) const override;
};

/// x = [q; v] on the configuration Lie group of a Model times R^nv (mcop::integrate/difference).
class StateMultibody : public State {
 public:
  explicit StateMultibody(std::shared_ptr<const Model> model);
  const Model& model() const { return *model_; }
  std::shared_ptr<const Model> modelPtr() const { return model_; }
  int nq() const { return model_->nq; }
  int nv() const { return model_->nv; }
  VectorX zero() const override;
  void integrate(RefConstVector x, RefConstVector dx, RefVector out) const override;
  void diff(RefConstVector x0, RefConstVector x1, RefVector out) const override;
  void Jintegrate(RefConstVector x, RefConstVector dx, RefMatrix J, Jac which) const override;
  void Jdiff(RefConstVector x0, RefConstVector x1, RefMatrix J, Jac which) const override;
  /// k such that the Jacobians of integrate and difference are blockdiag(D, I) with D k × k:
  /// the dofs [0, k) hold every joint whose Lie group is not a vector space or SO(2) (k = 6 for
  /// a free root, 3 for a planar root, 0 for a fixed base), see liePrefix(const Model&).
  int liePrefix() const { return liePrefix_; }

 private:
  std::shared_ptr<const Model> model_;
  int liePrefix_ = 0;
};

}  // namespace mcop::ocp
