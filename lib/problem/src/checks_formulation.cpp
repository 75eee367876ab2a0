// Checks and figure measures of the formulations (lesson 08; problem.hpp, FormulationSpec): how far
// each iterate is from physical consistency, and whether two formulations end at the same motion.
#include <algorithm>
#include <cmath>
#include <limits>

#include "checks_internal.hpp"
#include "mcop/ocp/state.hpp"
#include "mcop/solvers/ddp.hpp"

namespace mcop::problem {

namespace {

using Args = std::map<std::string, CheckArg>;

double number(const Args& a, const std::string& name, double fallback) {
  const auto it = a.find(name);
  return it != a.end() && it->second.isNumber ? it->second.number : fallback;
}

/// The consistency of every iterate the run saw, in order: the initial guess (the first backward
/// pass's iterate), then the iterate after each iteration, then the final one (result.xs).
std::vector<double> iterateConsistency(const CheckContext& ctx) {
  std::vector<double> out;
  const auto& traces = ctx.result.traces;
  if (!traces.empty()) out.push_back(traces.front().consistency);
  for (const auto& t : traces) out.push_back(t.consistencyAfter);
  out.push_back(physicalConsistency(ctx.built, ctx.result.xs));
  return out;
}

bool holdsPoints(const CheckContext& ctx) {
  for (const auto& h : heldPoints(ctx.built))
    if (!h.empty()) return true;
  return false;
}

/// The largest ‖q_a ⊖ q_b‖∞ (tangent space: angles in rad, positions in m) between this run's
/// states and those of the step solved again at the compare view's parameter values.
double motionGapToCompare(const CheckContext& ctx, int* otherIterations = nullptr) {
  if (!ctx.lesson || !ctx.step || !ctx.values)
    throw Error("same_motion_as_compare: the check runs inside a lesson step");
  if (ctx.step->viewPanel != "compare")
    throw Error("same_motion_as_compare: the step has no compare view (view: {panel: compare, params})");
  ParameterValues other = *ctx.values;
  for (const auto& [k, v] : ctx.step->viewParams) other[k] = v;
  BuiltProblem b = buildStepProblem(*ctx.lesson, *ctx.step, other);
  auto solver = makeSolver(b);
  solver->setThStop(b.solver.stop);
  solver->solve(b.xs0, b.us0, b.solver.maxIterations, b.solver.initialGuess == "rollout",
                b.solver.regularization);
  if (otherIterations) *otherIterations = solver->iter();
  const auto& xa = ctx.result.xs;
  const auto& xb = solver->xs();
  if (xa.size() != xb.size())
    throw Error("same_motion_as_compare: the two problems have " + std::to_string(xa.size()) + " and " +
                std::to_string(xb.size()) + " states");
  const ocp::StateMultibody state(ctx.built.model);
  const int nv = ctx.built.model->nv;
  VectorX d(state.ndx());
  double worst = 0.0;
  for (std::size_t k = 0; k < xa.size(); ++k) {
    state.diff(xa[k], xb[k], d);
    worst = std::max(worst, d.head(nv).lpNorm<Eigen::Infinity>());
  }
  return worst;
}

/// physically_consistent {tolerance (m, default 1e-3), every_iterate (0 | 1, default 0)}: the held
/// contact points stay within `tolerance` of where they are held (problem.hpp, physicalConsistency)
/// at the solution, or at every iterate the solver produced (the hierarchical formulation's claim).
CheckResult checkConsistent(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 1e-3);
  const bool every = c.number("every_iterate", 0.0) != 0.0;
  if (!holdsPoints(ctx)) return make(c, false, NAN, "no knot holds a contact point");
  const auto all = iterateConsistency(ctx);
  double worst = all.back();
  std::size_t at = all.size() - 1;
  if (every)
    for (std::size_t i = 0; i < all.size(); ++i)
      if (!(all[i] <= worst)) {
        worst = all[i];
        at = i;
      }
  std::string d = (every ? "worst drift over " + std::to_string(all.size()) + " iterates " : std::string("drift at the solution ")) +
                  fmt(worst * 1e3) + " mm" + (every ? " (iterate " + std::to_string(at) + ")" : std::string()) +
                  (worst <= tol ? " ≤ " : " > ") + fmt(tol * 1e3) + " mm";
  return make(c, worst <= tol, worst, d);
}

/// inconsistent_iterates {tolerance (m), at_least (default 1)}: at least `at_least` iterates had a
/// held point farther than `tolerance` from where it is held (the single formulation's iterates are
/// not physical until its augmented Lagrangian converges). Measured: how many.
CheckResult checkInconsistent(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 1e-3);
  const double least = c.number("at_least", 1.0);
  if (!holdsPoints(ctx)) return make(c, false, NAN, "no knot holds a contact point");
  const auto all = iterateConsistency(ctx);
  double worst = 0.0;
  int n = 0;
  for (double v : all) {
    if (v > tol) ++n;
    if (std::isfinite(v)) worst = std::max(worst, v);
  }
  return make(c, n >= least, n,
              std::to_string(n) + " of " + std::to_string(all.size()) + " iterates drift more than " + fmt(tol * 1e3) +
                  " mm (worst " + fmt(worst * 1e3) + " mm; expected at least " + fmt(least) + ")");
}

/// same_motion_as_compare {tolerance (rad or m, default 0.05)}: the step solved again at its compare
/// view's parameter values ends at the same motion: max over knots of ‖q_a ⊖ q_b‖∞ ≤ tolerance.
CheckResult checkSameMotion(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 0.05);
  int iterations = 0;
  const double gap = motionGapToCompare(ctx, &iterations);
  return make(c, gap <= tol, gap,
              "max |q ⊖ q_compare| " + fmt(gap) + (gap <= tol ? " ≤ " : " > ") + fmt(tol) +
                  " (the compare session's solve took " + std::to_string(iterations) + " iterations)");
}

}  // namespace

void addFormulationChecks(std::map<std::string, CheckKind>& r) {
  r["physically_consistent"] = {{}, {"tolerance", "every_iterate"}, checkConsistent};
  r["inconsistent_iterates"] = {{}, {"tolerance", "at_least"}, checkInconsistent};
  r["same_motion_as_compare"] = {{}, {"tolerance"}, checkSameMotion};
}

void addFormulationMeasures(std::map<std::string, FigureMeasure>& m) {
  // consistency {iterate}: the drift (m) at iterate k (0: the initial guess, −1: the solution).
  m["consistency"] = {{}, {"iterate"}, [](const CheckContext& c, const Args& a) {
                        const auto all = iterateConsistency(c);
                        double k = number(a, "iterate", -1);
                        if (k < 0) k += static_cast<double>(all.size());
                        if (k < 0 || k >= static_cast<double>(all.size()))
                          throw Error("iterate " + fmt(number(a, "iterate", -1)) + " does not exist (" +
                                      std::to_string(all.size()) + " iterates)");
                        return all[static_cast<std::size_t>(k)];
                      }};
  // The most a held point drifted over all iterates (m).
  m["max_consistency"] = {{}, {}, [](const CheckContext& c, const Args&) {
                            double w = 0.0;
                            for (double v : iterateConsistency(c))
                              if (std::isfinite(v)) w = std::max(w, v);
                            return w;
                          }};
  m["outer_rounds"] = {{}, {}, [](const CheckContext& c, const Args&) {
                         return c.solver.outerLoop() ? double(c.solver.outerLoop()->rounds()) : 0.0;
                       }};
  m["motion_gap_to_compare"] = {{}, {}, [](const CheckContext& c, const Args&) { return motionGapToCompare(c); }};
}

}  // namespace mcop::problem
