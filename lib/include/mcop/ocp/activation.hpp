#pragma once
/// \file activation.hpp
/// Activations a(r) turning a residual into a scalar cost: value, gradient Ar = ∂a/∂r and
/// (Gauss–Newton) Hessian ∂²a/∂r², which is diagonal for every activation here (each acts on
/// the residual's entries one by one) and is stored as its diagonal Arr.
#include <memory>

#include "mcop/fwd.hpp"

namespace mcop::ocp {

struct ActivationData {
  explicit ActivationData(int nr) : Ar(VectorX::Zero(nr)), Arr(VectorX::Zero(nr)) {}
  double a = 0.0;
  VectorX Ar;   ///< nr
  VectorX Arr;  ///< nr: the diagonal of ∂²a/∂r²
};

class Activation {
 public:
  explicit Activation(int nr) : nr_(nr) {}
  virtual ~Activation() = default;
  int nr() const { return nr_; }
  virtual void calc(ActivationData& d, RefConstVector r) const = 0;
  virtual void calcDiff(ActivationData& d, RefConstVector r) const = 0;
  std::shared_ptr<ActivationData> createData() const { return std::make_shared<ActivationData>(nr_); }

 private:
  int nr_;
};

/// a = ½ ‖r‖² (as Crocoddyl, so costs compare).
class ActivationQuad : public Activation {
 public:
  using Activation::Activation;
  void calc(ActivationData& d, RefConstVector r) const override;
  void calcDiff(ActivationData& d, RefConstVector r) const override;
};

/// a = ½ Σ w_i r_i².
class ActivationWeightedQuad : public Activation {
 public:
  explicit ActivationWeightedQuad(const VectorX& weights);
  void calc(ActivationData& d, RefConstVector r) const override;
  void calcDiff(ActivationData& d, RefConstVector r) const override;
  const VectorX& weights() const { return w_; }

 private:
  VectorX w_;
};

}  // namespace mcop::ocp
