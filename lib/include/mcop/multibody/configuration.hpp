#pragma once
/// \file configuration.hpp
/// The configuration space of a Model as a product of Lie groups (one per joint): revolute and
/// prismatic joints R, continuous joints SO(2), the planar root SE(2) in the x–z plane, the free
/// root SE(3). Tangent vectors have size nv; Jacobians are nv × nv.
#include <random>

#include "mcop/multibody/model.hpp"

namespace mcop {

/// Which argument a Jacobian is taken with respect to.
enum class Argument { First, Second };

/// Neutral configuration (zeros, identity quaternion, (1, 0) for continuous joints).
VectorX neutral(const Model& model);
/// q ⊕ v: the configuration reached from q by the tangent v (exponential map per joint).
void integrate(const Model& model, RefConstVector q, RefConstVector v, RefVector out);
VectorX integrate(const Model& model, RefConstVector q, RefConstVector v);
/// q1 ⊖ q0: the tangent v with q0 ⊕ v = q1 (logarithm per joint).
void difference(const Model& model, RefConstVector q0, RefConstVector q1, RefVector out);
VectorX difference(const Model& model, RefConstVector q0, RefConstVector q1);
/// ∂(q ⊕ v)/∂q (Argument::First) or ∂(q ⊕ v)/∂v (Argument::Second), nv × nv.
void dIntegrate(const Model& model, RefConstVector q, RefConstVector v, RefMatrix J,
                Argument arg);
/// The smallest k such that dIntegrate and dDifference are blockdiag(D, I) with D k × k: every
/// joint whose Jacobian block is not the identity (planar and free joints; revolute, continuous
/// and prismatic ones have 1) has its dofs in [0, k). 6 for a free root, 3 planar, 0 fixed.
int liePrefix(const Model& model);
/// ∂(q1 ⊖ q0)/∂q0 (Argument::First) or ∂(q1 ⊖ q0)/∂q1 (Argument::Second), nv × nv.
void dDifference(const Model& model, RefConstVector q0, RefConstVector q1, RefMatrix J,
                 Argument arg);
/// q0 ⊕ t (q1 ⊖ q0).
VectorX interpolate(const Model& model, RefConstVector q0, RefConstVector q1, double t);
/// Normalise quaternions and (cos, sin) pairs in place.
void normalize(const Model& model, RefVector q);
bool isNormalized(const Model& model, RefConstVector q, double tol = 1e-10);
/// Random configuration: uniform within finite position limits, otherwise [−π, π] for angles,
/// [−1, 1] for translations, uniform rotations for SO(2)/SO(3).
VectorX randomConfiguration(const Model& model, std::mt19937& rng);

/// Check a user-given configuration: size nq, finite values, each quaternion / (cos, sin) pair
/// within `tol` of unit norm (then normalised in place). Throws mcop::Error naming the joint.
void checkConfiguration(const Model& model, VectorX& q, double tol = 1e-6);
/// Check a tangent-sized vector (v, a, τ): size nv and finite values. `what` names it.
void checkTangent(const Model& model, const VectorX& v, const std::string& what);

}  // namespace mcop
