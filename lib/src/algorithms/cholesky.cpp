#include "mcop/algorithms/cholesky.hpp"

#include <cmath>

namespace mcop {

// LTDL factorisation (Featherstone RBDA Table 6.3): only ancestor pairs are touched, so the
// cost is O(nv d²). The lower triangle of Lfact holds L, Dfact the diagonal.
void factorizeM(const Model& model, Data& data) {
  MatrixX& H = data.Lfact;
  H = data.M;  // same size, no allocation
  const int n = model.nv;
  for (int k = n - 1; k >= 0; --k) {
    for (int i = model.parentDof[k]; i >= 0; i = model.parentDof[i]) {
      const double a = H(k, i) / H(k, k);
      for (int j = i; j >= 0; j = model.parentDof[j]) H(i, j) -= a * H(k, j);
      H(k, i) = a;
    }
  }
  for (int k = 0; k < n; ++k) data.Dfact[k] = H(k, k);
}

// Solve Lᵀ D L x = b: Lᵀ y = b (leaves to root), y /= D, L x = y (root to leaves). The sweeps run
// over rows so that all right-hand sides advance together (vectorised over the columns) instead of
// walking the dependency chain once per column.
void solveM(const Model& model, const Data& data, Eigen::Ref<MatrixX> x) {
  const MatrixX& L = data.Lfact;
  const int n = model.nv;
  for (int k = n - 1; k >= 0; --k)
    for (int i = model.parentDof[k]; i >= 0; i = model.parentDof[i]) x.row(i) -= L(k, i) * x.row(k);
  for (int k = 0; k < n; ++k) x.row(k) /= data.Dfact[k];
  for (int k = 0; k < n; ++k)
    for (int i = model.parentDof[k]; i >= 0; i = model.parentDof[i]) x.row(k) -= L(k, i) * x.row(i);
}

void solveMRows(const Model& model, const Data& data, Eigen::Ref<RowMatrixX> x) {
  const MatrixX& L = data.Lfact;
  const int n = model.nv;
  for (int k = n - 1; k >= 0; --k)
    for (int i = model.parentDof[k]; i >= 0; i = model.parentDof[i]) x.row(i) -= L(k, i) * x.row(k);
  for (int k = 0; k < n; ++k) x.row(k) /= data.Dfact[k];
  for (int k = 0; k < n; ++k)
    for (int i = model.parentDof[k]; i >= 0; i = model.parentDof[i]) x.row(k) -= L(k, i) * x.row(i);
}

// M⁻¹ = L⁻¹ D⁻¹ L⁻ᵀ. L⁻¹ keeps the ancestor sparsity of L (row k: e_k − Σ_{j ≺ k} L(k,j) L⁻¹(j,:)),
// so M⁻¹(a, b) = Σ_k L⁻¹(a,k) L⁻¹(b,k) / D_k runs over the common ancestors k of a and b only:
// O(nv² d) with d the depth of the tree, no dense product.
void inverseM(const Model& model, Data& data, MatrixX& Minv) {
  const MatrixX& L = data.Lfact;
  RowMatrixX& Li = data.tmp_rows;
  const int n = model.nv;
  Li.setZero();
  for (int k = 0; k < n; ++k) {
    Li(k, k) = 1.0;
    for (int j = model.parentDof[k]; j >= 0; j = model.parentDof[j]) {
      const double l = L(k, j);
      for (int i = j; i >= 0; i = model.parentDof[i]) Li(k, i) -= l * Li(j, i);
    }
  }
  // Scale column k by D_k^(-1/2): M⁻¹(a, b) = Σ_k W(a,k) W(b,k) with W = L⁻¹ D^(-1/2).
  for (int k = 0; k < n; ++k) data.tmp_nv[k] = 1.0 / std::sqrt(data.Dfact[k]);
  for (int k = 0; k < n; ++k)
    for (int i = k; i >= 0; i = model.parentDof[i]) Li(k, i) *= data.tmp_nv[i];
  // M⁻¹ = Σ_k w_k w_kᵀ with w_k = column k of W, non-zero only on the dofs that have k as an
  // ancestor-or-self: with depth-first numbering a contiguous range [k, end_k). Each term is a
  // dense rank-1 update of one diagonal block (lower triangle), then the upper one is mirrored.
  Minv.setZero();
  VectorX& w = data.tmp_nv;
  for (int k = 0; k < n; ++k) {
    const int j = model.jointOfDof[static_cast<std::size_t>(k)];
    const int end = model.joints[static_cast<std::size_t>(j)].idx_v + model.nvSubtree[static_cast<std::size_t>(j)];
    const int s = end - k;
    for (int a = 0; a < s; ++a) w[a] = Li(k + a, k);
    Minv.block(k, k, s, s).selfadjointView<Eigen::Lower>().rankUpdate(w.head(s));
  }
  Minv.triangularView<Eigen::StrictlyUpper>() = Minv.transpose();
}

}  // namespace mcop
