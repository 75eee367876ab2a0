#include "mcop/algorithms/crba.hpp"

#include "rnea_derivatives_detail.hpp"

namespace mcop {

// Composite rigid-body algorithm in world coordinates (Featherstone RBDA §6.2): the subtree
// inertias Σ_{j ⪰ i} oI_j, then M(k, i) = J_kᵀ (oYcrb_i J_i) for every dof k of an
// ancestor-or-self of joint i, as rows of each joint against its subtree's columns (Pinocchio's
// order). Inertias are kept in compact world form — mass m, first moment h = m c and rotational
// inertia Io about the world origin — so that subtree sums are plain sums and applying one to a
// motion [v; ω] costs f = m v − h × ω, n = h × v + Io ω.
const MatrixX& crba(const Model& model, Data& data, RefConstVector q) {
  for (int i = 1; i < model.njoints; ++i) {
    const int p = model.parents[i];
    const JointModel& jm = model.joints[i];
    data.liMi[i] = jm.placed(model.jointPlacements[i], q);
    data.oMi[i] = data.oMi[p] * data.liMi[i];
    jm.worldJacobian(data.oMi[i], data.J);
    const Inertia& I = model.inertias[i];
    const Vector3 c = data.oMi[i].act(I.lever);
    data.crb_mass[i] = I.mass;
    data.crb_moment[i] = I.mass * c;
    // Io = R Ic Rᵀ − m [c]×² = R Ic Rᵀ + m (|c|² I − c cᵀ).
    Matrix3& Io = data.crb_inertia[i];
    Matrix3 RI;
    RI.noalias() = data.oMi[i].R * I.inertia;
    Io.noalias() = RI * data.oMi[i].R.transpose();
    Io.noalias() -= I.mass * c * c.transpose();
    Io.diagonal().array() += I.mass * c.squaredNorm();
  }
  for (int i = model.njoints - 1; i > 0; --i) {
    const int p = model.parents[i];
    if (p == 0) continue;
    data.crb_mass[p] += data.crb_mass[i];
    data.crb_moment[p] += data.crb_moment[i];
    data.crb_inertia[p] += data.crb_inertia[i];
  }
  // F_c = oYcrb_i J_c for every dof c of joint i (kept in data.tmp_alpha, the same quantity the
  // derivatives use).
  Matrix6X& F = data.tmp_alpha;
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    const double m = data.crb_mass[i];
    const Vector3& h = data.crb_moment[i];
    const Matrix3& Io = data.crb_inertia[i];
    for (int c = jm.idx_v; c < jm.idx_v + jm.nv; ++c) {
      const auto v = data.J.col(c).head<3>();
      const auto w = data.J.col(c).tail<3>();
      F.col(c).head<3>() = m * v - h.cross(w);
      F.col(c).tail<3>() = h.cross(v) + Io * w;
    }
  }
  // Rows of joint i against the columns of its subtree: M(r, c) = M(c, r) = J_r · F_c.
  detail::massMatrixFromColumns(model, data);
  return data.M;
}

}  // namespace mcop
