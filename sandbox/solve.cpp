// `sandbox solve FILE.yaml [--json] [--max-iter N]`: solve a problem file (lib/problem) with the
// solver it names, printing the verbose iteration table; with --json the table goes to stderr and
// stdout holds exactly one JSON object.
#include <cstdlib>
#include <new>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "box2d_report.hpp"
#include "cli.hpp"
#include "mcop/error.hpp"
#include "mcop/problem/lesson.hpp"
#include "mcop/problem/problem.hpp"
#include "mcop/solvers/callback.hpp"
#include "mcop/solvers/diagnostics.hpp"
#include "mcop/solvers/ddp.hpp"
#include "mcop/solvers/box_fddp.hpp"
#include "mcop/solvers/fddp.hpp"

namespace sandbox {

namespace {

using nlohmann::json;

struct SolveResult {
  bool converged = false;
  int iterations = 0;
  double stop = 0.0;
  std::vector<Eigen::VectorXd> xs, us;
  std::optional<mcop::box2d::ProblemReplay> box2d;
  std::string failure;  ///< why it did not converge ("" when it did)
  bool finite = true;   ///< false: a NaN or ±∞ at badKnot in badQuantity
  int badKnot = -1;
  std::string badQuantity;
  int outerRounds = 0;  ///< augmented-Lagrangian rounds (formulation: single)
};

/// The one place that knows the solver classes (mcop/solvers).
SolveResult runSolver(const mcop::problem::BuiltProblem& b, int maxIter, std::ostream& table,
                      bool box2d) {
  const auto& opt = b.solver;
  std::unique_ptr<mcop::solvers::SolverDDP> solver = mcop::problem::makeSolver(b);  // + outer loop, measure
  solver->setThStop(opt.stop);
  solver->setCallbacks({std::make_shared<mcop::solvers::CallbackVerbose>(table)});
  const bool feasible = opt.initialGuess == "rollout";  // xs0 is the rollout of us0
  SolveResult r;
  r.converged = solver->solve(b.xs0, b.us0, maxIter, feasible, opt.regularization);
  if (!r.converged) {
    r.failure = mcop::solvers::whyNotConverged(*solver, maxIter);
    if (const auto bad = mcop::solvers::findNonFinite(*solver)) {
      r.finite = false;
      r.badKnot = bad->knot;
      r.badQuantity = bad->quantity;
    }
  }
  r.iterations = solver->iter();
  r.stop = solver->stop();
  r.outerRounds = solver->outerLoop() ? solver->outerLoop()->rounds() : 0;
  r.xs = solver->xs();
  r.us = solver->us();
  if (box2d) r.box2d = mcop::box2d::replayProblem(b, *solver);
  return r;
}

json toJson(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) a.push_back(v[k]);
  return a;
}

int parseMaxIter(const std::string& text) { return parseInteger(text, "--max-iter", 0, 100000); }

int solve(int argc, char** argv) {
  if (argc < 3 || argv[2][0] == '-')
    throw UsageError("usage: sandbox solve FILE.yaml [--json] [--max-iter N] [--threads N] [--box2d] [--expand]");
  const std::string path = argv[2];
  const Args args(argc, argv, 3, {"--max-iter", "--threads"}, {"--json", "--box2d", "--expand"});
  const bool asJson = args.has("--json");
  const bool box2d = args.has("--box2d");
  if (args.has("--expand")) {
    // The problem with its gait written out as phases: a valid problem file on stdout, no solve.
    try {
      std::cout << mcop::problem::problemYaml(mcop::problem::expandGait(mcop::problem::parseProblem(path)));
    } catch (const mcop::Error& e) {
      throw UsageError(path + ": " + e.what());
    }
    return 0;
  }

  mcop::problem::BuiltProblem b;
  try {
    b = mcop::problem::loadProblem(path);
  } catch (const mcop::Error& e) {
    throw UsageError(path + ": " + e.what());
  }
  if (box2d) {
    // refuse a model Box2D cannot mirror before solving (exit 2)
    try {
      (void)mcop::box2d::mirrorOptionsFor(b);
    } catch (const mcop::Error& e) {
      throw UsageError(path + ": --box2d: " + e.what());
    }
  }
  const int maxIter = args.value("--max-iter") ? parseMaxIter(*args.value("--max-iter"))
                                               : b.solver.maxIterations;
  if (const auto t = args.value("--threads")) {
    // the knots' calc and calcDiff on N threads (OpenMP); the solve is bit-identical to N = 1
    const int threads = parseInteger(*t, "--threads", 1, 256);
    try {
      b.problem->setThreads(threads);
    } catch (const mcop::Error& e) {
      throw UsageError(std::string("--threads: ") + e.what());
    }
  }
  if (parseOnly()) return 0;

  std::ostream& table = asJson ? std::cerr : std::cout;
  SolveResult r = runSolver(b, maxIter, table, box2d);
  if (r.box2d) printBox2D(std::cerr, *r.box2d);
  // Reported cost: Σ dt·ℓ(running) + ℓ(terminal) (running datas already hold dt·ℓ).
  const double cost = b.problem->calc(r.xs, r.us);

  json frames = json::object();
  for (const auto& f : b.outputFrames) {
    json list = json::array();
    for (const auto& p : mcop::problem::framePositions(*b.model, f, r.xs)) list.push_back(toJson(p));
    frames[f] = list;
  }
  if (asJson) {
    json out;
    out["converged"] = r.converged;
    out["iterations"] = r.iterations;
    out["cost"] = cost;
    out["stop"] = r.stop;
    out["formulation"] = b.spec.formulation.name;
    out["outer_rounds"] = r.outerRounds;
    out["consistency"] = mcop::problem::physicalConsistency(b, r.xs);
    json xs = json::array(), us = json::array();
    for (const auto& x : r.xs) xs.push_back(toJson(x));
    for (const auto& u : r.us) us.push_back(toJson(u));
    out["xs"] = xs;
    out["us"] = us;
    out["frames"] = frames;
    if (r.box2d) out["box2d"] = box2dJson(*r.box2d);
    json status = {{"converged", r.converged}, {"finite", r.finite}, {"reason", r.failure}};
    if (!r.finite) {
      status["knot"] = r.badKnot;
      status["quantity"] = r.badQuantity;
    }
    out["status"] = status;
    if (!r.converged) std::cerr << "sandbox solve: not converged: " << r.failure << '\n';
    std::cout << out.dump(-1, ' ', false, json::error_handler_t::replace) << '\n';
    return r.finite ? 0 : 1;
  }
  std::cout << std::setprecision(10) << "converged:  " << (r.converged ? "yes" : "no") << '\n'
            << "iterations: " << r.iterations << '\n'
            << "cost:       " << cost << '\n'
            << "stop:       " << r.stop << '\n';
  if (b.outer) std::cout << "outer:      " << r.outerRounds << " rounds of the augmented Lagrangian\n";
  std::cout << "consistency: " << mcop::problem::physicalConsistency(b, r.xs)
            << " m (largest drift of a held contact point)\n";
  for (const auto& f : b.outputFrames) {
    const auto& last = frames[f].back();
    std::cout << "frame " << f << " at knot " << b.problem->T() << ": [" << last[0].get<double>() << ", "
              << last[1].get<double>() << ", " << last[2].get<double>() << "]\n";
  }
  if (!r.converged) std::cerr << "sandbox solve: not converged: " << r.failure << '\n';
  return r.finite ? 0 : 1;
}

}  // namespace

int runSolve(int argc, char** argv) {
  try {
    return solve(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "sandbox solve: " << e.what() << '\n';
    return 2;
  } catch (const mcop::Error& e) {
    std::cerr << "sandbox solve: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "sandbox solve: out of memory: the problem is too large for this machine\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sandbox solve: unexpected error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace sandbox
