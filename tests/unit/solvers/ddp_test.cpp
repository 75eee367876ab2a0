// DDP on linear-quadratic problems (oracle: an independent Riccati recursion in absolute
// coordinates) and on a nonlinear unicycle (monotone cost of accepted steps).
#include "mcop/solvers/ddp.hpp"
#include "mcop/solvers/fddp.hpp"
#include "mcop/solvers/diagnostics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <limits>
#include <map>
#include <sstream>

#include "numeric.hpp"
#include "solver_models.hpp"

namespace mcop::test {
namespace {

using ocp::ActionModelLQR;

struct Riccati {
  std::vector<MatrixX> K;   // u_k = K_k x_k + kff_k
  std::vector<VectorX> kff;
  std::vector<VectorX> xs, us;
  double cost = 0.0;
};

// Dynamic programming on the LQR in absolute coordinates: V_k(x) = ½ xᵀ P_k x + p_kᵀ x + const,
// P_T = Q_T, p_T = q_T; Quu = R + BᵀPB, Qux = Nᵀ + BᵀPA, Qu0 = r + Bᵀ(P c + p),
// K = −Quu⁻¹Qux, kff = −Quu⁻¹Qu0, P ← Q + AᵀPA + Quxᵀ K, p ← q + Aᵀ(P c + p) + Quxᵀ kff.
Riccati riccati(const ocp::ShootingProblem& pb) {
  const int T = pb.T();
  Riccati out;
  out.K.resize(T);
  out.kff.resize(T);
  const auto& mT = static_cast<const ActionModelLQR&>(*pb.terminalModel());
  MatrixX P = mT.Q();
  VectorX p = mT.q();
  for (int k = T - 1; k >= 0; --k) {
    const auto& m = static_cast<const ActionModelLQR&>(*pb.runningModels()[k]);
    const VectorX Pcp = P * m.c() + p;
    const MatrixX Quu = m.R() + m.B().transpose() * P * m.B();
    const MatrixX Qux = m.N().transpose() + m.B().transpose() * P * m.A();
    const VectorX Qu0 = m.r() + m.B().transpose() * Pcp;
    Eigen::LLT<MatrixX> llt(Quu);
    out.K[k] = -llt.solve(Qux);
    out.kff[k] = -llt.solve(Qu0);
    const MatrixX Pn = m.Q() + m.A().transpose() * P * m.A() + Qux.transpose() * out.K[k];
    p = m.q() + m.A().transpose() * Pcp + Qux.transpose() * out.kff[k];
    P = 0.5 * (Pn + Pn.transpose());
  }
  out.xs.push_back(pb.x0());
  for (int k = 0; k < T; ++k) {
    const auto& m = static_cast<const ActionModelLQR&>(*pb.runningModels()[k]);
    const VectorX& x = out.xs.back();
    out.us.push_back(out.K[k] * x + out.kff[k]);
    const VectorX& u = out.us.back();
    out.cost += 0.5 * x.dot(m.Q() * x) + 0.5 * u.dot(m.R() * u) + x.dot(m.N() * u) +
                m.q().dot(x) + m.r().dot(u);
    out.xs.push_back(m.A() * x + m.B() * u + m.c());
  }
  const VectorX& x = out.xs.back();
  out.cost += 0.5 * x.dot(mT.Q() * x) + mT.q().dot(x);
  return out;
}

TEST(SolverDDP, LQRSolvedInOneIterationMatchesRiccati) {
  auto pb = randomLQRProblem(7, 6, 3, 20);
  solvers::SolverDDP ddp(pb);
  auto rec = std::make_shared<RecordingCallback>();
  ddp.setCallbacks({rec});
  ASSERT_TRUE(ddp.solve({}, {}, 100, true, 0.0));
  EXPECT_TRUE(ddp.converged());
  EXPECT_EQ(ddp.iter(), 1);
  EXPECT_LT(ddp.stop(), 1e-9);
  EXPECT_EQ(ddp.gapNorm(), 0.0);

  const Riccati ref = riccati(*pb);
  for (int k = 0; k < pb->T(); ++k) {
    expectMatrixNear(ddp.K()[k], ref.K[k], 1e-9 * (1.0 + scaleOf(ref.K[k])),
                     "K at knot " + std::to_string(k));
    expectMatrixNear(ddp.us()[k], ref.us[k], 1e-9 * (1.0 + scaleOf(ref.us[k])),
                     "u at knot " + std::to_string(k));
  }
  for (int k = 0; k <= pb->T(); ++k)
    expectMatrixNear(ddp.xs()[k], ref.xs[k], 1e-9 * (1.0 + scaleOf(ref.xs[k])),
                     "x at knot " + std::to_string(k));
  EXPECT_NEAR(ddp.cost(), ref.cost, 1e-9 * (1.0 + std::abs(ref.cost)));

  // One iteration, one trial (α = 1), whose model reduction is the actual one.
  ASSERT_EQ(rec->iterations.size(), 1u);
  const auto& it = rec->iterations[0];
  ASSERT_EQ(it.trials.size(), 1u);
  EXPECT_TRUE(it.trials[0].accepted);
  EXPECT_EQ(it.trials[0].alpha, 1.0);
  EXPECT_GT(it.trials[0].actual, 0.0);
  EXPECT_NEAR(it.trials[0].expected, it.trials[0].actual, 1e-9 * std::abs(it.trials[0].actual));
  EXPECT_EQ(rec->backwardPasses, 2);  // the second one only confirms convergence
}

TEST(SolverDDP, LQRExpectedReductionExactForEveryStep) {
  auto pb = randomLQRProblem(11, 6, 3, 20);
  solvers::SolverDDP ddp(pb);
  ddp.setCandidate({}, {}, true);
  ddp.setReg(0.0);
  ASSERT_TRUE(ddp.computeDirection());
  for (double alpha : {1.0, 0.5, 0.25, 0.1}) {
    const double c = ddp.forwardPass(alpha);
    const double actual = ddp.cost() - c;
    EXPECT_NEAR(ddp.expectedReduction(alpha), actual, 1e-9 * std::abs(actual)) << alpha;
  }
}

TEST(SolverDDP, UnicycleDerivativesMatchFiniteDifferences) {
  ActionModelUnicycle m(Vector3(1.0, 1.0, M_PI / 2));
  auto d = m.createData();
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX x = randomVector(rng, 3, 2.0), u = randomVector(rng, 2, 2.0);
    m.calc(*d, x, u);
    m.calcDiff(*d, x, u);
    auto f = [&](const VectorX& xx, const VectorX& uu) {
      auto dd = m.createData();
      m.calc(*dd, xx, uu);
      return dd;
    };
    const MatrixX Fx = fdVector(x, h, [&](const VectorX& xx) { return VectorX(f(xx, u)->xnext); });
    const MatrixX Fu = fdVector(u, h, [&](const VectorX& uu) { return VectorX(f(x, uu)->xnext); });
    const MatrixX Lx = fdVector(x, h, [&](const VectorX& xx) {
      return VectorX::Constant(1, f(xx, u)->cost);
    });
    const MatrixX Lu = fdVector(u, h, [&](const VectorX& uu) {
      return VectorX::Constant(1, f(x, uu)->cost);
    });
    auto grads = [&](const VectorX& xx, const VectorX& uu) {
      auto dd = f(xx, uu);
      m.calcDiff(*dd, xx, uu);
      VectorX g(5);
      g << dd->Lx, dd->Lu;
      return g;
    };
    const MatrixX Hx = fdVector(x, h, [&](const VectorX& xx) { return grads(xx, u); });
    const MatrixX Hu = fdVector(u, h, [&](const VectorX& uu) { return grads(x, uu); });
    const double tol = fdTolerance(h, 10.0);
    expectMatrixNear(d->Fx, Fx, tol, "Fx");
    expectMatrixNear(d->Fu, Fu, tol, "Fu");
    expectMatrixNear(d->Lx.transpose(), Lx, tol, "Lx");
    expectMatrixNear(d->Lu.transpose(), Lu, tol, "Lu");
    expectMatrixNear(d->Lxx, Hx.topRows(3), tol, "Lxx");
    expectMatrixNear(d->Lxu, Hu.topRows(3), tol, "Lxu");
    expectMatrixNear(d->Luu, Hu.bottomRows(2), tol, "Luu");
    // Terminal.
    m.calc(*d, x);
    m.calcDiff(*d, x);
    auto ft = [&](const VectorX& xx) {
      auto dd = m.createData();
      m.calc(*dd, xx);
      m.calcDiff(*dd, xx);
      return dd;
    };
    expectMatrixNear(d->Lx.transpose(),
                     fdVector(x, h, [&](const VectorX& xx) {
                       return VectorX::Constant(1, ft(xx)->cost);
                     }),
                     fdTolerance(h, 100.0), "terminal Lx");
    expectMatrixNear(d->Lxx, fdVector(x, h, [&](const VectorX& xx) { return VectorX(ft(xx)->Lx); }),
                     fdTolerance(h, 100.0), "terminal Lxx");
  }
}

TEST(SolverDDP, AcceptedStepsNeverIncreaseTheCostOnTheUnicycle) {
  auto pb = unicycleProblem(30);
  solvers::SolverDDP ddp(pb);
  auto rec = std::make_shared<RecordingCallback>();
  ddp.setCallbacks({rec});
  ASSERT_TRUE(ddp.solve({}, {}, 200, true, 1e-9));
  EXPECT_GT(ddp.iter(), 2);  // a genuinely nonlinear problem
  double prev = rec->iterations.front().cost;
  for (const auto& it : rec->iterations) {
    EXPECT_EQ(it.cost, prev);
    for (const auto& t : it.trials) {
      if (!t.accepted) continue;
      EXPECT_LE(t.cost, it.cost);
      EXPECT_GE(t.actual, 0.0);
    }
    EXPECT_LE(it.costAfter, it.cost);
    prev = it.costAfter;
  }
  EXPECT_NEAR(ddp.xs().back()[0], 1.0, 0.05);
  EXPECT_NEAR(ddp.xs().back()[1], 1.0, 0.05);
}

TEST(SolverDDP, VerboseCallbackPrintsATable) {
  auto pb = unicycleProblem(20);
  solvers::SolverDDP ddp(pb);
  std::ostringstream os;
  ddp.setCallbacks({std::make_shared<solvers::CallbackVerbose>(os)});
  ASSERT_TRUE(ddp.solve({}, {}, 100, true, 1e-9));
  const std::string s = os.str();
  EXPECT_NE(s.find("iter"), std::string::npos);
  EXPECT_NE(s.find("||ffeas||"), std::string::npos);
  EXPECT_NE(s.find("preg"), std::string::npos);
  int lines = 0;
  for (char c : s) lines += c == '\n';
  EXPECT_GE(lines, ddp.iter() + 2);
}

TEST(SolverDDP, VerboseTableRowsDescribeTheIterateAfterTheStep) {
  // Row `init` holds the guess's cost and gaps; row i the cost and gaps after iteration i, beside
  // the stop criterion of the backward pass that started it (the definitions of callback.hpp).
  auto pb = unicycleProblem(20);
  solvers::SolverFDDP fddp(pb);
  std::ostringstream os;
  std::vector<solvers::IterationTrace> traces;
  struct Keep : solvers::Callback {
    std::vector<solvers::IterationTrace>* out;
    void afterIteration(const solvers::SolverDDP&, const solvers::IterationTrace& t) override { out->push_back(t); }
  };
  auto keep = std::make_shared<Keep>();
  keep->out = &traces;
  fddp.setCallbacks({std::make_shared<solvers::CallbackVerbose>(os, 6), keep});
  std::vector<VectorX> xs(21, VectorX::Zero(3));
  xs[0] = pb->x0();
  for (std::size_t i = 1; i < xs.size(); ++i) xs[i] << 0.3, -0.2, 0.1;  // an infeasible guess
  ASSERT_TRUE(fddp.solve(xs, {}, 100, false, 1e-9));
  ASSERT_GE(traces.size(), 2u);
  std::istringstream in(os.str());
  std::string line;
  std::map<std::string, std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<std::string> cells;
    for (std::string c; ls >> c;) cells.push_back(c);
    if (!cells.empty() && cells[0] != "iter") rows[cells[0]] = cells;
  }
  ASSERT_TRUE(rows.count("init"));
  EXPECT_NEAR(std::stod(rows["init"][1]), traces[0].cost, 1e-5 * std::abs(traces[0].cost));
  EXPECT_GT(traces[0].gapNorm, 0.1);
  EXPECT_NEAR(std::stod(rows["init"][2]), traces[0].gapNorm, 1e-5 * traces[0].gapNorm);
  for (const auto& t : traces) {
    const auto& r = rows.at(std::to_string(t.iter));
    ASSERT_EQ(r.size(), 10u) << "row " << t.iter;
    EXPECT_NEAR(std::stod(r[1]), t.costAfter, 1e-5 * std::abs(t.costAfter) + 1e-12) << t.iter;
    EXPECT_NEAR(std::stod(r[2]), t.stop, 1e-5 * std::abs(t.stop) + 1e-12) << t.iter;
    EXPECT_NEAR(std::stod(r[7]), t.gapNormAfter, 1e-5 * t.gapNormAfter + 1e-300) << t.iter;
  }
}

// An iteration whose every rollout diverged: the trial's cost and actual reduction are NaN, and the
// table prints "-" for them (never "nan"), its row keeping its ten cells.
TEST(SolverDDP, VerboseTablePrintsADashForARolloutThatDiverged) {
  auto pb = unicycleProblem(20);
  solvers::SolverDDP ddp(pb);
  std::ostringstream os;
  solvers::CallbackVerbose verbose(os);
  solvers::IterationTrace t;
  t.iter = 3;
  t.cost = t.costAfter = 2.5;
  t.stop = 0.1;
  t.d1 = -0.2;
  t.reg = 1e-3;
  t.accepted = false;
  solvers::LineSearchTrial trial;
  trial.alpha = 1.0 / 1024;
  trial.cost = std::numeric_limits<double>::quiet_NaN();
  trial.expected = 1e-4;
  trial.actual = t.cost - trial.cost;
  t.trials.push_back(trial);
  verbose.afterIteration(ddp, t);
  const std::string s = os.str();
  EXPECT_EQ(s.find("nan"), std::string::npos) << s;
  std::istringstream ls(s);
  std::vector<std::string> cells;
  for (std::string c; ls >> c;) cells.push_back(c);
  ASSERT_EQ(cells.size(), 10u) << s;  // iter 3 is not a header row
  EXPECT_EQ(cells[0], "3");
  EXPECT_EQ(cells[6], "none");
  EXPECT_NEAR(std::stod(cells[8]), 1e-4, 1e-9);
  EXPECT_EQ(cells[9], "-");
}

TEST(SolverDDP, NotPositiveDefiniteQuuRaisesRegularisationWithoutThrowing) {
  // R = −I makes Quu indefinite at zero regularisation; the backward pass must report it.
  auto pb = randomLQRProblem(5, 3, 2, 5);
  for (auto& m : pb->runningModels())
    static_cast<ActionModelLQR&>(*m).setR(-10.0 * MatrixX::Identity(2, 2));
  solvers::SolverDDP ddp(pb);
  ddp.setCandidate({}, {}, true);
  ddp.setReg(0.0);
  ddp.calcDerivatives();
  EXPECT_FALSE(ddp.backwardPass());
  EXPECT_TRUE(ddp.computeDirection());  // succeeds once reg is large enough
  EXPECT_GT(ddp.reg(), 0.0);
  EXPECT_GT(ddp.trace().backwardFailures, 0);
}

// A NaN or inf anywhere in one knot's second derivatives (here in Lxx of knot 2, on a feasible
// trajectory where the gap term multiplies Vxx by zeros) must fail the backward pass, not flow
// into the gains: the value-gradient check relies on 0 · NaN = NaN.
TEST(SolverDDP, NonFiniteHessianFailsTheBackwardPass) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    for (const auto& [i, j] : {std::pair{0, 0}, std::pair{1, 2}}) {  // diagonal, off-diagonal
      auto pb = randomLQRProblem(9, 3, 2, 5);
      solvers::SolverDDP ddp(pb);
      ddp.setCandidate({}, {}, true);
      ddp.calcDerivatives();
      ASSERT_TRUE(ddp.backwardPass());
      pb->runningDatas()[2]->Lxx(i, j) = bad;
      EXPECT_FALSE(ddp.backwardPass()) << bad << " at Lxx(" << i << ", " << j << ")";
    }
  }
}

}  // namespace
}  // namespace mcop::test

namespace mcop::test {
namespace {
TEST(SolverDiagnostics, FirstNonFiniteValueIsLocated) {
  auto pb = unicycleProblem(20);
  solvers::SolverFDDP fddp(pb);
  std::vector<VectorX> xs(21, VectorX::Zero(3));
  fddp.setCandidate(xs, {}, false);
  fddp.calcDerivatives();
  EXPECT_FALSE(solvers::findNonFinite(fddp).has_value());
  xs[7][1] = std::numeric_limits<double>::quiet_NaN();
  xs[9][0] = std::numeric_limits<double>::infinity();
  fddp.setCandidate(xs, {}, false);
  const auto bad = solvers::findNonFinite(fddp);
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->knot, 7);
  EXPECT_EQ(bad->quantity, "state");
  EXPECT_EQ(bad->what, "NaN");
  EXPECT_NE(bad->describe().find("knot 7: state is not finite (NaN)"), std::string::npos);
  std::vector<VectorX> us(20, VectorX::Zero(2));
  us[3][0] = -std::numeric_limits<double>::infinity();
  fddp.setCandidate({}, us, true);  // the rollout of an infinite control
  const auto badU = solvers::findNonFinite(fddp);
  ASSERT_TRUE(badU.has_value());
  EXPECT_LE(badU->knot, 4);
  EXPECT_NE(solvers::whyNotConverged(fddp, 10).find("not finite"), std::string::npos);
}
}  // namespace
}  // namespace mcop::test
