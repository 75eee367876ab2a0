#include "mcop/solvers/callback.hpp"

#include <cmath>
#include <iomanip>

#include "mcop/solvers/ddp.hpp"

namespace mcop::solvers {

void CallbackVerbose::afterBackwardPass(const SolverDDP& solver, const IterationTrace& t) {
  if (t.outerRounds < outerShown_) outerShown_ = 0;  // a new solve
  if (t.outerRounds == outerShown_ || !solver.outerLoop()) return;
  outerShown_ = t.outerRounds;
  const auto flags = os_.flags();
  const auto prec = os_.precision();
  os_ << "outer round " << t.outerRounds << ": |h|inf = " << std::scientific << std::setprecision(precision_)
      << solver.outerLoop()->violation() << ", penalty = " << solver.outerLoop()->penalty() << '\n';
  os_.flags(flags);
  os_.precision(prec);
}

void CallbackVerbose::afterIteration(const SolverDDP&, const IterationTrace& t) {
  const int w = precision_ + 8;
  const auto flags = os_.flags();
  const auto prec = os_.precision();
  // a non-finite value (the cost of a rollout that diverged) prints as "-", not as nan or inf
  const auto sci = [&](double x) {
    if (std::isfinite(x))
      os_ << std::scientific << std::setprecision(precision_) << std::setw(w) << x;
    else
      os_ << std::setw(w) << "-";
  };
  const auto blank = [&] { os_ << std::setw(w) << ""; };
  if (t.iter % 10 == 0) {
    os_ << std::setw(4) << "iter" << std::setw(w) << "cost" << std::setw(w) << "stop"
        << std::setw(w) << "grad" << std::setw(w) << "preg" << std::setw(w) << "dreg"
        << std::setw(w) << "step" << std::setw(w) << "||ffeas||" << std::setw(w) << "dV-exp"
        << std::setw(w) << "dV" << '\n';
  }
  if (t.iter == 0) {
    // The initial iterate: its cost and gaps, before any backward pass.
    os_ << std::setw(4) << "init";
    sci(t.cost);
    for (int i = 0; i < 5; ++i) blank();
    sci(t.gapNorm);
    blank();
    blank();
    os_ << '\n';
  }
  // The trial whose reductions the row shows: the accepted one, else the last one tried.
  const LineSearchTrial* shown = nullptr;
  for (const auto& trial : t.trials)
    if (trial.accepted) shown = &trial;
  if (!shown && !t.trials.empty()) shown = &t.trials.back();
  os_ << std::setw(4) << t.iter;
  sci(t.costAfter);
  sci(t.stop);
  sci(-t.d1);
  sci(t.reg);
  sci(t.reg);
  if (t.accepted)
    os_ << std::fixed << std::setprecision(4) << std::setw(w) << t.alpha;
  else
    os_ << std::setw(w) << "none";
  sci(t.gapNormAfter);
  if (shown) {
    sci(shown->expected);
    sci(shown->actual);
  } else {
    blank();
    blank();
  }
  os_ << '\n';
  os_.flags(flags);
  os_.precision(prec);
}

}  // namespace mcop::solvers
