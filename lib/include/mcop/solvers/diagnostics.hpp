#pragma once
/// \file diagnostics.hpp
/// Where a solve went numerically wrong: the first knot and quantity that is not finite (NaN or
/// ±∞), found by a scan of the solver's iterate, the problem's datas (calc / calcDiff at the
/// iterate) and the last backward pass. Called after a solve that did not converge (never inside
/// an iteration: the scan reads every matrix once).
#include <optional>
#include <string>

#include "mcop/solvers/ddp.hpp"

namespace mcop::solvers {

struct NonFinite {
  int knot = 0;          ///< 0..T (T: the terminal knot)
  std::string quantity;  ///< "state", "control", "cost", "f(x, u)", "Fx", "Fu", "Lx", "Lu", "Lxx", "Luu", "Lxu", "Vx", "Vxx", "Quu", "k", "K"
  /// "knot 12: Fx is not finite (NaN)"
  std::string describe() const;
  std::string what;      ///< "NaN" or "inf"
};

/// The first non-finite value, in the order: iterate (states, then controls, by knot), the
/// datas' cost, dynamics and derivatives (knot by knot), then the backward pass's Vx, Vxx, Quu,
/// k, K. std::nullopt when everything is finite.
std::optional<NonFinite> findNonFinite(const SolverDDP& solver);

/// Why an unconverged solve stopped, in one line: the non-finite value if there is one, else the
/// backward pass that failed up to the largest regularisation, else the iteration limit.
std::string whyNotConverged(const SolverDDP& solver, int maxIter);

}  // namespace mcop::solvers
