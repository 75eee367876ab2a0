// Box QP against an enumeration of all active sets; Box-FDDP on a bounded LQR.
#include "mcop/solvers/box_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <limits>

#include "mcop/solvers/box_fddp.hpp"
#include "numeric.hpp"
#include "solver_models.hpp"

namespace mcop::test {
namespace {

// Oracle: for each of the 3ⁿ assignments (free / at lb / at ub) fix the clamped variables, minimise
// over the free ones in closed form, keep the candidates inside the box; the strictly convex
// problem's minimiser is the feasible candidate of least value.
VectorX enumerateBoxQP(const MatrixX& H, const VectorX& g, const VectorX& lb, const VectorX& ub) {
  const int n = static_cast<int>(g.size());
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  double best = std::numeric_limits<double>::infinity();
  VectorX xbest = VectorX::Zero(n);
  for (int c = 0; c < combos; ++c) {
    std::vector<int> kind(n), fr;
    VectorX x = VectorX::Zero(n);
    for (int i = 0, cc = c; i < n; ++i, cc /= 3) {
      kind[i] = cc % 3;
      if (kind[i] == 0) fr.push_back(i);
      if (kind[i] == 1) x[i] = lb[i];
      if (kind[i] == 2) x[i] = ub[i];
    }
    const int nf = static_cast<int>(fr.size());
    if (nf > 0) {
      MatrixX Hff(nf, nf);
      VectorX rhs(nf);
      const VectorX Hx = H * x;  // clamped part only (free entries are zero)
      for (int a = 0; a < nf; ++a) {
        rhs[a] = -(g[fr[a]] + Hx[fr[a]]);
        for (int b = 0; b < nf; ++b) Hff(a, b) = H(fr[a], fr[b]);
      }
      const VectorX xf = Hff.llt().solve(rhs);
      for (int a = 0; a < nf; ++a) x[fr[a]] = xf[a];
    }
    bool inside = true;
    for (int i = 0; i < n; ++i) inside = inside && x[i] >= lb[i] - 1e-12 && x[i] <= ub[i] + 1e-12;
    if (!inside) continue;
    const double v = 0.5 * x.dot(H * x) + g.dot(x);
    if (v < best) {
      best = v;
      xbest = x;
    }
  }
  return xbest;
}

TEST(BoxQP, MatchesActiveSetEnumeration) {
  std::mt19937 rng(42);
  int clampedSeen = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 4;
    MatrixX G(n, n);
    for (int j = 0; j < n; ++j) G.col(j) = randomVector(rng, n, 1.0);
    const MatrixX H = G.transpose() * G + 0.05 * MatrixX::Identity(n, n);
    const VectorX g = randomVector(rng, n, 3.0);
    VectorX lb = randomVector(rng, n, 1.0), ub = randomVector(rng, n, 1.0);
    for (int i = 0; i < n; ++i) {
      if (lb[i] > ub[i]) std::swap(lb[i], ub[i]);
      if (trial % 7 == 0 && i == 0) lb[i] = -std::numeric_limits<double>::infinity();
    }
    solvers::BoxQP qp(n);
    const solvers::BoxQPStatus st = qp.solve(H, g, lb, ub, randomVector(rng, n, 2.0));
    ASSERT_NE(st, solvers::BoxQPStatus::NotPositiveDefinite);
    ASSERT_NE(st, solvers::BoxQPStatus::MaxIterations);
    const VectorX ref = enumerateBoxQP(H, g, lb, ub);
    for (int i = 0; i < n; ++i) {
      EXPECT_GE(qp.x()[i], lb[i]);
      EXPECT_LE(qp.x()[i], ub[i]);
    }
    expectMatrixNear(qp.x(), ref, 1e-8 * (1.0 + scaleOf(ref)), "trial " + std::to_string(trial));
    clampedSeen += n - qp.nfree();
    // Free-subspace gain: −H_ff⁻¹ B_f on the free rows, zero on the clamped rows.
    MatrixX B(n, 2);
    B.col(0) = randomVector(rng, n, 1.0);
    B.col(1) = randomVector(rng, n, 1.0);
    MatrixX out(n, 2);
    qp.freeSolve(B, out);
    for (int i = 0; i < n; ++i)
      if (qp.isClamped(i)) {
        EXPECT_EQ(out.row(i).norm(), 0.0);
      }
    if (qp.nfree() > 0) {
      // Residual of H_ff out_f + B_f = 0.
      for (int i = 0; i < n; ++i) {
        if (qp.isClamped(i)) continue;
        for (int c = 0; c < 2; ++c) {
          double r = B(i, c);
          for (int j = 0; j < n; ++j)
            if (!qp.isClamped(j)) r += H(i, j) * out(j, c);
          EXPECT_NEAR(r, 0.0, 1e-9);
        }
      }
    }
  }
  EXPECT_GT(clampedSeen, 100);  // the bounds were active in many trials
}

TEST(SolverBoxFDDP, BoundedLQRRespectsTheBoundsAndConverges) {
  auto pb = randomLQRProblem(31, 6, 3, 20);
  const VectorX lo = VectorX::Constant(3, -0.3), hi = VectorX::Constant(3, 0.3);
  for (auto& m : pb->runningModels()) m->setControlLimits(lo, hi);
  solvers::SolverBoxFDDP box(pb);
  ASSERT_TRUE(box.solve({}, {}, 200, true, 1e-9));
  EXPECT_TRUE(box.converged());
  EXPECT_LT(box.gapNorm(), 1e-9);
  int active = 0;
  for (const auto& u : box.us())
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(u[i], -0.3);
      EXPECT_LE(u[i], 0.3);
      active += (u[i] == -0.3 || u[i] == 0.3);
    }
  EXPECT_GT(active, 0);  // the bounds matter for this problem
  // The unbounded optimum violates them.
  auto pbFree = randomLQRProblem(31, 6, 3, 20);
  solvers::SolverDDP ddp(pbFree);
  ASSERT_TRUE(ddp.solve({}, {}, 10, true, 0.0));
  double umax = 0.0;
  for (const auto& u : ddp.us()) umax = std::max(umax, u.lpNorm<Eigen::Infinity>());
  EXPECT_GT(umax, 0.3);
  EXPECT_GE(box.cost(), ddp.cost());
}

// The backward pass takes Vxx = Qxx + Quxᵀ K, which equals Tassa's general value
// Qxx + Kᵀ Quu K + Kᵀ Qux + Quxᵀ K also for box-clamped gains (K zero on the clamped rows,
// Quu_ff K_f = −Qux_f on the free ones). Checked at every knot of a first backward pass whose
// bounds are active, against the general formula from the solver's own Q blocks.
TEST(SolverBoxFDDP, ValueHessianEqualsTheGeneralFormulaWithClampedGains) {
  auto pb = randomLQRProblem(31, 6, 3, 20);
  const VectorX lo = VectorX::Constant(3, -0.3), hi = VectorX::Constant(3, 0.3);
  for (auto& m : pb->runningModels()) m->setControlLimits(lo, hi);
  solvers::SolverBoxFDDP box(pb);
  box.setCandidate({}, {}, true);
  box.setReg(1e-9);
  box.calcDerivatives();
  ASSERT_TRUE(box.backwardPass());
  int clampedRows = 0;
  for (int k = 0; k < pb->T(); ++k) {
    const MatrixX& K = box.K()[k];
    const MatrixX& Qux = box.Qux()[k];
    const MatrixX general = box.Qxx()[k] + K.transpose() * box.Quu()[k] * K +
                            K.transpose() * Qux + Qux.transpose() * K;
    MatrixX V = box.Vxx()[k];
    V.diagonal().array() -= box.reg();  // Vxx carries preg on its diagonal
    EXPECT_LT((V - general).norm(), 1e-9 * (1.0 + general.norm())) << "knot " << k;
    for (int i = 0; i < 3; ++i) clampedRows += K.row(i).norm() == 0.0;
  }
  EXPECT_GT(clampedRows, 0);  // the bounds were active somewhere
}

TEST(SolverBoxFDDP, InfeasibleBoundedLQRFromRandomStates) {
  auto pb = randomLQRProblem(32, 6, 3, 20);
  const VectorX lo = VectorX::Constant(3, -0.5), hi = VectorX::Constant(3, 0.5);
  for (auto& m : pb->runningModels()) m->setControlLimits(lo, hi);
  solvers::SolverBoxFDDP box(pb);
  ASSERT_TRUE(box.solve(randomStates(9, 6, 21, 2.0), {}, 200, false, 1e-9));
  EXPECT_LT(box.gapNorm(), 1e-9);
  for (const auto& u : box.us()) {
    EXPECT_LE(u.maxCoeff(), 0.5);
    EXPECT_GE(u.minCoeff(), -0.5);
  }
}

}  // namespace
}  // namespace mcop::test
