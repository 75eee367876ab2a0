// The knots of a shooting problem evaluated on several threads (ShootingProblem::setThreads,
// OpenMP): every number a solve produces is bit-identical to the single-threaded solve, because
// each knot is computed in its own data and the cost summed in knot order. Checked on lesson 11's
// trot (70 knots of 4, 2 and 0 contacts and landing impulses: the knots differ in cost, so the
// threads' shares differ) and lesson 12's humanoid walk (box-FDDP, 6D soles, centroidal momentum).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "mcop/error.hpp"
#include "mcop/ocp/action_lqr.hpp"
#include "mcop/ocp/shooting_problem.hpp"
#include "mcop/problem/lesson.hpp"
#include "mcop/solvers/callback.hpp"
#include "mcop/solvers/ddp.hpp"

namespace mcop::problem {
namespace {

namespace fs = std::filesystem;

bool same(const MatrixX& a, const MatrixX& b) {
  // bitwise: the same sizes and every entry equal (NaN would fail it, as it should)
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
}

struct Run {
  std::vector<VectorX> xs, us;
  std::vector<double> costs, stops;
  int iter = 0;
  double moved = 0.0;  // max_k ‖u_k − guess_k‖
  // the derivatives of the guess, every knot
  std::vector<MatrixX> Fx, Fu, Lxx, Luu;
  std::vector<VectorX> Lx, Lu;
};

Run solveWith(const std::string& file, int threads, int maxIter) {
  BuiltProblem b = loadProblem(file);
  b.problem->setThreads(threads);
  EXPECT_EQ(b.problem->threads(), threads);
  Run r;
  b.problem->calc(b.xs0, b.us0);
  b.problem->calcDiff(b.xs0, b.us0);
  for (const auto& d : b.problem->runningDatas()) {
    r.Fx.push_back(d->Fx);
    r.Fu.push_back(d->Fu);
    r.Lxx.push_back(d->Lxx);
    r.Luu.push_back(d->Luu);
    r.Lx.push_back(d->Lx);
    r.Lu.push_back(d->Lu);
  }
  auto solver = makeSolver(b);
  // the solve as the sandbox runs it, stopped after maxIter iterations (the humanoid takes its first
  // step at the 9th, once the regularisation has grown to 0.1); each iteration's cost and
  // stop criterion recorded
  struct Record : solvers::Callback {
    Run* r;
    explicit Record(Run* run) : r(run) {}
    void afterIteration(const solvers::SolverDDP& s, const solvers::IterationTrace& t) override {
      r->costs.push_back(s.cost());
      r->stops.push_back(t.stop);
    }
  };
  solver->setCallbacks({std::make_shared<Record>(&r)});
  solver->solve(b.xs0, b.us0, maxIter, b.solver.initialGuess == "rollout", b.solver.regularization);
  for (std::size_t k = 0; k < b.us0.size(); ++k) r.moved = std::max(r.moved, (solver->us()[k] - b.us0[k]).norm());
  r.iter = solver->iter();
  r.xs = solver->xs();
  r.us = solver->us();
  return r;
}

void expectIdentical(const std::string& file, int maxIter) {
  if (!ocp::ShootingProblem::parallelAvailable()) GTEST_SKIP() << "built without OpenMP (MCOP_OPENMP)";
  ASSERT_TRUE(fs::exists(file)) << file;
  const Run one = solveWith(file, 1, maxIter);
  const Run two = solveWith(file, 2, maxIter);
  ASSERT_EQ(one.iter, maxIter);
  ASSERT_EQ(two.iter, one.iter);
  for (std::size_t k = 0; k < one.Fx.size(); ++k) {
    EXPECT_TRUE(same(one.Fx[k], two.Fx[k])) << "Fx at knot " << k;
    EXPECT_TRUE(same(one.Fu[k], two.Fu[k])) << "Fu at knot " << k;
    EXPECT_TRUE(same(one.Lxx[k], two.Lxx[k])) << "Lxx at knot " << k;
    EXPECT_TRUE(same(one.Luu[k], two.Luu[k])) << "Luu at knot " << k;
    EXPECT_TRUE(same(one.Lx[k], two.Lx[k])) << "Lx at knot " << k;
    EXPECT_TRUE(same(one.Lu[k], two.Lu[k])) << "Lu at knot " << k;
  }
  ASSERT_EQ(one.costs.size(), two.costs.size());
  for (std::size_t i = 0; i < one.costs.size(); ++i) {
    EXPECT_EQ(one.costs[i], two.costs[i]) << "cost at iteration " << i;  // exact, not near
    EXPECT_EQ(one.stops[i], two.stops[i]) << "stop at iteration " << i;
  }
  for (std::size_t k = 0; k < one.xs.size(); ++k) EXPECT_TRUE(same(one.xs[k], two.xs[k])) << "x at knot " << k;
  for (std::size_t k = 0; k < one.us.size(); ++k) EXPECT_TRUE(same(one.us[k], two.us[k])) << "u at knot " << k;
  // and the solve moved: the iterates are not the guess (a test that compares two no-ops proves nothing)
  EXPECT_GT(one.moved, 1e-3);
  EXPECT_EQ(one.moved, two.moved);
}

TEST(ParallelKnots, TwoThreadsSolveTheTrotBitIdentically) {
  expectIdentical(std::string(MCOP_SOURCE_DIR) + "/lessons/11-quadruped-gaits/gait.yaml", 8);
}

TEST(ParallelKnots, TwoThreadsSolveTheHumanoidWalkBitIdentically) {
  expectIdentical(std::string(MCOP_SOURCE_DIR) + "/lessons/12-humanoid-walk/walk.yaml", 10);
}

// An LQR knot that throws at calc: the exception of the lowest such knot reaches the caller (as
// the serial loop's would), on the calling thread, and nothing terminates the process.
class ThrowingLqr : public ocp::ActionModelLQR {
 public:
  ThrowingLqr(int knot, bool throws) : ocp::ActionModelLQR(2, 1), knot_(knot), throws_(throws) {}
  using ocp::ActionModelLQR::calc;
  void calc(ocp::ActionData& d, RefConstVector x, RefConstVector u) const override {
    if (throws_) throw Error("knot " + std::to_string(knot_) + " failed");
    ocp::ActionModelLQR::calc(d, x, u);
  }

 private:
  int knot_;
  bool throws_;
};

TEST(ParallelKnots, AKnotThatThrowsIsReportedOnTheCallingThread) {
  std::vector<std::shared_ptr<ocp::ActionModel>> running;
  for (int k = 0; k < 40; ++k) running.push_back(std::make_shared<ThrowingLqr>(k, k == 13 || k == 31));
  ocp::ShootingProblem p(VectorX::Zero(2), running, std::make_shared<ocp::ActionModelLQR>(2, 1));
  std::vector<VectorX> xs(41, VectorX::Zero(2)), us(40, VectorX::Zero(1));
  for (int threads : {1, 2, 3}) {
    if (threads > 1 && !ocp::ShootingProblem::parallelAvailable()) continue;
    p.setThreads(threads);
    try {
      p.calc(xs, us);
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "knot 13 failed") << threads << " threads";
    }
  }
}

TEST(ParallelKnots, ThreadCountsAreChecked) {
  ocp::ShootingProblem p(VectorX::Zero(2), {std::make_shared<ocp::ActionModelLQR>(2, 1)},
                         std::make_shared<ocp::ActionModelLQR>(2, 1));
  EXPECT_EQ(p.threads(), 1);
  EXPECT_THROW(p.setThreads(0), Error);
  EXPECT_THROW(p.setThreads(-3), Error);
  EXPECT_THROW(p.setThreads(100000), Error);
  if (ocp::ShootingProblem::parallelAvailable()) {
    p.setThreads(2);
    EXPECT_EQ(p.threads(), 2);
  } else {
    EXPECT_THROW(p.setThreads(2), Error);
    EXPECT_EQ(p.threads(), 1);
  }
}

}  // namespace
}  // namespace mcop::problem
