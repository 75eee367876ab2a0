#include "mcop/algorithms/rnea_derivatives.hpp"

#include "rnea_derivatives_detail.hpp"

namespace mcop {

// Analytical derivatives of the RNEA in world coordinates, after Carpentier & Mansard (RSS 2018,
// "Analytical derivatives of rigid body dynamics algorithms", §IV). Notation (all world frame):
// J_k the Jacobian column of dof k, ov/oa_gf body velocity and acceleration (with −g at the base),
// oI body inertia, oh = oI ov, of = oI oa_gf + ov ×* oh, and per subtree of joint i the sums
// oYcrb_i = Σ oI, oH_i = Σ oh, oF_i = Σ of, oB_i = Σ (oI [ov]× − [ov]×* oI).
//
// Perturbing dof k (joint jk, parent λ) moves the subtree of jk rigidly by the world twist J_k, so
// ∂J_i/∂q_k = J_k × J_i, ∂ov_j/∂q_k = J_k × (ov_j − ov_λ) and, with u_k = J_k × ov_λ,
//   ∂oa_j/∂q_k = J_k × (oa_j − oa_λ − ov_λ × w_j) + ov_λ × (J_k × w_j),  w_j = ov_j − ov_λ.
// Summing the force derivatives over a subtree gives, for a dof i of joint ji:
//   ji ⪰ jk:  ∂τ_i/∂q_k = α_i·c_k + β_i·u_k,   ∂τ_i/∂q̇_k = α_i·d_k − β_i·J_k
//   ji ≺ jk:  ∂τ_i/∂q_k = J_i·ψq_k,             ∂τ_i/∂q̇_k = J_i·ψv_k
// with α_i = oYcrb_ji J_i, β_i = oB_jiᵀ J_i + J_i ×* oH_ji,
//      c_k = −J_k × oa_gf_λ + u_k × ov_λ,   d_k = (ov_jk + ov_λ) × J_k,
//      ψq_k = J_k ×* oF_jk + oYcrb_jk c_k + oB_jk u_k − u_k ×* oH_jk,
//      ψv_k = oYcrb_jk d_k − oB_jk J_k + J_k ×* oH_jk.
namespace detail {

// Stage 1: forward pass (placements, J, ov, oa_gf, dJ and the body terms oh, of, oB), subtree sums
// (oYcrb, oB, oh, of) and α_k = oYcrb J_k. With a == nullptr the accelerations are v̇ = 0: oa_gf
// and of hold their bias parts, which addAcceleration completes later.
void rneaDerivativesKinematics(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                               const double* a, const ForceVector* fext, bool withGravity) {
  const int nj = model.njoints;
  data.ov[0].setZero();
  if (withGravity) data.oa_gf[0] = -model.gravity;
  else data.oa_gf[0].setZero();
  for (int i = 1; i < nj; ++i) {
    const int p = model.parents[i];
    const JointModel& jm = model.joints[i];
    data.liMi[i] = jm.placed(model.jointPlacements[i], q);
    data.oMi[i] = data.oMi[p] * data.liMi[i];
    jm.worldJacobian(data.oMi[i], data.J);
    Vector6 vJ = Vector6::Zero(), aJ = Vector6::Zero();
    for (int c = jm.idx_v; c < jm.idx_v + jm.nv; ++c) {
      vJ += data.J.col(c) * v[c];
      if (a) aJ += data.J.col(c) * a[c];
    }
    data.ov[i] = data.ov[p] + vJ;
    // oa_i = oa_λ + J_i q̈_i + (ov_i × J_i) q̇_i.
    data.oa_gf[i] = data.oa_gf[p] + aJ + crossMotion(data.ov[i], vJ);
    for (int c = 0; c < jm.nv; ++c)
      data.dJ.col(jm.idx_v + c) = crossMotion(data.ov[i], data.J.col(jm.idx_v + c));

    const Inertia oI = model.inertias[i].transformed(data.oMi[i]);
    data.oinertias[i] = oI.matrix();
    data.oh[i] = oI.apply(data.ov[i]);
    data.of[i] = oI.apply(data.oa_gf[i]) + crossForce(data.ov[i], data.oh[i]);
    // A body-fixed external force moves with the subtree like the body's own terms, so it
    // enters only through of (its derivative J_k ×* f is accounted for by the same sums).
    if (fext) data.of[i] -= actForce(data.oMi[i], (*fext)[static_cast<std::size_t>(i)]);
    // B = oI [ov]× − [ov]×* oI in closed form (3 × 3 blocks; c the world centre of mass, Io the
    // rotational inertia about the world origin, u = v + ω × c the velocity of c):
    //   B = [[0, m[u]×], [−m[u]×, m([c]×[v]× + [v]×[c]×) + Io[ω]× − [ω]×Io]].
    {
      const Vector3 vl = data.ov[i].head<3>(), w = data.ov[i].tail<3>();
      const Vector3& c = oI.lever;
      const Matrix3 U = oI.mass * skew(vl + w.cross(c));
      const Matrix3 Cx = skew(c), Vx = skew(vl), Wx = skew(w);
      const Matrix3 Io = oI.inertiaAtOrigin();
      Matrix6& B = data.oB[i];
      B.topLeftCorner<3, 3>().setZero();
      B.topRightCorner<3, 3>() = U;
      B.bottomLeftCorner<3, 3>() = -U;
      B.bottomRightCorner<3, 3>().noalias() = oI.mass * (Cx * Vx + Vx * Cx);
      B.bottomRightCorner<3, 3>().noalias() += Io * Wx;
      B.bottomRightCorner<3, 3>().noalias() -= Wx * Io;
    }
    data.oYcrb[i] = data.oinertias[i];
  }
  // Backward pass: subtree sums (oh and of become subtree momentum and force).
  for (int i = nj - 1; i > 0; --i) {
    const int p = model.parents[i];
    if (p > 0) {
      data.oYcrb[p] += data.oYcrb[i];
      data.oB[p] += data.oB[i];
      data.oh[p] += data.oh[i];
      data.of[p] += data.of[i];
    }
  }
  for (int i = 1; i < nj; ++i) {
    const JointModel& jm = model.joints[i];
    for (int k = jm.idx_v; k < jm.idx_v + jm.nv; ++k)
      data.tmp_alpha.col(k) = data.oYcrb[i] * data.J.col(k);
  }
}

// Stage 1b, after rneaDerivativesKinematics(a = nullptr): add the part of oa_gf and of that is
// linear in v̇. With acc_i = Σ_{k ⪯ i} J_k v̇_k (the world acceleration v̇ alone produces),
//   oa_gf_i += acc_i,   of_i (subtree) += Σ_{j ⪰ i} oI_j acc_j
//                                        = oYcrb_i acc_λ(i) + Σ_{k in the subtree of i} α_k v̇_k,
// a contiguous block of α by the depth-first numbering. data.oa ends as oa_gf − oa_gf_0.
void rneaDerivativesAddAcceleration(const Model& model, Data& data, RefConstVector a) {
  const int nj = model.njoints;
  data.oa[0].setZero();
  for (int i = 1; i < nj; ++i) {
    const JointModel& jm = model.joints[i];
    const int p = model.parents[i];
    const int n = model.nvSubtree[i];
    data.of[i].noalias() += data.oYcrb[i] * data.oa[p];
    data.of[i].noalias() += data.tmp_alpha.middleCols(jm.idx_v, n) * a.segment(jm.idx_v, n);
    data.oa[i] = data.oa[p];
    data.oa[i].noalias() += data.J.middleCols(jm.idx_v, jm.nv) * a.segment(jm.idx_v, jm.nv);
  }
  for (int i = 1; i < nj; ++i) {
    data.oa_gf[i] += data.oa[i];
    data.oa[i] = data.oa_gf[i] - data.oa_gf[0];
  }
}

// τ_k = J_k · of_i (of the subtree force through joint i of dof k).
void rneaDerivativesTau(const Model& model, Data& data, VectorX& tau) {
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    for (int k = jm.idx_v; k < jm.idx_v + jm.nv; ++k) tau[k] = data.J.col(k).dot(data.of[i]);
  }
}

// ∂τ/∂a = M: M(r, c) = M(c, r) = J_r · α_c for r an ancestor-or-self dof of c, as rows of each
// joint against the columns of its subtree (a contiguous range by the depth-first numbering).
// CRBA fills M the same way from its own α.
void massMatrixFromColumns(const Model& model, Data& data) {
  const Eigen::Index nv = model.nv;
  double* M = data.M.data();
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    const int end = jm.idx_v + model.nvSubtree[i];
    for (int r = jm.idx_v; r < jm.idx_v + jm.nv; ++r) {
      const Vector6 Jr = data.J.col(r);
      for (int c = r; c < end; ++c) {
        const double x = Jr.dot(data.tmp_alpha.col(c));
        M[c + r * nv] = x;
        M[r + c * nv] = x;
      }
    }
  }
}

// Stage 2: τ, ∂τ/∂q and ∂τ/∂v from the complete kinematics and subtree sums.
void rneaDerivativesColumns(const Model& model, Data& data) {
  const int nj = model.njoints;
  rneaDerivativesTau(model, data, data.tau);
  for (int i = 1; i < nj; ++i) {
    const int p = model.parents[i];
    const JointModel& jm = model.joints[i];
    for (int k = jm.idx_v; k < jm.idx_v + jm.nv; ++k) {
      const Vector6 Jk = data.J.col(k);
      data.tmp_beta.col(k) = data.oB[i].transpose() * Jk + crossForce(Jk, data.oh[i]);
      const Vector6 uk = crossMotion(Jk, data.ov[p]);
      const Vector6 ck = crossMotion(data.oa_gf[p], Jk) + crossMotion(uk, data.ov[p]);
      const Vector6 dk = crossMotion(data.ov[i] + data.ov[p], Jk);
      data.tmp_u.col(k) = uk;
      data.tmp_c.col(k) = ck;
      const Vector6 psiq = crossForce(Jk, data.of[i]) + data.oYcrb[i] * ck + data.oB[i] * uk -
                           crossForce(uk, data.oh[i]);
      // Rows of strict ancestors of joint i.
      const Vector6 psiv = data.oYcrb[i] * dk - data.oB[i] * Jk + crossForce(Jk, data.oh[i]);
      for (int r = model.parentDof[jm.idx_v]; r >= 0; r = model.parentDof[r]) {
        data.dtau_dq(r, k) = data.J.col(r).dot(psiq);
        data.dtau_dv(r, k) = data.J.col(r).dot(psiv);
      }
      data.tmp_psi.col(k) = dk;  // reuse: d_k for the subtree rows below
    }
  }
  // Subtree rows need α, β of the row dofs, which are complete only now (rows r ≥ k).
  for (int i = 1; i < nj; ++i) {
    const JointModel& jm = model.joints[i];
    const int end = jm.idx_v + model.nvSubtree[i];
    for (int k = jm.idx_v; k < jm.idx_v + jm.nv; ++k) {
      const Vector6 Jk = data.J.col(k);
      const Vector6 ck = data.tmp_c.col(k), uk = data.tmp_u.col(k), dk = data.tmp_psi.col(k);
      for (int r = jm.idx_v; r < end; ++r) {
        data.dtau_dq(r, k) = data.tmp_alpha.col(r).dot(ck) + data.tmp_beta.col(r).dot(uk);
        data.dtau_dv(r, k) = data.tmp_alpha.col(r).dot(dk) - data.tmp_beta.col(r).dot(Jk);
      }
    }
  }
}

void rneaDerivatives(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                     RefConstVector a, const ForceVector* fext, bool withGravity, bool computeM) {
  rneaDerivativesKinematics(model, data, q, v, a.data(), fext, withGravity);
  rneaDerivativesColumns(model, data);
  if (computeM) massMatrixFromColumns(model, data);
}
}  // namespace detail

void computeRNEADerivatives(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                            RefConstVector a) {
  detail::rneaDerivatives(model, data, q, v, a, nullptr, true, true);
}

void computeRNEADerivatives(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                            RefConstVector a, const ForceVector& fext, bool withGravity) {
  detail::rneaDerivatives(model, data, q, v, a, &fext, withGravity, true);
}

}  // namespace mcop
