#include "mcop/solvers/ddp.hpp"

#include <limits>

#include <algorithm>
#include <cmath>
#include <string>

#include "mcop/error.hpp"
#include "small_knot.hpp"

namespace mcop::solvers {

SolverDDP::SolverDDP(std::shared_ptr<ocp::ShootingProblem> problem) : problem_(std::move(problem)) {
  if (!problem_) throw Error("SolverDDP: null problem");
  T_ = problem_->T();
  const auto& models = problem_->runningModels();
  const ocp::State& stateT = problem_->terminalModel()->state();
  const int nxT = stateT.nx(), ndxT = stateT.ndx();
  for (int k = 0; k < T_; ++k) {
    const int nx = models[k]->state().nx(), ndx = models[k]->state().ndx(), nu = models[k]->nu();
    xs_.push_back(VectorX::Zero(nx));
    us_.push_back(VectorX::Zero(nu));
    fs_.push_back(VectorX::Zero(ndx));
    dx_.push_back(VectorX::Zero(ndx));
    Vx_.push_back(VectorX::Zero(ndx));
    Vxx_.push_back(MatrixX::Zero(ndx, ndx));
    Qx_.push_back(VectorX::Zero(ndx));
    Qu_.push_back(VectorX::Zero(nu));
    k_.push_back(VectorX::Zero(nu));
    Quuk_.push_back(VectorX::Zero(nu));
    Qxx_.push_back(MatrixX::Zero(ndx, ndx));
    Qux_.push_back(MatrixX::Zero(nu, ndx));
    Quu_.push_back(MatrixX::Zero(nu, nu));
    K_.push_back(MatrixX::Zero(nu, ndx));
    FxTVxx_.push_back(MatrixX::Zero(ndx, ndx));
    FuTVxx_.push_back(MatrixX::Zero(nu, ndx));
    // Factorise an identity once: Eigen leaves an LLT's status uninitialised until compute(), and
    // the vector copies its elements when it grows.
    QuuLLT_.emplace_back(nu);
    QuuLLT_.back().compute(MatrixX::Identity(nu, nu));
    smallKnot_.push_back(detail::smallKnot(ndx, nu));
  }
  // the structured sweep's workspace, for the largest structured knot
  Eigen::Index snv = 0, snu = 0;
  for (int k = 0; k < T_; ++k) {
    const ocp::ActionData& d = *problem_->runningDatas()[k];
    const ocp::DynamicsStructure st = d.structure();
    if (st.nv > 0 && 2 * st.nv == d.Fx.rows()) {
      snv = std::max<Eigen::Index>(snv, st.nv);
      snu = std::max<Eigen::Index>(snu, d.Fu.cols());
    }
  }
  sW_ = MatrixX::Zero(2 * snv, snv);
  sS_ = MatrixX::Zero(snv, snv);
  sM_ = MatrixX::Zero(snv, snv);
  sA_ = MatrixX::Zero(snv, snv);
  sSG_ = MatrixX::Zero(snv, 2 * snv);
  sMG_ = MatrixX::Zero(snv, 2 * snv);
  sSH_ = MatrixX::Zero(snv, snu);
  sPv_ = VectorX::Zero(snv);
  xs_.push_back(VectorX::Zero(nxT));
  fs_.push_back(VectorX::Zero(ndxT));
  dx_.push_back(VectorX::Zero(ndxT));
  Vx_.push_back(VectorX::Zero(ndxT));
  Vxx_.push_back(MatrixX::Zero(ndxT, ndxT));
  xsTry_ = xs_;
  usTry_ = us_;
  tmpNdx_ = VectorX::Zero(ndxT);
  trace_.knots.resize(T_);
  std::vector<double> alphas;
  for (int i = 0; i <= 10; ++i) alphas.push_back(std::ldexp(1.0, -i));
  setAlphas(alphas);
  for (int k = 0; k <= T_; ++k) xs_[k] = problem_->x0();
}

int SolverDDP::smallKnotCount() const {
  int n = 0;
  for (int k = 0; k < T_; ++k) n += smallKernel(k) != nullptr;
  return n;
}

void SolverDDP::setAlphas(const std::vector<double>& alphas) {
  if (alphas.empty()) throw Error("SolverDDP::setAlphas: no step length");
  alphas_ = alphas;
  trace_.trials.reserve(alphas_.size() + 8);
}

void SolverDDP::setCandidate(const std::vector<VectorX>& xs_init,
                             const std::vector<VectorX>& us_init, bool isFeasible) {
  if (!xs_init.empty() && static_cast<int>(xs_init.size()) != T_ + 1)
    throw Error("SolverDDP: xs_init has " + std::to_string(xs_init.size()) +
                " states, expected T + 1 = " + std::to_string(T_ + 1));
  if (!us_init.empty() && static_cast<int>(us_init.size()) != T_)
    throw Error("SolverDDP: us_init has " + std::to_string(us_init.size()) +
                " controls, expected T = " + std::to_string(T_));
  if (outer_) outer_->reset();  // a new solve starts the outer loop from its first round
  for (int k = 0; k <= T_; ++k) {
    if (xs_init.empty()) {
      xs_[k] = problem_->x0();
    } else {
      if (xs_init[k].size() != xs_[k].size())
        throw Error("SolverDDP: xs_init[" + std::to_string(k) + "] has the wrong size");
      xs_[k] = xs_init[k];
    }
  }
  for (int k = 0; k < T_; ++k) {
    if (us_init.empty()) {
      us_[k].setZero();
    } else {
      if (us_init[k].size() != us_[k].size())
        throw Error("SolverDDP: us_init[" + std::to_string(k) + "] has the wrong size");
      us_[k] = us_init[k];
    }
  }
  if (isFeasible) problem_->rollout(us_, xs_);
  cost_ = problem_->calc(xs_, us_);
  computeGaps();
  iter_ = 0;
  converged_ = false;
}

// fs_0 = x0 ⊖ xs_0, fs_{k+1} = f(x_k, u_k) ⊖ x_{k+1} (Crocoddyl's sign: x_{k+1} ⊕ fs = f).
void SolverDDP::computeGaps() {
  const auto& models = problem_->runningModels();
  const auto& datas = problem_->runningDatas();
  const ocp::State& stateT = problem_->terminalModel()->state();
  (T_ > 0 ? models[0]->state() : stateT).diff(xs_[0], problem_->x0(), fs_[0]);
  gapNorm_ = fs_[0].lpNorm<Eigen::Infinity>();
  for (int k = 0; k < T_; ++k) {
    const ocp::State& s = k + 1 < T_ ? models[k + 1]->state() : stateT;
    s.diff(xs_[k + 1], datas[k]->xnext, fs_[k + 1]);
    gapNorm_ = std::max(gapNorm_, fs_[k + 1].lpNorm<Eigen::Infinity>());
  }
}

void SolverDDP::calcDerivatives() {
  cost_ = problem_->calc(xs_, us_);
  computeGaps();
  problem_->calcDiff(xs_, us_);
}

namespace {

// M = the symmetric matrix of M's upper triangle (the strictly lower part is overwritten).
void mirrorUpper(MatrixX& M) {
  const Eigen::Index n = M.rows();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i) M(i, j) = M(j, i);
}

// M += A B for a product known to be symmetric. From 24 rows on, only the upper triangle is
// computed and then mirrored (half the flops; `mirror` false when the caller mirrors anyway);
// below, the full product is faster than Eigen's triangular one, and its rounding asymmetry
// (1e-16 relative) is left to the final mirror of Vxx.
template <class A, class B>
void addSymmetricProduct(MatrixX& M, const A& a, const B& b, bool mirror = true) {
  if (M.rows() >= 24) {
    M.triangularView<Eigen::Upper>() += a * b;
    if (mirror) mirrorUpper(M);
  } else {
    M.noalias() += a * b;
  }
}

}  // namespace

// The Q terms of knot k when Fx = E + P G and Fu = P H (ocp::DynamicsStructure: semi-implicit
// Euler, G = ∂v⁺/∂x and H = ∂v⁺/∂u the bottom rows of Fx and Fu, P = [dt J̃v; I], E = [J̃q 0; 0 0]).
// With V = V'xx, W = V P, S = Pᵀ V P, M = J̃qᵀ W_q (so that Eᵀ V P = [M; 0]):
//   Qxx = Lxx + Eᵀ V E + [M; 0] G + Gᵀ [Mᵀ 0] + Gᵀ S G,   Qx = Lx + Eᵀ V'x + Gᵀ Pᵀ V'x,
//   Quu = Luu + Hᵀ S H,   Qux = Lxuᵀ + Hᵀ (S G + [Mᵀ 0]),   Qu = Lu + Hᵀ Pᵀ V'x.
// The products that cost are S G, M G (nv² ndx each), the triangle of Gᵀ S G (ndx² nv / 2) and
// Hᵀ (S G …) (nu nv ndx): about half of the dense Fxᵀ V Fx, Fuᵀ V Fx and Fuᵀ V Fu. Products with
// J̃q and J̃v touch only their lie × lie corner (the root's dofs); the rest is identity. The
// workspace is the solver's (blocks of it), so nothing is allocated.
void SolverDDP::structuredQ(int k, const ocp::DynamicsStructure& st) {
  const ocp::ActionData& d = *problem_->runningDatas()[k];
  const MatrixX& V = Vxx_[k + 1];
  const VectorX& Vx = Vx_[k + 1];
  const Eigen::Index nv = st.nv, L = st.lie, n = nv - L, ndx = 2 * nv, nu = d.Fu.cols();
  const double dt = st.dt;
  const auto G = d.Fx.bottomRows(nv);
  const auto H = d.Fu.bottomRows(nv);
  const auto Jq = st.Jq->topLeftCorner(L, L);
  const auto Jv = st.Jv->topLeftCorner(L, L);
  auto W = sW_.topLeftCorner(ndx, nv);
  auto S = sS_.topLeftCorner(nv, nv);
  auto M = sM_.topLeftCorner(nv, nv);
  auto A = sA_.topLeftCorner(nv, nv);
  auto SG = sSG_.topLeftCorner(nv, ndx);
  auto MG = sMG_.topLeftCorner(nv, ndx);
  auto pv = sPv_.head(nv);

  // W = V P = dt V_q J̃v + V_v
  W = V.rightCols(nv);
  W.rightCols(n) += dt * V.middleCols(L, n);
  if (L > 0) W.leftCols(L).noalias() += (dt * V.leftCols(L)) * Jv;
  // S = Pᵀ W = dt J̃vᵀ W_q + W_v
  S = W.bottomRows(nv);
  S.bottomRows(n) += dt * W.middleRows(L, n);
  if (L > 0) S.topRows(L).noalias() += (dt * Jv.transpose()) * W.topRows(L);
  // M = J̃qᵀ W_q
  M = W.topRows(nv);
  if (L > 0) M.topRows(L).noalias() = Jq.transpose() * W.topRows(L);
  // A = J̃qᵀ V_qq J̃q (SG's corner holds J̃qᵀ's rows of it meanwhile)
  A = V.topLeftCorner(nv, nv);
  if (L > 0) {
    A.leftCols(L).noalias() = V.topLeftCorner(nv, L) * Jq;
    auto T = SG.topLeftCorner(L, nv);
    T.noalias() = Jq.transpose() * A.topRows(L);
    A.topRows(L) = T;
  }
  SG.noalias() = S * G;
  MG.noalias() = M * G;

  MatrixX& Qxx = Qxx_[k];
  Qxx = d.Lxx;
  if (ndx >= 24) {  // the upper triangle, then mirrored (as addSymmetricProduct)
    Qxx.triangularView<Eigen::Upper>() += G.transpose() * SG;
    Qxx.topRows(nv) += MG;
    Qxx.topLeftCorner(nv, nv) += MG.leftCols(nv).transpose();
    Qxx.topLeftCorner(nv, nv) += A;
    mirrorUpper(Qxx);
  } else {
    Qxx.noalias() += G.transpose() * SG;
    Qxx.topRows(nv) += MG;
    Qxx.leftCols(nv) += MG.transpose();
    Qxx.topLeftCorner(nv, nv) += A;
  }
  // pv = Pᵀ V'x;  Qx = Lx + Eᵀ V'x + Gᵀ pv
  pv = Vx.tail(nv);
  pv.tail(n) += dt * Vx.segment(L, n);
  if (L > 0) pv.head(L).noalias() += (dt * Jv.transpose()) * Vx.head(L);
  Qx_[k] = d.Lx;
  Qx_[k].noalias() += G.transpose() * pv;
  Qx_[k].segment(L, n) += Vx.segment(L, n);
  if (L > 0) Qx_[k].head(L).noalias() += Jq.transpose() * Vx.head(L);
  if (nu == 0) return;
  auto SH = sSH_.topLeftCorner(nv, nu);
  Qu_[k] = d.Lu;
  Qu_[k].noalias() += H.transpose() * pv;
  SH.noalias() = S * H;
  Quu_[k] = d.Luu;
  Quu_[k].noalias() += H.transpose() * SH;
  SG.leftCols(nv) += M.transpose();  // S G + [Mᵀ 0]
  Qux_[k] = d.Lxu.transpose();
  Qux_[k].noalias() += H.transpose() * SG;
}

// Gauss–Newton Riccati sweep (Tassa et al. 2012 eqs. 5 and 11, without the second derivatives
// of the dynamics), with the gaps of multiple shooting folded into the value gradient
// (Mastalli et al. 2020 eq. 8): V'x_k = Vx_k + Vxx_k fs_k. Regularisation (Crocoddyl): preg = reg
// on the Vxx diagonal, dreg = reg on the Quu diagonal.
bool SolverDDP::backwardPass() {
  const auto& datas = problem_->runningDatas();
  const ocp::ActionData& dT = *problem_->terminalData();
  Vxx_[T_] = dT.Lxx;
  Vxx_[T_].diagonal().array() += reg_;
  Vx_[T_] = dT.Lx;
  Vx_[T_].noalias() += Vxx_[T_] * fs_[T_];
  if (!Vx_[T_].allFinite() || !Vxx_[T_].allFinite()) return false;

  for (int k = T_ - 1; k >= 0; --k) {
    const ocp::ActionData& d = *datas[k];
    const VectorX& Vxn = Vx_[k + 1];
    const MatrixX& Vxxn = Vxx_[k + 1];
    const ocp::DynamicsStructure st = exploitStructure_ ? d.structure() : ocp::DynamicsStructure{};
    const bool nu = k_[k].size() > 0;
    const detail::SmallKnot* small = smallKernel(k);
    if (small) {
      // fixed-size: with the structure only on a fixed base (J̃q = J̃v = I), else dense
      const bool fixedBase = st.nv > 0 && st.lie == 0 && 2 * st.nv == d.Fx.rows();
      small->q(d, fixedBase ? st.dt : 0.0, Vxxn, Vxn, Qx_[k], Qu_[k], Qxx_[k], Quu_[k], Qux_[k]);
      Quu_[k].diagonal().array() += reg_;  // dreg
      if (!computeGains(k)) return false;
      small->value(Qx_[k], Qu_[k], Qxx_[k], Quu_[k], Qux_[k], k_[k], K_[k], fs_[k], reg_, Quuk_[k],
                   Vx_[k], Vxx_[k]);
      if (!Vx_[k].allFinite()) return false;
      continue;
    }
    if (st.nv > 0 && 2 * st.nv == d.Fx.rows() && st.nv <= sW_.cols() && d.Fu.cols() <= sSH_.cols()) {
      structuredQ(k, st);
    } else {
      // Qx = Lx + Fxᵀ V'x,  Qxx = Lxx + Fxᵀ Vxx Fx
      FxTVxx_[k].noalias() = d.Fx.transpose() * Vxxn;
      Qxx_[k] = d.Lxx;
      addSymmetricProduct(Qxx_[k], FxTVxx_[k], d.Fx);
      Qx_[k] = d.Lx;
      Qx_[k].noalias() += d.Fx.transpose() * Vxn;
      if (nu) {
        // Qu = Lu + Fuᵀ V'x,  Quu = Luu + Fuᵀ Vxx Fu,  Qux = Lxuᵀ + Fuᵀ Vxx Fx
        FuTVxx_[k].noalias() = d.Fu.transpose() * Vxxn;
        Qu_[k] = d.Lu;
        Qu_[k].noalias() += d.Fu.transpose() * Vxn;
        Quu_[k] = d.Luu;
        addSymmetricProduct(Quu_[k], FuTVxx_[k], d.Fu);
        Qux_[k] = d.Lxu.transpose();
        Qux_[k].noalias() += FuTVxx_[k] * d.Fx;
      }
    }
    Vxx_[k] = Qxx_[k];
    if (nu) {
      Quu_[k].diagonal().array() += reg_;  // dreg
      if (!computeGains(k)) return false;
      // Value of the policy (Tassa et al. 2012 eq. 11):
      //   Vx  = Qx + Kᵀ Quu k + Kᵀ Qu + Quxᵀ k
      //   Vxx = Qxx + Kᵀ Quu K + Kᵀ Qux + Quxᵀ K = Qxx + Quxᵀ K,
      // since Kᵀ (Quu K + Qux) = 0: for K = −Quu⁻¹ Qux, and for Box-FDDP's gains too (K is zero
      // on the clamped rows and Quu_ff K_f = −Qux_f on the free ones). Vx keeps every term, so it
      // also holds for a box-clamped k that leaves Quu k + Qu ≠ 0.
      Quuk_[k].noalias() = Quu_[k] * k_[k];
      Vx_[k] = Qx_[k];
      Vx_[k].noalias() += K_[k].transpose() * Quuk_[k];
      Vx_[k].noalias() += K_[k].transpose() * Qu_[k];
      Vx_[k].noalias() += Qux_[k].transpose() * k_[k];
      addSymmetricProduct(Vxx_[k], Qux_[k].transpose(), K_[k], false);  // mirrored below
    } else {
      Vx_[k] = Qx_[k];
    }
    mirrorUpper(Vxx_[k]);
    Vxx_[k].diagonal().array() += reg_;
    // Gap term: V'x_k = Vx_k + Vxx_k fs_k (zero on a feasible trajectory). The product carries
    // any NaN or inf of Vxx into Vx (0 · inf = NaN), so checking Vx checks both.
    Vx_[k].noalias() += Vxx_[k] * fs_[k];
    if (!Vx_[k].allFinite()) return false;
  }

  updateExpectedImprovement();
  // Crocoddyl's stop criterion: |expected change of a full step| = |d1 + ½ d2|.
  stop_ = std::abs(d1_ + 0.5 * d2_);

  trace_.iter = iter_;
  trace_.cost = cost_;
  trace_.stop = stop_;
  trace_.d1 = d1_;
  trace_.d2 = d2_;
  trace_.reg = reg_;
  trace_.gapNorm = gapNorm_;
  for (int k = 0; k < T_; ++k) {
    KnotSummary& s = trace_.knots[k];
    s.kNorm = k_[k].norm();
    s.KNorm = K_[k].norm();
    s.QuNorm = Qu_[k].norm();
    s.QuuMinDiag = Quu_[k].size() ? Quu_[k].diagonal().minCoeff() : 0.0;
    s.VxNorm = Vx_[k].norm();
    s.gapNorm = fs_[k].lpNorm<Eigen::Infinity>();
  }
  return true;
}

// k = −Quu⁻¹ Qu, K = −Quu⁻¹ Qux through the Cholesky factor of Quu (preallocated per knot).
bool SolverDDP::computeGains(int k) {
  if (const detail::SmallKnot* small = smallKernel(k))
    return small->gains(Quu_[k], Qu_[k], Qux_[k], k_[k], K_[k]);
  QuuLLT_[k].compute(Quu_[k]);
  if (QuuLLT_[k].info() != Eigen::Success) return false;
  k_[k] = -Qu_[k];
  QuuLLT_[k].solveInPlace(k_[k]);
  K_[k] = -Qux_[k];
  QuuLLT_[k].solveInPlace(K_[k]);
  return true;
}

// ΔJ(α) = α Σ Quᵀk + ½ α² Σ kᵀ Quu k on a feasible trajectory (the quadratic model along the
// policy): d1 = Σ Quᵀk (= −Σ QuᵀQuu⁻¹Qu ≤ 0), d2 = Σ kᵀ Quu k (≥ 0).
void SolverDDP::updateExpectedImprovement() {
  d1_ = 0.0;
  d2_ = 0.0;
  for (int k = 0; k < T_; ++k) {
    if (k_[k].size() == 0) continue;
    d1_ += Qu_[k].dot(k_[k]);
    d2_ += k_[k].dot(Quuk_[k]);
  }
}

bool SolverDDP::computeDirection() {
  calcDerivatives();
  trace_.trials.clear();
  trace_.accepted = false;
  trace_.alpha = 0.0;
  int failures = 0;
  while (!backwardPass()) {
    ++failures;
    if (reg_ >= regMax_) {
      trace_.backwardFailures = failures;
      return false;
    }
    increaseRegularization();
  }
  trace_.backwardFailures = failures;
  trace_.consistency = measureIterate();
  trace_.outerRounds = outer_ ? outer_->rounds() : 0;
  for (const auto& cb : callbacks_) cb->afterBackwardPass(*this, trace_);
  return true;
}

bool SolverDDP::advanceOuter() { return outer_ && outer_->update(xs_, us_); }

double SolverDDP::measureIterate() const {
  return measure_ ? measure_(xs_, us_) : std::numeric_limits<double>::quiet_NaN();
}

void SolverDDP::trialState(int, double, RefConstVector xfree, RefVector xtry) { xtry = xfree; }

// Nonlinear rollout of the affine policy: û_k = u_k + α k_k + K_k (x̂_k ⊖ x_k),
// x̂_{k+1} from f(x̂_k, û_k) through trialState (DDP: equal; FDDP: gap partly kept).
double SolverDDP::forwardPass(double alpha) {
  const auto& models = problem_->runningModels();
  const auto& datas = problem_->runningDatas();
  alphaTry_ = alpha;
  costTry_ = 0.0;
  for (int k = 0; k < T_; ++k) {
    trialState(k, alpha, k == 0 ? problem_->x0() : datas[k - 1]->xnext, xsTry_[k]);
    models[k]->state().diff(xs_[k], xsTry_[k], dx_[k]);
    usTry_[k] = us_[k];
    if (k_[k].size() > 0) {
      usTry_[k] += alpha * k_[k];
      usTry_[k].noalias() += K_[k] * dx_[k];
      projectControl(k, usTry_[k]);
    }
    models[k]->calc(*datas[k], xsTry_[k], usTry_[k]);
    costTry_ += datas[k]->cost;
  }
  trialState(T_, alpha, T_ == 0 ? problem_->x0() : datas[T_ - 1]->xnext, xsTry_[T_]);
  const auto& mT = problem_->terminalModel();
  mT->state().diff(xs_[T_], xsTry_[T_], dx_[T_]);
  mT->calc(*problem_->terminalData(), xsTry_[T_]);
  costTry_ += problem_->terminalData()->cost;
  return costTry_;
}

// dV(α) = −ΔJ(α) = −α (d1 + ½ α d2).
double SolverDDP::expectedReduction(double alpha) const {
  return -alpha * (d1_ + 0.5 * alpha * d2_);
}

// Armijo-like (Crocoddyl): accept when the actual reduction is at least thAcceptStep (0.1) of
// the expected one. The expected reduction is ≥ 0 for DDP, so accepted steps never raise the cost.
bool SolverDDP::acceptsStep(double expected, double actual) const {
  return expected >= 0.0 && actual >= thAcceptStep_ * expected;
}

bool SolverDDP::tryStep(double alpha) {
  const double c = forwardPass(alpha);
  LineSearchTrial t;
  t.alpha = alpha;
  t.cost = c;
  t.expected = expectedReduction(alpha);
  t.actual = cost_ - c;
  t.accepted = std::isfinite(c) && acceptsStep(t.expected, t.actual);
  trace_.trials.push_back(t);
  for (const auto& cb : callbacks_) cb->afterTrial(*this, trace_, trace_.trials.back());
  return t.accepted;
}

void SolverDDP::acceptTrial() {
  for (int k = 0; k <= T_; ++k) xs_[k] = xsTry_[k];
  for (int k = 0; k < T_; ++k) us_[k] = usTry_[k];
  cost_ = costTry_;
  computeGaps();  // the datas hold calc at the trial, which is now the iterate
  trace_.accepted = true;
  trace_.alpha = alphaTry_;
}

void SolverDDP::finishIteration() {
  if (trace_.accepted && trace_.alpha == 1.0)
    decreaseRegularization();
  else if (!trace_.accepted)
    increaseRegularization();
  trace_.costAfter = cost_;
  trace_.gapNormAfter = gapNorm_;
  trace_.regAfter = reg_;
  trace_.consistencyAfter = measureIterate();
  for (const auto& cb : callbacks_) cb->afterIteration(*this, trace_);
  ++iter_;
}

// reg ← min(max(reg · factor, regMin), regMax) (a zero regularisation jumps to regMin).
void SolverDDP::increaseRegularization() {
  reg_ = std::min(std::max(reg_ * regFactor_, regMin_), regMax_);
}

// reg ← reg / factor, not below regMin; a zero regularisation stays zero.
void SolverDDP::decreaseRegularization() {
  reg_ /= regFactor_;
  if (reg_ != 0.0 && reg_ < regMin_) reg_ = regMin_;
}

bool SolverDDP::solve(const std::vector<VectorX>& xs_init, const std::vector<VectorX>& us_init,
                      int maxIter, bool isFeasible, double initialReg) {
  setCandidate(xs_init, us_init, isFeasible);
  reg_ = initialReg;
  for (;;) {
    if (!computeDirection()) return false;
    if (stopReached()) {
      if (advanceOuter()) continue;  // the outer loop changed the problem: solve it again from here
      converged_ = true;
      return true;
    }
    if (iter_ >= maxIter) return false;
    for (double alpha : alphas_)
      if (tryStep(alpha)) {
        acceptTrial();
        break;
      }
    finishIteration();
  }
}

}  // namespace mcop::solvers
