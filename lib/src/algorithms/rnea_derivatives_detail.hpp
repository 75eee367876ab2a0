#pragma once
// Internal entry point of the RNEA derivatives, shared with the ABA derivatives.
#include "mcop/algorithms/rnea_derivatives.hpp"

namespace mcop::detail {
/// The stages of the RNEA derivatives (rnea_derivatives.cpp), which the ABA derivatives run in
/// another order: kinematics and subtree sums with v̇ = 0 (a = nullptr), M and h from them, then
/// v̇, then addAcceleration and the columns.
void rneaDerivativesKinematics(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                               const double* a, const ForceVector* fext, bool withGravity);
void rneaDerivativesAddAcceleration(const Model& model, Data& data, RefConstVector a);
void rneaDerivativesTau(const Model& model, Data& data, VectorX& tau);
/// M(r, c) = J_r · α_c (α = data.tmp_alpha = oYcrb J) for every ancestor-or-self pair, both
/// triangles; shared with the CRBA.
void massMatrixFromColumns(const Model& model, Data& data);
void rneaDerivativesColumns(const Model& model, Data& data);
/// computeRNEADerivatives with optional external forces (nullptr: none) and, with computeM
/// false, without filling data.M (the caller already has it).
void rneaDerivatives(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                     RefConstVector a, const ForceVector* fext, bool withGravity, bool computeM);
}  // namespace mcop::detail
