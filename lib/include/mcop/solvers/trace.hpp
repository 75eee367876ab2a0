#pragma once
/// \file trace.hpp
/// What one solver iteration did, as plain data (the sandbox turns it into JSON). An iteration is
/// one backward pass plus its line search; the trace is filled in two halves: the backward half by
/// SolverDDP::backwardPass (called from computeDirection), the line-search half by tryStep,
/// acceptTrial and finishIteration.
///
/// Sign conventions (lecture notes): k = −Quu⁻¹Qu, K = −Quu⁻¹Qux; the model of the cost change of
/// a step α is ΔJ(α) = α d1 + ½ α² d2 (d1 ≤ 0 and d2 ≥ 0 on a feasible trajectory), and the
/// expected *reduction* is dV(α) = −ΔJ(α) = −α (d1 + ½ α d2) (plus gap terms for FDDP).
#include <vector>

namespace mcop::solvers {

/// Per-knot summary of the backward pass (knot k = 0..T−1).
struct KnotSummary {
  double kNorm = 0.0;       ///< ‖k_k‖₂ (feed-forward)
  double KNorm = 0.0;       ///< ‖K_k‖_F (feedback)
  double QuNorm = 0.0;      ///< ‖Qu_k‖₂
  double QuuMinDiag = 0.0;  ///< min_i (Quu_k)_ii, regularisation included (0 when nu = 0)
  double VxNorm = 0.0;      ///< ‖Vx_k‖₂
  double gapNorm = 0.0;     ///< ‖fs_k‖∞
};

/// One trial of the line search.
struct LineSearchTrial {
  double alpha = 0.0;     ///< step length
  double cost = 0.0;      ///< cost of the trial trajectory
  double expected = 0.0;  ///< expected reduction dV(α) (positive = the model predicts a decrease)
  double actual = 0.0;    ///< actual reduction: cost before − trial cost
  bool accepted = false;
};

/// One iteration.
struct IterationTrace {
  // ---- backward half -------------------------------------------------------------------------
  int iter = 0;              ///< index of the iteration (0-based)
  double cost = 0.0;         ///< cost of the iterate the direction was computed at
  double stop = 0.0;         ///< stop criterion |d1 + ½ d2|
  double d1 = 0.0;           ///< first-order term of ΔJ(α) (gap terms included for FDDP)
  double d2 = 0.0;           ///< second-order term of ΔJ(α)
  double reg = 0.0;          ///< regularisation of the successful backward pass
  int backwardFailures = 0;  ///< backward passes rejected (Quu not PD) before it
  double gapNorm = 0.0;      ///< ‖fs‖∞ at the iterate
  /// The solver's IterateMeasure at the iterate (NaN without one): for a contact plan, its physical
  /// consistency — the largest drift (m) of a contact point from where its phase holds it.
  double consistency = 0.0;
  int outerRounds = 0;       ///< outer-loop updates (augmented Lagrangian) before this iteration
  std::vector<KnotSummary> knots;  ///< T entries
  // ---- line-search half ----------------------------------------------------------------------
  std::vector<LineSearchTrial> trials;  ///< in the order tried
  bool accepted = false;                ///< whether a trial was accepted
  double alpha = 0.0;                   ///< accepted step (0 if none)
  double costAfter = 0.0;               ///< cost after the iteration
  double gapNormAfter = 0.0;            ///< ‖fs‖∞ after the iteration
  double regAfter = 0.0;                ///< regularisation for the next iteration
  double consistencyAfter = 0.0;        ///< the measure after the iteration (NaN without one)
};

}  // namespace mcop::solvers
