#pragma once
/// \file callback.hpp
/// Observers of a solver: called with a const view of the solver after each backward pass, after
/// each line-search trial and after each iteration. The core knows nothing about where the data
/// goes (the sandbox turns the trace into JSON events).
#include <ostream>

#include "mcop/solvers/trace.hpp"

namespace mcop::solvers {

class SolverDDP;

class Callback {
 public:
  virtual ~Callback() = default;
  /// After a successful backward pass: the backward half of `trace` is filled.
  virtual void afterBackwardPass(const SolverDDP&, const IterationTrace&) {}
  /// After each line-search trial (`trial` is also the last entry of trace.trials).
  virtual void afterTrial(const SolverDDP&, const IterationTrace&, const LineSearchTrial&) {}
  /// After the line search and the regularisation update: the trace is complete.
  virtual void afterIteration(const SolverDDP&, const IterationTrace&) {}
};

/// Prints one line per iteration, with the columns of Crocoddyl's CallbackVerbose:
///   iter  cost  stop  grad  preg  dreg  step  ||ffeas||  dV-exp  dV
/// Which iterate each column describes (written once here; the lessons and the viewer's table
/// use the same definitions): row i is iteration i (0-based), i.e. the backward pass at iterate i
/// and its line search.
///   stop, grad, preg, dreg — of the backward pass at iterate i (grad = −d1, the expected
///                            first-order decrease; preg = dreg = the solver's one regularisation)
///   step                   — the accepted α ("none": no trial accepted, iterate i stays)
///   cost, ||ffeas||        — of the iterate *after* the step (i + 1): cost, and the largest gap
///                            ‖fs‖∞. Crocoddyl's cost column is also the cost after the step.
///   dV-exp, dV             — expected and actual reduction of the accepted trial (the last trial
///                            when none was accepted)
///   -                      — a value that is not finite (a rollout that diverged has no cost)
/// Before row 0 a row `init` gives the cost and the gaps of the initial iterate (the guess), so
/// an infeasible guess's gaps appear in the table. The header is repeated every 10 iterations.
class CallbackVerbose : public Callback {
 public:
  explicit CallbackVerbose(std::ostream& os, int precision = 5) : os_(os), precision_(precision) {}
  void afterIteration(const SolverDDP& solver, const IterationTrace& trace) override;
  /// A line "outer round r: ‖h‖∞ = …, ρ = …" when the outer loop (OuterLoop) moved on.
  void afterBackwardPass(const SolverDDP& solver, const IterationTrace& trace) override;

 private:
  std::ostream& os_;
  int precision_;
  int outerShown_ = 0;
};

}  // namespace mcop::solvers
