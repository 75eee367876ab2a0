#pragma once
/// \file centroidal.hpp
/// Centroidal momentum h_G = [m ċ; L_G]: the robot's linear momentum and its angular momentum
/// about the centre of mass G, both in world axes (Pinocchio's `hg`), the centroidal momentum
/// matrix A_G with h_G = A_G(q) v (Orin & Goswami), and ∂h_G/∂q in the tangent space.
///
/// The terms live in a workspace of their own (CentroidalTerms), so that a cost can compute them
/// from a multibody Data it only reads (oMi, the body velocities v and the world Jacobian J).
#include "mcop/multibody/data.hpp"

namespace mcop {

struct CentroidalTerms {
  explicit CentroidalTerms(const Model& model);
  Data::Vec<Matrix6> Ycrb;  ///< njoints: composite inertia of the subtree of joint i (world, at O)
  Data::Vec<Vector6> H;     ///< njoints: momentum of the subtree of joint i (world, at O)
  double mass = 0.0;        ///< of the moving bodies
  Vector3 com = Vector3::Zero();  ///< G, world
  Vector6 hO = Vector6::Zero();   ///< total momentum about the world origin [p; L_O]
  Vector6 hg = Vector6::Zero();   ///< [p; L_G], L_G = L_O − G × p
  Matrix6X Ag;              ///< 6 × nv: ∂h_G/∂v (h_G = Ag v)
  Matrix6X dhg_dq;          ///< 6 × nv: ∂h_G/∂q (q ⊕ δq, δq in the tangent space)
};

/// h_G from data.oMi and the body velocities data.v (forwardKinematics(q, v), ABA or RNEA at
/// (q, v)): fills t.Ycrb, t.H,
/// t.mass, t.com, t.hO, t.hg. Allocates nothing.
void centroidalMomentum(const Model& model, const Data& data, CentroidalTerms& t);

/// centroidalMomentum, then t.Ag and t.dhg_dq from data.J (world joint Jacobian, up to date).
/// Perturbing dof k (joint j, parent λ) moves the subtree of j rigidly by the world twist J_k, so
///   ∂h_O/∂q_k = J_k ×* H_j − Ycrb_j (J_k × ov_λ),   ∂h_O/∂v_k = Ycrb_j J_k,
/// and h_G = [p; L_O − G × p] with ∂G/∂q = ∂p/∂v / m gives ∂L_G = ∂L_O − G × ∂p + p × ∂G.
void centroidalMomentumDerivatives(const Model& model, const Data& data, CentroidalTerms& t);

/// From (q, v): forwardKinematics, then centroidalMomentum; returns t.hg.
const Vector6& computeCentroidalMomentum(const Model& model, Data& data, CentroidalTerms& t,
                                         RefConstVector q, RefConstVector v);
/// From (q, v): forwardKinematics and the world Jacobian, then centroidalMomentumDerivatives.
void computeCentroidalMomentumDerivatives(const Model& model, Data& data, CentroidalTerms& t,
                                          RefConstVector q, RefConstVector v);

}  // namespace mcop
