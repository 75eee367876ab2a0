#include "mcop/algorithms/aba_derivatives.hpp"

#include "mcop/algorithms/cholesky.hpp"
#include "mcop/algorithms/rnea_derivatives.hpp"
#include "rnea_derivatives_detail.hpp"

namespace mcop {

// Carpentier & Mansard (RSS 2018), eq. (7): differentiating M(q) v̇ + h(q, v) = τ at the ABA
// solution gives ∂v̇/∂q = −M⁻¹ ∂τ/∂q|_(q,v,v̇), ∂v̇/∂v = −M⁻¹ ∂τ/∂v|_(q,v,v̇), ∂v̇/∂τ = M⁻¹.
// M⁻¹ comes from the sparse LᵀDL factorisation of M (cholesky.hpp, inverseM); the two products
// with it are dense (faster here than nv-column triangular sweeps).
void computeABADerivatives(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                           RefConstVector tau) {
  // One kinematic pass serves everything: with v̇ = 0 the RNEA-derivative sums give h(q, v)
  // (τ at v̇ = 0) and M (from the subtree inertias); v̇ = M⁻¹ (τ − h) through the sparse
  // factorisation, which M⁻¹ below reuses; then the v̇-dependent parts of the sums are added and
  // ∂τ/∂q, ∂τ/∂v taken at (q, v, v̇).
  detail::rneaDerivativesKinematics(model, data, q, v, nullptr, nullptr, true);
  detail::rneaDerivativesTau(model, data, data.nle);
  detail::massMatrixFromColumns(model, data);
  factorizeM(model, data);
  data.ddq = tau - data.nle;
  solveM(model, data, data.ddq);
  detail::rneaDerivativesAddAcceleration(model, data, data.ddq);
  detail::rneaDerivativesColumns(model, data);
  inverseM(model, data, data.Minv);
  data.ddq_dtau = data.Minv;
  data.ddq_dq.noalias() = -data.Minv * data.dtau_dq;
  data.ddq_dv.noalias() = -data.Minv * data.dtau_dv;
}

}  // namespace mcop
