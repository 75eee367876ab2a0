#pragma once
/// \file contact_dynamics.hpp
/// Forward dynamics under rigid contacts (Gauss's principle / KKT) and impulse dynamics, with
/// their analytical derivatives.
#include "mcop/contact/contact_model.hpp"

namespace mcop {

/// Solve the KKT system of Gauss's least-constraint principle
///   [ M   Jᵀ ] [  v̇ ]   [ τ − h ]
///   [ J   0  ] [ −λ ] = [ −γ    ]
/// by the Cholesky-like factorisation of M (sparse LᵀDL) and the Cholesky of the Delassus matrix
/// S = J M⁻¹ Jᵀ (+ damping I):  λ = −S⁻¹ (γ + J M⁻¹ (τ − h)),  v̇ = M⁻¹ (τ − h + Jᵀ λ).
/// Results in cdata.ddq (nv) and cdata.lambda (nc). Returns RankDeficient when S is not positive
/// definite beyond `damping`; then λ = 0 and v̇ is the unconstrained acceleration (finite values,
/// never NaN). Fills data.M, data.nle.
ContactStatus contactDynamics(const Model& model, Data& data,
                              const std::vector<RigidContact>& contacts, ContactData& cdata,
                              RefConstVector q, RefConstVector v, RefConstVector tau,
                              double damping = 0.0);

/// ∂v̇/∂(q, v, τ) and ∂λ/∂(q, v, τ) at the point of the last contactDynamics call (asserted by
/// the caller: same q, v, τ). Differentiating the KKT system:
///   [∂v̇; −∂λ] = −K⁻¹ [∂τ_c ; ∂r],  τ_c = RNEA(q, v, v̇) − Jᵀλ,  r = J v̇ + γ,
/// so ∂λ = S⁻¹ (J M⁻¹ ∂τ_c − ∂r) and ∂v̇ = −M⁻¹ ∂τ_c + M⁻¹ Jᵀ ∂λ.
void contactDynamicsDerivatives(const Model& model, Data& data,
                                const std::vector<RigidContact>& contacts, ContactData& cdata,
                                RefConstVector q, RefConstVector v, RefConstVector tau);

/// Impulse at a contact event: M (v⁺ − v⁻) = Jᵀ Λ and J v⁺ = −e J v⁻ (e = restitution, 0 is a
/// plastic impact). Λ = −(1 + e) S⁻¹ J v⁻, v⁺ = v⁻ + M⁻¹ Jᵀ Λ, in cdata.vplus and cdata.impulse
/// (impulses in each contact's frame, N·s).
ContactStatus impulseDynamics(const Model& model, Data& data,
                              const std::vector<RigidContact>& contacts, ContactData& cdata,
                              RefConstVector q, RefConstVector vminus, double restitution = 0.0,
                              double damping = 0.0);

/// ∂v⁺/∂(q, v⁻) and ∂Λ/∂(q, v⁻) at the point of the last impulseDynamics call.
void impulseDynamicsDerivatives(const Model& model, Data& data,
                                const std::vector<RigidContact>& contacts, ContactData& cdata,
                                RefConstVector q, RefConstVector vminus, double restitution = 0.0);

/// Forward dynamics under given contact forces λ (the single formulation, where λ is a decision
/// variable and nothing holds the contacts): v̇ = M⁻¹ (τ + J_cᵀ λ − h) in cdata.ddq, with λ copied
/// into cdata.lambda and J_c into cdata.Jc, cdata.MinvJt = M⁻¹ J_cᵀ. The contacts' gains are not
/// used. Fills data.M (factorised) and data.nle.
void forcedDynamics(const Model& model, Data& data, const std::vector<RigidContact>& contacts,
                    ContactData& cdata, RefConstVector q, RefConstVector v, RefConstVector tau,
                    RefConstVector lambda);

/// ∂v̇/∂q and ∂v̇/∂v at fixed τ and λ (cdata.ddq_dq, ddq_dv), ∂v̇/∂τ = M⁻¹ (cdata.ddq_dtau) and
/// ∂v̇/∂λ = M⁻¹ J_cᵀ (cdata.MinvJt), at the point of the last forcedDynamics call:
///   ∂v̇/∂(q, v) = −M⁻¹ ∂τ_c/∂(q, v),  τ_c = RNEA(q, v, v̇) − J_cᵀ λ (world-axes point forces).
/// cdata.dlambda_* are set to zero (λ does not depend on x).
void forcedDynamicsDerivatives(const Model& model, Data& data,
                               const std::vector<RigidContact>& contacts, ContactData& cdata,
                               RefConstVector q, RefConstVector v);

}  // namespace mcop
