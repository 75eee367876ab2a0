// Rigid-body dynamics benchmarks of mcop, set beside Pinocchio 3.7.0's figures on this machine
// class (../shared/ANCHORS.md), with a plain-Eigen calibration kernel that measures how fast this
// machine is today compared with the one the anchors were measured on. See README.md.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mcop/algorithms/aba.hpp"
#include "mcop/algorithms/aba_derivatives.hpp"
#include "mcop/algorithms/crba.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/algorithms/rnea.hpp"
#include "mcop/algorithms/rnea_derivatives.hpp"
#include "mcop/contact/contact_dynamics.hpp"
#include "mcop/problem/problem.hpp"
#include "mcop/solvers/fddp.hpp"
#include "mcop/multibody/configuration.hpp"
#include "mcop/multibody/data.hpp"
#include "mcop/multibody/model.hpp"
#include "mcop/multibody/urdf.hpp"

namespace {

namespace fs = std::filesystem;
using mcop::Data;
using mcop::MatrixX;
using mcop::Model;
using mcop::VectorX;

// ---- anchors ----------------------------------------------------------------------------------

// Pinocchio 3.7.0, µs per call, on this project's machine class (AMD EPYC VM, 2.1 GHz, GCC 12.2,
// Eigen 3.4.0, default Release flags, no -march=native), copied from ../shared/ANCHORS.md
// ("Rigid-body dynamics" table; free-flyer root for solo12 and talos_reduced). Only the robots of
// ../shared have anchors; the project's own assets have none.
constexpr double kTalosScale = 25.0 / 32.5;
const std::map<std::string, std::map<std::string, double>> kPinocchioMicros = {
    {"FK_q", {{"talos_reduced", 1.37}, {"solo12", 0.58}}},
    {"FK_qva", {{"talos_reduced", 2.95}, {"solo12", 1.12}}},
    {"RNEA", {{"talos_reduced", 4.11}, {"solo12", 1.62}}},
    {"CRBA", {{"talos_reduced", 2.64}, {"solo12", 0.99}}},
    {"ABA", {{"talos_reduced", 9.43}, {"solo12", 3.90}}},
    {"Minv", {{"talos_reduced", 8.68}, {"solo12", 3.13}}},
    {"RNEA_derivatives", {{"talos_reduced", 16.40}, {"solo12", 6.29}}},
    {"ABA_derivatives", {{"talos_reduced", 34.81}, {"solo12", 10.05}}},
    // Contacts: two 6D soles (talos), four 3D feet in LOCAL_WORLD_ALIGNED (solo12).
    // The forward dynamics' anchor is the faster of Pinocchio's two contact solvers (ANCHORS.md,
    // below its first table): constraintDynamics, 16.2 and 7.5 µs (its KKT route reads 22.07 and
    // 10.08). The derivatives' anchor is the KKT route's, the only one measured.
    {"ContactDynamics", {{"talos_reduced", 16.2}, {"solo12", 7.5}}},
    {"ContactDynamics_derivatives", {{"talos_reduced", 70.0}, {"solo12", 25.1}}},
    // Crocoddyl 3.0.1 FDDP on the kinova arm reach (ANCHORS.md, "Optimal control"), ms → µs.
    // Crocoddyl's gaits (ANCHORS.md): HyQ and solo12 from the "Optimal control" table (taken with
    // the calibration kernel at 25 µs, as the others); Talos (talos_reduced) only in the "Walking"
    // table, taken when the kernel read 29–36 µs: scaled by kTalosScale = 25 / 32.5 to the same
    // machine speed. The forward pass anchors are Crocoddyl's α = 1 rollouts.
    {"OCP_calc", {{"kinova_reach", 203.0}, {"hyq_walk", 1340.0}, {"solo12_walk", 1430.0}, {"talos_walk", 2218.0 * kTalosScale}}},
    {"OCP_calcDiff", {{"kinova_reach", 550.0}, {"hyq_walk", 5160.0}, {"solo12_walk", 5730.0}, {"talos_walk", 11988.0 * kTalosScale}}},
    {"OCP_backwardPass", {{"kinova_reach", 264.0}, {"hyq_walk", 2390.0}, {"solo12_walk", 2420.0}, {"talos_walk", 11507.0 * kTalosScale}}},
    {"OCP_forwardPass", {{"kinova_reach", 233.0}, {"hyq_walk", 1380.0}, {"solo12_walk", 1420.0}, {"talos_walk", 2504.0 * kTalosScale}}},
    {"OCP_iteration", {{"kinova_reach", 1430.0}, {"hyq_walk", 12670.0}, {"solo12_walk", 13390.0}, {"talos_walk", 27234.0 * kTalosScale}}},
    {"OCP_solve_per_iteration", {{"kinova_reach", 1580.0}, {"hyq_walk", 12600.0}, {"solo12_walk", 14000.0},
                                 {"talos_walk", 27700.0 * kTalosScale}}},
};

// The plain-Eigen Gauss–Newton backward pass of one knot, ndx 36, nu 12, default flags (SSE2):
// 25 µs on the anchors' machine (../shared/ANCHORS.md, "The physical limit, for scale").
constexpr double kCalibrationAnchorMicros = 25.0;
constexpr const char* kCalibrationName = "Calibration/backward_pass_knot_36x12";

// ---- robots and their random states -----------------------------------------------------------

constexpr int kStates = 1000;  // states cycled through inside each timing loop (as Pinocchio)

struct State {
  VectorX q, v, a, tau;
};

struct Robot {
  std::string name;
  Model model;
  std::vector<State> states;
  std::vector<mcop::RigidContact> contacts;  ///< empty: no contact benchmarks
};

// Random states as Pinocchio's benchmark draws them: q = randomConfiguration, v, a, τ uniform in
// [−1, 1], from a seeded generator so every run times the same inputs.
std::vector<State> randomStates(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto randomTangent = [&] {
    VectorX x(model.nv);
    for (int i = 0; i < model.nv; ++i) x[i] = unit(rng);
    return x;
  };
  std::vector<State> states(kStates);
  for (State& s : states) {
    s.q = mcop::randomConfiguration(model, rng);
    s.v = randomTangent();
    s.a = randomTangent();
    s.tau = randomTangent();
  }
  return states;
}

std::unique_ptr<Robot> loadRobot(const std::string& name, const fs::path& urdf,
                                 mcop::RootJoint root) {
  mcop::UrdfOptions options;
  options.root = root;
  // Mesh URIs of the shared descriptions read package://example-robot-data/robots/...
  options.packages["example-robot-data"] = MCOP_SHARED_DIR;
  std::vector<std::string> warnings;  // unresolved meshes do not matter here
  auto robot = std::make_unique<Robot>();
  robot->name = name;
  robot->model = mcop::buildModelFromUrdf(urdf.string(), options, &warnings);
  robot->states = randomStates(robot->model, 20240601u);
  return robot;
}

void addContacts(Robot& r, const std::vector<std::string>& frames, mcop::ContactType type) {
  for (const std::string& f : frames) r.contacts.push_back(mcop::makeContact(r.model, f, type));
}

// ---- the dynamics benchmarks ------------------------------------------------------------------

// Times `call(data, state)` over the pregenerated states, one state per iteration.
template <class Call>
void cycleStates(benchmark::State& st, const Robot& robot, Call call) {
  Data data(robot.model);
  std::size_t i = 0;
  for (auto _ : st) {
    call(data, robot.states[i]);
    benchmark::ClobberMemory();
    if (++i == robot.states.size()) i = 0;
  }
}

void registerDynamics(const Robot& r) {
  const Robot* p = &r;
  auto reg = [&](const std::string& algo, auto call) {
    benchmark::RegisterBenchmark((algo + "/" + r.name).c_str(),
                                 [p, call](benchmark::State& st) { cycleStates(st, *p, call); })
        ->Unit(benchmark::kMicrosecond);
  };
  const Model& m = r.model;
  reg("FK_q", [&m](Data& d, const State& s) {
    mcop::forwardKinematics(m, d, s.q);
    benchmark::DoNotOptimize(d.oMi.back());
  });
  reg("FK_qva", [&m](Data& d, const State& s) {
    mcop::forwardKinematics(m, d, s.q, s.v, s.a);
    benchmark::DoNotOptimize(d.oMi.back());
    benchmark::DoNotOptimize(d.a.back());
  });
  reg("RNEA", [&m](Data& d, const State& s) {
    benchmark::DoNotOptimize(mcop::rnea(m, d, s.q, s.v, s.a).data());
  });
  reg("CRBA", [&m](Data& d, const State& s) {
    benchmark::DoNotOptimize(mcop::crba(m, d, s.q).data());
  });
  reg("ABA", [&m](Data& d, const State& s) {
    benchmark::DoNotOptimize(mcop::aba(m, d, s.q, s.v, s.tau).data());
  });
  reg("Minv", [&m](Data& d, const State& s) {
    benchmark::DoNotOptimize(mcop::computeMinverse(m, d, s.q).data());
  });
  reg("RNEA_derivatives", [&m](Data& d, const State& s) {
    mcop::computeRNEADerivatives(m, d, s.q, s.v, s.a);
    benchmark::DoNotOptimize(d.dtau_dq.data());
    benchmark::DoNotOptimize(d.dtau_dv.data());
  });
  reg("ABA_derivatives", [&m](Data& d, const State& s) {
    mcop::computeABADerivatives(m, d, s.q, s.v, s.tau);
    benchmark::DoNotOptimize(d.ddq_dq.data());
    benchmark::DoNotOptimize(d.ddq_dv.data());
    benchmark::DoNotOptimize(d.ddq_dtau.data());
  });
  if (r.contacts.empty()) return;
  // KKT contact dynamics (and, second, the dynamics followed by all its derivatives, as the
  // anchors' "constrained dynamics + derivatives"). The ContactData lives with the closure.
  const auto* contacts = &r.contacts;
  auto cdata = std::make_shared<mcop::ContactData>(m, r.contacts);
  reg("ContactDynamics", [&m, contacts, cdata](Data& d, const State& s) {
    mcop::contactDynamics(m, d, *contacts, *cdata, s.q, s.v, s.tau);
    benchmark::DoNotOptimize(cdata->lambda.data());
  });
  reg("ContactDynamics_derivatives", [&m, contacts, cdata](Data& d, const State& s) {
    mcop::contactDynamics(m, d, *contacts, *cdata, s.q, s.v, s.tau);
    mcop::contactDynamicsDerivatives(m, d, *contacts, *cdata, s.q, s.v, s.tau);
    benchmark::DoNotOptimize(cdata->ddq_dq.data());
    benchmark::DoNotOptimize(cdata->dlambda_dq.data());
  });
}

// ---- optimal control: one FDDP iteration and its parts ---------------------------------------

// The problem file's initial guess, then: calc / calcDiff of the whole problem, one backward pass,
// one forward pass at α = 1, one full iteration (computeDirection + tryStep), and a full solve
// reported per iteration (manual time = solve time / iterations).
/// Knots T of each OCP problem registered (for the backward pass per knot in the summary).
std::map<std::string, int>& ocpKnots() {
  static std::map<std::string, int> m;
  return m;
}

void registerOcp(const std::string& name, const std::string& file) {
  auto built = std::make_shared<mcop::problem::BuiltProblem>(mcop::problem::loadProblem(file));
  auto solver = std::make_shared<mcop::solvers::SolverFDDP>(built->problem);
  const bool feasible = built->solver.initialGuess == "rollout";
  auto start = [built, solver, feasible] {
    built->problem->setThreads(1);
    solver->setCandidate(built->xs0, built->us0, feasible);
    solver->setReg(built->solver.regularization);
  };
  ocpKnots()[name] = built->problem->T();
  // The forward pass is timed at the first step of the line search whose rollout stays finite
  // (α = 1, ½, ¼, …): the kinova reach's α = 1 rollout from its guess diverges (1e176, NaN from
  // knot 46), which is no forward pass to time. The counter `alpha` says which α it was.
  start();
  solver->computeDirection();
  double alpha = 1.0;
  const auto finite = [&] {
    if (!std::isfinite(solver->forwardPass(alpha))) return false;
    for (const auto& x : solver->xsTry())
      if (!x.allFinite()) return false;
    return true;
  };
  while (alpha > 1e-3 && !finite()) alpha *= 0.5;
  auto reg = [&](const std::string& algo, auto body) {
    benchmark::RegisterBenchmark((algo + "/" + name).c_str(), body)->Unit(benchmark::kMicrosecond);
  };
  reg("OCP_calc", [built, start](benchmark::State& st) {
    start();
    for (auto _ : st) benchmark::DoNotOptimize(built->problem->calc(built->xs0, built->us0));
  });
  // calcDiff and one iteration with the knots on `threads` threads (start() resets to 1)
  const auto calcDiffOn = [built, start](int threads) {
    return [built, start, threads](benchmark::State& st) {
      start();
      built->problem->setThreads(threads);
      built->problem->calc(built->xs0, built->us0);
      for (auto _ : st) built->problem->calcDiff(built->xs0, built->us0);
      built->problem->setThreads(1);
    };
  };
  const auto iterationOn = [built, solver, start, alpha](int threads) {
    return [built, solver, start, alpha, threads](benchmark::State& st) {
      for (auto _ : st) {
        st.PauseTiming();
        start();
        built->problem->setThreads(threads);
        st.ResumeTiming();
        solver->computeDirection();
        benchmark::DoNotOptimize(solver->tryStep(alpha));
      }
      built->problem->setThreads(1);
      st.counters["alpha"] = alpha;
    };
  };
  reg("OCP_calcDiff", calcDiffOn(1));
  reg("OCP_backwardPass", [solver, start](benchmark::State& st) {
    start();
    solver->calcDerivatives();
    for (auto _ : st) benchmark::DoNotOptimize(solver->backwardPass());
  });
  reg("OCP_forwardPass", [solver, start, alpha](benchmark::State& st) {
    start();
    solver->computeDirection();
    for (auto _ : st) benchmark::DoNotOptimize(solver->forwardPass(alpha));
    st.counters["alpha"] = alpha;
  });
  reg("OCP_iteration", iterationOn(1));
  // The knots on 1 and 2 threads (OpenMP, ShootingProblem::setThreads): wall-clock time, the only
  // one that shows a speed-up (the CPU time of the timing thread leaves out the other's work).
  if (mcop::ocp::ShootingProblem::parallelAvailable())
    for (int threads : {1, 2}) {
      const std::string t = "_threads" + std::to_string(threads);
      benchmark::RegisterBenchmark(("OCP_calcDiff" + t + "/" + name).c_str(), calcDiffOn(threads))
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("OCP_iteration" + t + "/" + name).c_str(), iterationOn(threads))
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
    }
  benchmark::RegisterBenchmark(("OCP_solve_per_iteration/" + name).c_str(),
                               [built, solver, feasible](benchmark::State& st) {
                                 int iters = 0;
                                 for (auto _ : st) {
                                   const auto t0 = std::chrono::steady_clock::now();
                                   solver->solve(built->xs0, built->us0,
                                                 built->solver.maxIterations, feasible,
                                                 built->solver.regularization);
                                   const double s = std::chrono::duration<double>(
                                                        std::chrono::steady_clock::now() - t0)
                                                        .count();
                                   iters = std::max(1, solver->iter());
                                   st.SetIterationTime(s / iters);
                                 }
                                 st.counters["iterations"] = iters;
                               })
      ->UseManualTime()
      ->Unit(benchmark::kMicrosecond);
}

// ---- the calibration kernel -------------------------------------------------------------------

// One knot of a Gauss–Newton (DDP) backward pass in plain Eigen, dynamic sizes, preallocated,
// noalias products. Given the next knot's value function (Vx', Vxx') and this knot's dynamics
// and cost derivatives (Fx, Fu, Lx, Lu, Lxx, Lxu, Luu):
//   Qx = Lx + Fxᵀ Vx'            Qu = Lu + Fuᵀ Vx'
//   Qxx = Lxx + Fxᵀ Vxx' Fx      Qxu = Lxu + Fxᵀ Vxx' Fu      Quu = Luu + Fuᵀ Vxx' Fu
//   Quu = L Lᵀ (Cholesky),  k = −Quu⁻¹ Qu,  K = −Quu⁻¹ Qxuᵀ
//   Vx  = Qx + Kᵀ Quu k + Kᵀ Qu + Qxu k
//   Vxx = Qxx + Kᵀ Quu K + Kᵀ Qxuᵀ + Qxu K, then symmetrised.
// (Mastalli et al. 2020, eqs. 5–7, with the notes' signs k = −Quu⁻¹Qu.)
struct KnotInputs {
  MatrixX Fx, Fu, Lxx, Luu, Lxu;
  VectorX Lx, Lu;
};

class BackwardPassKnot {
 public:
  BackwardPassKnot(int ndx, int nu)
      : Qxx(ndx, ndx), Qxu(ndx, nu), Quu(nu, nu), Qx(ndx), Qu(nu), k(nu), K(nu, ndx),
        Vx(ndx), Vxx(ndx, ndx), FxTV(ndx, ndx), FuTV(nu, ndx), QuuK(nu, ndx), Quuk(nu),
        VxxT(ndx, ndx), llt(nu) {}

  void run(const KnotInputs& in, const VectorX& Vx1, const MatrixX& Vxx1) {
    Qx = in.Lx;
    Qx.noalias() += in.Fx.transpose() * Vx1;
    Qu = in.Lu;
    Qu.noalias() += in.Fu.transpose() * Vx1;
    FxTV.noalias() = in.Fx.transpose() * Vxx1;
    FuTV.noalias() = in.Fu.transpose() * Vxx1;
    Qxx = in.Lxx;
    Qxx.noalias() += FxTV * in.Fx;
    Qxu = in.Lxu;
    Qxu.noalias() += FxTV * in.Fu;
    Quu = in.Luu;
    Quu.noalias() += FuTV * in.Fu;

    llt.compute(Quu);
    k = -Qu;
    llt.solveInPlace(k);
    K = -Qxu.transpose();
    llt.solveInPlace(K);

    Quuk.noalias() = Quu * k;
    QuuK.noalias() = Quu * K;
    Vx = Qx;
    Vx.noalias() += K.transpose() * Quuk;
    Vx.noalias() += K.transpose() * Qu;
    Vx.noalias() += Qxu * k;
    Vxx = Qxx;
    Vxx.noalias() += K.transpose() * QuuK;
    Vxx.noalias() += K.transpose() * Qxu.transpose();
    Vxx.noalias() += Qxu * K;
    VxxT = Vxx.transpose();
    Vxx += VxxT;
    Vxx *= 0.5;
  }

  MatrixX Qxx, Qxu, Quu;
  VectorX Qx, Qu, k;
  MatrixX K;
  VectorX Vx;
  MatrixX Vxx;

 private:
  MatrixX FxTV, FuTV, QuuK;
  VectorX Quuk;
  MatrixX VxxT;
  Eigen::LLT<MatrixX> llt;
};

void BM_CalibrationBackwardPassKnot(benchmark::State& st) {
  constexpr int ndx = 36, nu = 12, knots = 8;  // cycle a few knots, as a real pass reads new data
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto random = [&](int r, int c) {
    MatrixX x(r, c);
    for (int j = 0; j < c; ++j)
      for (int i = 0; i < r; ++i) x(i, j) = unit(rng);
    return x;
  };
  auto spd = [&](int n) {  // well-conditioned symmetric positive definite
    const MatrixX A = random(n, n);
    return MatrixX(A * A.transpose() / n + MatrixX::Identity(n, n));
  };
  std::vector<KnotInputs> in(knots);
  for (KnotInputs& kn : in) {
    kn.Fx = MatrixX::Identity(ndx, ndx) + 0.01 * random(ndx, ndx);  // Euler step, dt 0.01
    kn.Fu = 0.01 * random(ndx, nu);
    kn.Lxx = spd(ndx);
    kn.Luu = spd(nu);
    kn.Lxu = 0.1 * random(ndx, nu);
    kn.Lx = random(ndx, 1);
    kn.Lu = random(nu, 1);
  }
  const MatrixX Vxx1 = spd(ndx);
  const VectorX Vx1 = random(ndx, 1);

  BackwardPassKnot knot(ndx, nu);
  std::size_t i = 0;
  for (auto _ : st) {
    knot.run(in[i], Vx1, Vxx1);
    benchmark::DoNotOptimize(knot.Vxx.data());
    benchmark::DoNotOptimize(knot.Vx.data());
    benchmark::DoNotOptimize(knot.K.data());
    benchmark::DoNotOptimize(knot.k.data());
    benchmark::ClobberMemory();
    if (++i == in.size()) i = 0;
  }
}

// ---- reporting --------------------------------------------------------------------------------

double toMicros(double t, benchmark::TimeUnit unit) {
  switch (unit) {
    case benchmark::kNanosecond: return t * 1e-3;
    case benchmark::kMicrosecond: return t;
    case benchmark::kMillisecond: return t * 1e3;
    case benchmark::kSecond: return t * 1e6;
  }
  return t;
}

// The console output as usual, and each benchmark's time per iteration (µs) kept for the
// summary: the "median" aggregate when repetitions were asked for, else the single run. CPU time
// by default: the machines are shared, and wall-clock time also counts the time other processes
// hold the core (compare the Time and CPU columns of the console output).
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  explicit CollectingReporter(bool realTime) : realTime_(realTime) {}

  struct Result {
    std::vector<double> runs;  // one per repetition
    double median = NAN;       // from the library's median aggregate, when present
  };

  void ReportRuns(const std::vector<Run>& reports) override {
    ConsoleReporter::ReportRuns(reports);
    for (const Run& r : reports) {
      if (r.error_occurred) continue;
      const std::string name = r.run_name.function_name;
      if (std::find(order_.begin(), order_.end(), name) == order_.end()) order_.push_back(name);
      if (r.run_type == Run::RT_Iteration) {
        results_[name].runs.push_back(toMicros(time(r), r.time_unit));
      } else if (r.aggregate_name == "median" && r.aggregate_unit == benchmark::kTime) {
        results_[name].median = toMicros(time(r), r.time_unit);
      }
    }
  }

  bool realTime() const { return realTime_; }
  const std::vector<std::string>& order() const { return order_; }
  /// µs per call, or NaN if the benchmark did not run.
  double micros(const std::string& name) const {
    const auto it = results_.find(name);
    if (it == results_.end()) return NAN;
    if (!std::isnan(it->second.median)) return it->second.median;
    if (it->second.runs.empty()) return NAN;
    std::vector<double> r = it->second.runs;
    std::sort(r.begin(), r.end());
    const std::size_t n = r.size();
    return n % 2 ? r[n / 2] : 0.5 * (r[n / 2 - 1] + r[n / 2]);
  }

 private:
  double time(const Run& r) const {
    // Manually timed runs (their names end in /manual_time) report the time they measured.
    if (realTime_ || r.run_name.time_type == "manual_time" || r.run_name.time_type == "real_time")
      return r.GetAdjustedRealTime();
    return r.GetAdjustedCPUTime();
  }

  bool realTime_;
  std::vector<std::string> order_;
  std::map<std::string, Result> results_;
};

// Pads to `width` columns, counting UTF-8 code points (µ, ÷, – are one column each).
std::string cell(const std::string& s, int width, bool left = false) {
  int cols = 0;
  for (unsigned char c : s) cols += (c & 0xC0) != 0x80;
  const std::string pad(static_cast<std::size_t>(std::max(0, width - cols)), ' ');
  return left ? s + pad : pad + s;
}

std::string number(double x, int decimals) {
  if (std::isnan(x)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

void printRow(const std::string& a, const std::string& b, const std::string& c,
              const std::string& d, const std::string& e) {
  std::printf("%s %s %s %s %s\n", cell(a, 38, true).c_str(), cell(b, 10).c_str(),
              cell(c, 13).c_str(), cell(d, 8).c_str(), cell(e, 10).c_str());
}

void printSummary(const CollectingReporter& rep, const std::string& robotSource) {
  std::printf("\n==== mcop against Pinocchio 3.7.0 (anchors: ../shared/ANCHORS.md) ====\n");
  std::printf("compiler, flags: %s\n", MCOP_CXX_FLAGS);
  std::printf("Eigen %d.%d.%d, SIMD: %s\n", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION,
              EIGEN_MINOR_VERSION, Eigen::SimdInstructionSetsInUse());
  std::printf("robots: %s\n", robotSource.c_str());
  std::printf("times: %s time per call (µs), median over repetitions when "
              "--benchmark_repetitions > 1\n\n",
              rep.realTime() ? "real (wall-clock)" : "CPU");

  const double calib = rep.micros(kCalibrationName);
  const double factor = calib / kCalibrationAnchorMicros;  // > 1: this machine is slower now
  printRow("benchmark", "mcop µs", "anchor µs", "ratio", "corrected");
  printRow("", "", "", "", "(÷ factor)");
  for (const std::string& name : rep.order()) {
    if (name == kCalibrationName) continue;
    const auto slash = name.find('/');
    const std::string algo = name.substr(0, slash);
    const std::string robot = slash == std::string::npos ? "" : name.substr(slash + 1);
    double anchor = NAN;
    if (const auto a = kPinocchioMicros.find(algo); a != kPinocchioMicros.end())
      if (const auto b = a->second.find(robot); b != a->second.end()) anchor = b->second;
    const double t = rep.micros(name);
    const double ratio = t / anchor;
    printRow(name, number(t, 3), number(anchor, 2), number(ratio, 2), number(ratio / factor, 2));
  }
  // The backward pass per knot against the plain-Eigen kernel of the same knot size class
  // (ANCHORS.md: the limit for ndx 36, nu 12 is that kernel, 25 µs there; ≈ 7 µs at peak flops).
  bool header = false;
  for (const auto& [problem, T] : ocpKnots()) {
    const double bw = rep.micros("OCP_backwardPass/" + problem);
    if (std::isnan(bw) || T <= 0) continue;
    if (!header) {
      std::printf("\nbackward pass per knot (µs) against the calibration kernel (one knot, ndx 36, nu 12):\n");
      header = true;
    }
    std::printf("  %-16s T = %3d: %8.2f µs per knot, kernel %6.2f µs: ratio %s\n", problem.c_str(), T, bw / T, calib,
                number(bw / T / calib, 2).c_str());
  }
  // The knots on 2 threads against 1 (both wall-clock): calcDiff and one whole FDDP iteration,
  // whose backward pass and line search stay sequential.
  header = false;
  for (const auto& [problem, T] : ocpKnots()) {
    const double d1 = rep.micros("OCP_calcDiff_threads1/" + problem), d2 = rep.micros("OCP_calcDiff_threads2/" + problem);
    const double i1 = rep.micros("OCP_iteration_threads1/" + problem), i2 = rep.micros("OCP_iteration_threads2/" + problem);
    if (std::isnan(d1) && std::isnan(i1)) continue;
    if (!header) {
      std::printf("\nknots on 2 threads (OpenMP) against 1, wall-clock (speed-up = 1 thread / 2 threads):\n");
      header = true;
    }
    std::printf("  %-16s calcDiff %9.1f → %9.1f µs: %s×   iteration %9.1f → %9.1f µs: %s×\n", problem.c_str(), d1, d2,
                number(d1 / d2, 2).c_str(), i1, i2, number(i1 / i2, 2).c_str());
  }
  if (std::isnan(calib)) {
    std::printf("\n%s did not run: no machine factor (run without a filter, or add\n"
                "|Calibration to the filter, to get one).\n",
                kCalibrationName);
  } else {
    printRow(kCalibrationName, number(calib, 3), number(kCalibrationAnchorMicros, 2),
             number(factor, 2), "(factor)");
    std::printf("\nmachine factor = calibration %.2f µs / anchor %.1f µs = %.3f "
                "(> 1: this machine is slower than the anchors'; corrected = ratio / factor)\n",
                calib, kCalibrationAnchorMicros, factor);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("mcop flags", MCOP_CXX_FLAGS);
  benchmark::Initialize(&argc, argv);
  // Our one flag: --mcop_time=cpu (default) | real, the time the summary table uses.
  bool realTime = false;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--mcop_time=real") {
      realTime = true;
    } else if (arg == "--mcop_time=cpu") {
      realTime = false;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  const fs::path shared = fs::path(MCOP_SHARED_DIR) / "robots";
  const fs::path assets = fs::path(MCOP_SOURCE_DIR) / "assets" / "robots";
  const bool useShared = fs::exists(shared);
  std::vector<std::unique_ptr<Robot>> robots;
  try {
    using mcop::RootJoint;
    if (useShared) {
      robots.push_back(loadRobot("solo12", shared / "solo_description/robots/solo12.urdf",
                                 RootJoint::Free));
      robots.push_back(loadRobot("talos_reduced",
                                 shared / "talos_data/robots/talos_reduced.urdf", RootJoint::Free));
    } else {
      robots.push_back(loadRobot("quadruped", assets / "quadruped.urdf", RootJoint::Free));
      robots.push_back(loadRobot("humanoid", assets / "humanoid.urdf", RootJoint::Free));
    }
    using mcop::ContactType;
    if (useShared) {
      addContacts(*robots[0], {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}, ContactType::Point3D);
      addContacts(*robots[1], {"left_sole_link", "right_sole_link"}, ContactType::Flat6D);
    } else {
      addContacts(*robots[0], {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}, ContactType::Point3D);
      addContacts(*robots[1], {"left_sole", "right_sole"}, ContactType::Flat6D);
    }
    robots.push_back(loadRobot("arm7", assets / "arm7.urdf", RootJoint::Fixed));
    robots.push_back(loadRobot("two_link_pendulum", assets / "two_link_pendulum.urdf",
                               RootJoint::Fixed));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dynamics: cannot load the robots: %s\n", e.what());
    return 1;
  }
  std::string robotSource =
      useShared ? "solo12, talos_reduced from " + shared.string() + "; arm7, two_link_pendulum from " +
                      assets.string()
                : "../shared/robots not found: quadruped, humanoid, arm7, two_link_pendulum from " +
                      assets.string() + " (no Pinocchio anchors for them)";
  for (const auto& r : robots)
    robotSource += "\n  " + r->name + ": nq " + std::to_string(r->model.nq) + ", nv " +
                   std::to_string(r->model.nv) + ", joints " + std::to_string(r->model.njoints - 1);

  for (const auto& r : robots) registerDynamics(*r);
  try {
    if (useShared) {
      const fs::path dir = fs::path(MCOP_SOURCE_DIR) / "tests/bench/problems";
      for (const char* p : {"kinova_reach", "hyq_walk", "solo12_walk", "talos_walk"})
        registerOcp(p, (dir / (std::string(p) + ".yaml")).string());
    } else
      registerOcp("arm_reach", (fs::path(MCOP_SOURCE_DIR) / "assets/problems/arm_reach.yaml").string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dynamics: cannot load the OCP problem: %s\n", e.what());
    return 1;
  }
  benchmark::RegisterBenchmark(kCalibrationName, BM_CalibrationBackwardPassKnot)
      ->Unit(benchmark::kMicrosecond);

  CollectingReporter reporter(realTime);
  const std::size_t ran = benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter, robotSource);
  benchmark::Shutdown();
  return ran > 0 ? 0 : 1;
}
