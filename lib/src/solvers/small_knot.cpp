#include "small_knot.hpp"

#include "cholesky_lower.hpp"

namespace mcop::solvers::detail {
namespace {

template <int R, int C>
using Mat = Eigen::Matrix<double, R, C>;
template <int R, int C>
using In = Eigen::Map<const Mat<R, C>>;  // a MatrixX / VectorX of known size, read
template <int R, int C>
using Out = Eigen::Map<Mat<R, C>>;  // … written

// The Q terms (SolverDDP::backwardPass): Qx = Lx + Fxᵀ V'x, Qu = Lu + Fuᵀ V'x,
// Qxx = Lxx + Fxᵀ V'xx Fx, Quu = Luu + Fuᵀ V'xx Fu, Qux = Lxuᵀ + Fuᵀ V'xx Fx. With the structure
// (dt > 0) they are SolverDDP::structuredQ's formulas for a fixed base (J̃q = J̃v = I): W = V P,
// S = Pᵀ V P, M = W_q, Eᵀ V E = V_qq. Products are lazy (coefficient-based): at these sizes
// Eigen's GEMM path costs more than the arithmetic. Transposed factors are copied first so that
// every product reads column-major operands.
template <int NX, int NU>
void qTerms(const ocp::ActionData& d, double dt, const MatrixX& Vxx, const VectorX& Vx, VectorX& Qx,
            VectorX& Qu, MatrixX& Qxx, MatrixX& Quu, MatrixX& Qux) {
  constexpr int NV = NX / 2;
  const In<NX, NX> V(Vxx.data()), Fx(d.Fx.data()), Lxx(d.Lxx.data());
  const In<NX, NU> Fu(d.Fu.data()), Lxu(d.Lxu.data());
  const In<NU, NU> Luu(d.Luu.data());
  const In<NX, 1> vx(Vx.data()), Lx(d.Lx.data());
  const In<NU, 1> Lu(d.Lu.data());
  Out<NX, NX> qxx(Qxx.data());
  Out<NU, NU> quu(Quu.data());
  Out<NU, NX> qux(Qux.data());
  Out<NX, 1> qx(Qx.data());
  Out<NU, 1> qu(Qu.data());
  if (dt > 0.0) {
    const Mat<NX, NV> Gt = Fx.template bottomRows<NV>().transpose();  // Gᵀ
    const Mat<NU, NV> Ht = Fu.template bottomRows<NV>().transpose();  // Hᵀ
    const Mat<NV, NU> H = Fu.template bottomRows<NV>();
    const Mat<NV, NX> G = Fx.template bottomRows<NV>();
    // W = V P = dt V_q + V_v (ndx × nv), S = Pᵀ W = dt W_q + W_v, M = W_q
    const Mat<NX, NV> W = dt * V.template leftCols<NV>() + V.template rightCols<NV>();
    const Mat<NV, NV> S = dt * W.template topRows<NV>() + W.template bottomRows<NV>();
    const Mat<NV, NV> M = W.template topRows<NV>();
    Mat<NV, NX> SG = S.lazyProduct(G);
    const Mat<NV, NX> MG = M.lazyProduct(G);
    // Qxx = Lxx + Eᵀ V E + [M G; 0] + [M G; 0]ᵀ + Gᵀ S G
    qxx = Lxx + Gt.lazyProduct(SG);
    qxx.template topRows<NV>() += MG;
    qxx.template leftCols<NV>() += MG.transpose();
    qxx.template topLeftCorner<NV, NV>() += V.template topLeftCorner<NV, NV>();
    // pv = Pᵀ V'x;  Qx = Lx + Eᵀ V'x + Gᵀ pv,  Qu = Lu + Hᵀ pv
    const Mat<NV, 1> pv = dt * vx.template head<NV>() + vx.template tail<NV>();
    qx = Lx + Gt.lazyProduct(pv);
    qx.template head<NV>() += vx.template head<NV>();
    qu = Lu + Ht.lazyProduct(pv);
    // Quu = Luu + Hᵀ S H,  Qux = Lxuᵀ + Hᵀ (S G + [Mᵀ 0])
    const Mat<NV, NU> SH = S.lazyProduct(H);
    quu = Luu + Ht.lazyProduct(SH);
    SG.template leftCols<NV>() += M.transpose();
    qux = Lxu.transpose() + Ht.lazyProduct(SG);
  } else {
    const Mat<NX, NX> FxT = Fx.transpose();
    const Mat<NU, NX> FuT = Fu.transpose();
    const Mat<NX, NX> FxTV = FxT.lazyProduct(V);
    const Mat<NU, NX> FuTV = FuT.lazyProduct(V);
    qxx = Lxx + FxTV.lazyProduct(Fx);
    qx = Lx + FxT.lazyProduct(vx);
    qu = Lu + FuT.lazyProduct(vx);
    quu = Luu + FuTV.lazyProduct(Fu);
    qux = Lxu.transpose() + FuTV.lazyProduct(Fx);
  }
}

// Cholesky on Quu's lower triangle (as Eigen::LLT reads it), then both triangular solves on
// B = −[Qu Qux], kept row-major so that each substitution step updates whole rows.
template <int NX, int NU>
bool gains(const MatrixX& QuuD, const VectorX& QuD, const MatrixX& QuxD, VectorX& kD, MatrixX& KD) {
  Mat<NU, NU> L = In<NU, NU>(QuuD.data());
  if (!factorLowerInPlace(L, NU)) return false;  // not positive definite, or not finite
  Eigen::Matrix<double, NU, 1 + NX, Eigen::RowMajor> B;
  B.col(0) = -In<NU, 1>(QuD.data());
  B.template rightCols<NX>() = -In<NU, NX>(QuxD.data());
  for (int i = 0; i < NU; ++i) {  // L Y = B
    for (int p = 0; p < i; ++p) B.row(i) -= L(i, p) * B.row(p);
    B.row(i) /= L(i, i);
  }
  for (int i = NU - 1; i >= 0; --i) {  // Lᵀ X = Y
    for (int p = i + 1; p < NU; ++p) B.row(i) -= L(p, i) * B.row(p);
    B.row(i) /= L(i, i);
  }
  Out<NU, 1>(kD.data()) = B.col(0);
  Out<NU, NX>(KD.data()) = B.template rightCols<NX>();
  return true;
}

template <int NX, int NU>
void value(const VectorX& QxD, const VectorX& QuD, const MatrixX& QxxD, const MatrixX& QuuD,
           const MatrixX& QuxD, const VectorX& kD, const MatrixX& KD, const VectorX& fsD, double reg,
           VectorX& QuukD, VectorX& VxD, MatrixX& VxxD) {
  const In<NU, 1> k(kD.data());
  const In<NU, NX> K(KD.data());
  const Mat<NX, NU> KT = K.transpose(), QuxT = In<NU, NX>(QuxD.data()).transpose();
  const Mat<NU, 1> quuk = In<NU, NU>(QuuD.data()).lazyProduct(k);
  Out<NU, 1>(QuukD.data()) = quuk;
  const Mat<NU, 1> r = quuk + In<NU, 1>(QuD.data());
  Mat<NX, 1> vx = In<NX, 1>(QxD.data()) + KT.lazyProduct(r) + QuxT.lazyProduct(k);
  Mat<NX, NX> vxx = In<NX, NX>(QxxD.data()) + QuxT.lazyProduct(K);
  for (int j = 0; j < NX; ++j)
    for (int i = j + 1; i < NX; ++i) vxx(i, j) = vxx(j, i);
  vxx.diagonal().array() += reg;
  vx += vxx.lazyProduct(In<NX, 1>(fsD.data()));
  Out<NX, 1>(VxD.data()) = vx;
  Out<NX, NX>(VxxD.data()) = vxx;
}

template <int NX, int NU>
constexpr SmallKnot kernel{&qTerms<NX, NU>, &gains<NX, NU>, &value<NX, NU>, NX, NU};

// the arms: 6 joints (the kinova j2s6s200 of the benchmarks) and 7 (assets/robots/arm7.urdf)
constexpr const SmallKnot* kKernels[] = {&kernel<12, 6>, &kernel<14, 7>};

}  // namespace

const SmallKnot* smallKnot(Eigen::Index ndx, Eigen::Index nu) {
  for (const SmallKnot* s : kKernels)
    if (s->ndx == ndx && s->nu == nu) return s;
  return nullptr;
}

}  // namespace mcop::solvers::detail
