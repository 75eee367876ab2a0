#include "mcop/ocp/activation.hpp"

#include "mcop/error.hpp"

namespace mcop::ocp {

void ActivationQuad::calc(ActivationData& d, RefConstVector r) const { d.a = 0.5 * r.squaredNorm(); }

void ActivationQuad::calcDiff(ActivationData& d, RefConstVector r) const {
  d.Ar = r;
  d.Arr.setOnes();
}

ActivationWeightedQuad::ActivationWeightedQuad(const VectorX& weights)
    : Activation(static_cast<int>(weights.size())), w_(weights) {
  if (!w_.allFinite() || (w_.array() < 0.0).any())
    throw Error("weighted quadratic activation: weights must be finite and non-negative");
}

void ActivationWeightedQuad::calc(ActivationData& d, RefConstVector r) const {
  d.a = 0.5 * (w_.array() * r.array().square()).sum();
}

void ActivationWeightedQuad::calcDiff(ActivationData& d, RefConstVector r) const {
  d.Ar = w_.cwiseProduct(r);
  d.Arr = w_;
}

}  // namespace mcop::ocp
