#include "mcop/algorithms/aba.hpp"

#include <Eigen/LU>

#include "mcop/algorithms/cholesky.hpp"
#include "mcop/algorithms/crba.hpp"

namespace mcop {

namespace {

// The articulated inertia of child i moved to its parent: Y_a = Xᵀ Y_b X with
// X = bXa = [[Rᵀ, −Rᵀ P], [0, Rᵀ]] (aMb = liMi = (R, p), P = [p]×), in 3 × 3 blocks instead of two
// 6 × 6 products. With Y_b = [[A, B], [Bᵀ, C]] and A' = R A Rᵀ, B' = R B Rᵀ, C' = R C Rᵀ:
//   Y_a = [[A', B' − A'P], [(B' − A'P)ᵀ, C' + P B' − B'ᵀ P − P A' P]]   (A, C symmetric).
void addTransformedInertia(const SE3& aMb, const Matrix6& Yb, Matrix6& Ya) {
  const Matrix3& R = aMb.R;
  Matrix3 T;
  T.noalias() = R * Yb.topLeftCorner<3, 3>();
  Matrix3 A;
  A.noalias() = T * R.transpose();
  T.noalias() = R * Yb.topRightCorner<3, 3>();
  Matrix3 B;
  B.noalias() = T * R.transpose();
  T.noalias() = R * Yb.bottomRightCorner<3, 3>();
  Matrix3 C;
  C.noalias() = T * R.transpose();
  // Products with P = [p]× as cross products: (X P).col(j) = X (P e_j), (P X).col(j) = p × X.col(j),
  // and − B'ᵀ P = (P B')ᵀ since Pᵀ = −P.
  const Vector3& p = aMb.p;
  Matrix3 AP;
  AP.col(0) = p[2] * A.col(1) - p[1] * A.col(2);
  AP.col(1) = p[0] * A.col(2) - p[2] * A.col(0);
  AP.col(2) = p[1] * A.col(0) - p[0] * A.col(1);
  Matrix3 PBt;  // (P B')ᵀ, by rows
  for (int j = 0; j < 3; ++j) PBt.row(j) = p.cross(B.col(j)).transpose();
  B -= AP;  // B' − A'P
  for (int j = 0; j < 3; ++j) C.col(j) += p.cross(B.col(j));  // + P (B' − A'P) = P B' − P A' P
  C += PBt;                                                    // − B'ᵀ P
  Ya.topLeftCorner<3, 3>() += A;
  Ya.topRightCorner<3, 3>() += B;
  Ya.bottomLeftCorner<3, 3>() += B.transpose();
  Ya.bottomRightCorner<3, 3>() += C;
}

}  // namespace

// Articulated-body algorithm (Featherstone RBDA Table 7.1), body frames.
const VectorX& aba(const Model& model, Data& data, RefConstVector q, RefConstVector v,
                   RefConstVector tau) {
  // Pass 1: kinematics, bias accelerations c_i = v_i × vJ (kept in data.a), IA_i, pA_i.
  data.v[0].setZero();
  for (int i = 1; i < model.njoints; ++i) {
    const int p = model.parents[i];
    const JointModel& jm = model.joints[i];
    data.liMi[i] = jm.placed(model.jointPlacements[i], q);
    data.oMi[i] = data.oMi[p] * data.liMi[i];
    const Vector6 vJ = jm.velocity(v);
    data.v[i] = actInvMotion(data.liMi[i], data.v[p]) + vJ;
    data.a[i] = crossMotion(data.v[i], vJ);
    const Inertia& I = model.inertias[i];
    I.toMatrix(data.Yaba[i]);
    data.pA[i] = crossForce(data.v[i], I.apply(data.v[i]));
  }
  // Pass 2: articulated inertias from the leaves to the root.
  using MatD = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using VecD = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  for (int i = model.njoints - 1; i > 0; --i) {
    const JointModel& jm = model.joints[i];
    const int p = model.parents[i];
    const int iv = jm.idx_v, nvj = jm.nv;
    if (nvj == 1) {
      // U = Y S, D = Sᵀ U, u = τ − Sᵀ pA; for an axis ±e_k, S picks a column of Y (σ = ±1)
      Vector6 Ui;
      double D, SpA;
      if (jm.axisIndex >= 0) {
        const int c = (jm.type == JointType::Prismatic ? 0 : 3) + jm.axisIndex;
        Ui = jm.axisSign * data.Yaba[i].col(c);
        D = data.Yaba[i](c, c);
        SpA = jm.axisSign * data.pA[i][c];
      } else {
        const Vector6 s = jm.axisMotion();
        Ui.noalias() = data.Yaba[i] * s;
        D = s.dot(Ui);
        SpA = s.dot(data.pA[i]);
      }
      const double Dinv = 1.0 / D;
      const double ui = tau[iv] - SpA;
      data.U.col(iv) = Ui;
      data.Dinv(iv, 0) = Dinv;
      data.u[iv] = ui;
      if (p > 0) {
        const Matrix6 Ia = data.Yaba[i] - (Dinv * Ui) * Ui.transpose();
        const Vector6 pa = data.pA[i] + Ia * data.a[i] + Ui * (Dinv * ui);
        addTransformedInertia(data.liMi[i], Ia, data.Yaba[p]);
        data.pA[p] += actForce(data.liMi[i], pa);
      }
      continue;
    }
    const MotionSubspace S = jm.subspace();
    const MotionSubspace Ui = data.Yaba[i] * S;
    const MatD D = S.transpose() * Ui;
    const MatD Dinv = D.inverse();
    const VecD ui = tau.segment(iv, nvj) - S.transpose() * data.pA[i];
    data.U.middleCols(iv, nvj) = Ui;
    data.Dinv.block(iv, 0, nvj, nvj) = Dinv;
    data.u.segment(iv, nvj) = ui;
    if (p > 0) {
      const MotionSubspace UDinv = Ui * Dinv;
      const Matrix6 Ia = data.Yaba[i] - UDinv * Ui.transpose();
      const Vector6 pa = data.pA[i] + Ia * data.a[i] + UDinv * ui;
      addTransformedInertia(data.liMi[i], Ia, data.Yaba[p]);
      data.pA[p] += actForce(data.liMi[i], pa);
    }
  }
  // Pass 3: accelerations from the root to the leaves (gravity as a base acceleration −g).
  data.a[0] = -model.gravity;
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[i];
    const int p = model.parents[i];
    const int iv = jm.idx_v, nvj = jm.nv;
    const Vector6 ap = actInvMotion(data.liMi[i], data.a[p]) + data.a[i];
    if (nvj == 1) {
      const double qdd = data.Dinv(iv, 0) * (data.u[iv] - data.U.col(iv).dot(ap));
      data.ddq[iv] = qdd;
      data.a[i] = ap + jm.axisMotion() * qdd;
      continue;
    }
    const MotionSubspace S = jm.subspace();
    const MotionSubspace Ui = data.U.middleCols(iv, nvj);
    const MatD Dinv = data.Dinv.block(iv, 0, nvj, nvj);
    VecD r = data.u.segment(iv, nvj);  // fixed-capacity temporaries: no heap allocation
    r.noalias() -= Ui.transpose() * ap;
    const VecD qdd = Dinv * r;
    data.ddq.segment(iv, nvj) = qdd;
    data.a[i] = ap + S * qdd;
  }
  // data.a holds accelerations including the −g base term (a_gf); keep a_gf consistent.
  for (int i = 0; i < model.njoints; ++i) data.a_gf[i] = data.a[i];
  return data.ddq;
}

const MatrixX& computeMinverse(const Model& model, Data& data, RefConstVector q) {
  crba(model, data, q);
  factorizeM(model, data);
  inverseM(model, data, data.Minv);
  return data.Minv;
}

}  // namespace mcop
