#pragma once
/// \file ddp.hpp
/// Gauss–Newton differential dynamic programming (Mayne 1966; Tassa, Erez & Todorov 2012, with
/// the regularisation and the expected-improvement line search of Crocoddyl, Mastalli et al. 2020)
/// on an ocp::ShootingProblem with T running knots.
///
/// Signs (lecture notes, DESIGN convention 4): k = −Quu⁻¹Qu, K = −Quu⁻¹Qux (Qux is nu × ndx) and
/// the forward pass û_k = u_k + α k_k + K_k (x̂_k ⊖ x_k). Crocoddyl stores the negated gains
/// (k = Quu⁻¹Qu, K = Quu⁻¹Qux, û = u − α k − K Δx).
///
/// Gaps (defects): fs_0 = x0 ⊖ xs_0 and fs_{k+1} = f(x_k, u_k) ⊖ x_{k+1} (Crocoddyl's convention:
/// x_{k+1} ⊕ fs_{k+1} = f(x_k, u_k), a tangent vector at x_{k+1}), T+1 entries of size ndx.
///
/// Stepping API: an iteration is computeDirection() (calcDerivatives + backwardPass, raising the
/// regularisation while Quu is not positive definite), then tryStep(α) for α = 1, ½, ¼, … until
/// one is accepted (acceptTrial()), then finishIteration() (regularisation update, callbacks).
/// solve() is built only on these, so stepping by hand reproduces it bit for bit. No call of an
/// iteration allocates on the heap (everything is sized at construction).
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Cholesky>

#include "mcop/ocp/shooting_problem.hpp"
#include "mcop/solvers/callback.hpp"
#include "mcop/solvers/trace.hpp"

namespace mcop::solvers {

namespace detail {
struct SmallKnot;  // fixed-size Riccati steps (lib/src/solvers/small_knot.hpp)
}

class SolverDDP;

/// An outer loop around the solve, for constraints that the problem enforces by costs (the
/// augmented Lagrangian of the single formulation, lib/problem): when the stop test passes, the
/// solver calls update(); if it changed the problem (multipliers, penalties) the solve goes on from
/// the same iterate instead of converging. reset() restores its first round (setCandidate calls it).
class OuterLoop {
 public:
  virtual ~OuterLoop() = default;
  virtual void reset() = 0;
  /// Returns true when it changed the problem (the iterate does not satisfy the constraints yet).
  virtual bool update(const std::vector<VectorX>& xs, const std::vector<VectorX>& us) = 0;
  /// Updates made since reset().
  virtual int rounds() const = 0;
  /// The constraint violation it measured last (‖h‖∞) and its penalty ρ now.
  virtual double violation() const = 0;
  virtual double penalty() const = 0;
};

/// A measure of an iterate written into each IterationTrace (trace().consistency and
/// consistencyAfter): lib/problem's physical consistency of a contact plan, in metres.
using IterateMeasure = std::function<double(const std::vector<VectorX>& xs, const std::vector<VectorX>& us)>;

class SolverDDP {
 public:
  /// Sizes every per-knot quantity for `problem` (nx, ndx from each knot's state, nu per knot).
  explicit SolverDDP(std::shared_ptr<ocp::ShootingProblem> problem);
  virtual ~SolverDDP() = default;

  /// Solves from (xs_init: T+1 states or empty → x0 everywhere; us_init: T controls or empty →
  /// zeros). isFeasible = true replaces xs by the rollout of us from x0 (no gaps). Returns true
  /// when converged: stop < thStop and ‖fs‖∞ < thGap within maxIter iterations; the final backward
  /// pass that only confirms convergence is not counted in iter().
  bool solve(const std::vector<VectorX>& xs_init = {}, const std::vector<VectorX>& us_init = {},
             int maxIter = 100, bool isFeasible = false, double initialReg = 1e-9);

  // ---- stepping API -----------------------------------------------------------------------
  /// Sets the iterate (see solve for the meaning of empty vectors and isFeasible), computes its
  /// cost and gaps, resets iter() to 0. Throws mcop::Error on wrong sizes (boundary).
  void setCandidate(const std::vector<VectorX>& xs_init, const std::vector<VectorX>& us_init,
                    bool isFeasible);
  /// calc + calcDiff of every knot at (xs, us); updates cost() and the gaps fs.
  void calcDerivatives();
  /// Riccati sweep at the current derivatives and reg(); fills Vx, Vxx, Q*, k, K, d1, d2, stop and
  /// the backward half of trace(). Returns false (nothing thrown) when some Quu is not positive
  /// definite or a value is not finite: the caller raises the regularisation.
  bool backwardPass();
  /// calcDerivatives, then backwardPass until it succeeds, raising reg; callbacks
  /// afterBackwardPass. Returns false if reg reached regMax without success.
  bool computeDirection();
  /// Rolls out a trial of step α (kept in xsTry/usTry); returns its cost.
  double forwardPass(double alpha);
  /// Expected reduction dV(α) of the last forwardPass (DDP: −α (d1 + ½ α d2)).
  virtual double expectedReduction(double alpha) const;
  /// Acceptance rule of the line search (Armijo-like, Crocoddyl's thresholds).
  virtual bool acceptsStep(double expected, double actual) const;
  /// forwardPass(α) + acceptance test; records the trial in trace() and calls afterTrial.
  /// Does not accept: call acceptTrial() when it returns true.
  bool tryStep(double alpha);
  /// Makes the last trial the iterate (xs, us, cost, gaps).
  void acceptTrial();
  /// Ends an iteration: reg ÷ factor after an accepted full step, × factor when no trial was
  /// accepted; completes trace(), calls afterIteration, ++iter().
  void finishIteration();
  /// stop < thStop and ‖fs‖∞ < thGap (after a backward pass).
  bool stopReached() const { return stop_ < thStop_ && gapNorm_ < thGap_; }
  /// After stopReached(): lets the outer loop (if any) update the problem. True when it did: then
  /// the iterate is not converged, and the next computeDirection() works on the updated problem.
  bool advanceOuter();
  void increaseRegularization();
  void decreaseRegularization();

  // ---- readable state (sizes: ndx per state, nu_k per control) --------------------------------
  const ocp::ShootingProblem& problem() const { return *problem_; }
  int T() const { return T_; }
  const std::vector<VectorX>& xs() const { return xs_; }        ///< T+1 × nx
  const std::vector<VectorX>& us() const { return us_; }        ///< T × nu_k
  const std::vector<VectorX>& xsTry() const { return xsTry_; }  ///< trial states, T+1 × nx
  const std::vector<VectorX>& usTry() const { return usTry_; }  ///< trial controls
  const std::vector<VectorX>& fs() const { return fs_; }        ///< gaps, T+1 × ndx
  const std::vector<VectorX>& dx() const { return dx_; }        ///< x̂ ⊖ x of the last trial
  const std::vector<VectorX>& Vx() const { return Vx_; }        ///< T+1 × ndx (gap term included)
  const std::vector<MatrixX>& Vxx() const { return Vxx_; }      ///< T+1 × (ndx × ndx), reg incl.
  const std::vector<VectorX>& Qx() const { return Qx_; }        ///< T × ndx
  const std::vector<VectorX>& Qu() const { return Qu_; }        ///< T × nu
  const std::vector<MatrixX>& Qxx() const { return Qxx_; }      ///< T × (ndx × ndx)
  const std::vector<MatrixX>& Qux() const { return Qux_; }      ///< T × (nu × ndx)
  const std::vector<MatrixX>& Quu() const { return Quu_; }      ///< T × (nu × nu), reg included
  const std::vector<VectorX>& k() const { return k_; }          ///< T × nu, k = −Quu⁻¹Qu
  const std::vector<MatrixX>& K() const { return K_; }          ///< T × (nu × ndx), K = −Quu⁻¹Qux
  double cost() const { return cost_; }
  double costTry() const { return costTry_; }
  double d1() const { return d1_; }
  double d2() const { return d2_; }
  double stop() const { return stop_; }
  double gapNorm() const { return gapNorm_; }  ///< ‖fs‖∞
  double reg() const { return reg_; }          ///< preg (Vxx diagonal) = dreg (Quu diagonal)
  int iter() const { return iter_; }
  bool converged() const { return converged_; }
  const IterationTrace& trace() const { return trace_; }

  // ---- settings --------------------------------------------------------------------------------
  void setReg(double reg) { reg_ = reg; }
  void setRegBounds(double regMin, double regMax) {
    regMin_ = regMin;
    regMax_ = regMax;
  }
  void setRegFactor(double f) { regFactor_ = f; }
  /// Whether the backward pass uses the structure of the knots' dynamics (ActionData::structure:
  /// semi-implicit Euler's Fx = E + P G, Fu = P H), which halves the flops of Fxᵀ V Fx; on by
  /// default. Off, every knot's Fx and Fu are treated as dense (the same numbers to rounding).
  void setExploitStructure(bool on) { exploitStructure_ = on; }
  bool exploitStructure() const { return exploitStructure_; }
  /// Whether knots of a small fixed-base arm's sizes (ndx 12 / nu 6, ndx 14 / nu 7) take a
  /// fixed-size sweep (compile-time sizes: coefficient-based products, no GEMM blocking; 2.4×
  /// faster on the kinova reach, tests/bench/README.md); on by default. Off, they take the generic sweep (the same numbers to rounding).
  void setSmallKnotKernels(bool on) { smallKnotKernels_ = on; }
  bool smallKnotKernels() const { return smallKnotKernels_; }
  /// How many running knots take the fixed-size sweep with the current setting.
  int smallKnotCount() const;
  void setThStop(double th) { thStop_ = th; }
  double thStop() const { return thStop_; }
  void setThGap(double th) { thGap_ = th; }
  /// Step lengths of the line search, tried in order (default 1, ½, …, 2⁻¹⁰).
  void setAlphas(const std::vector<double>& alphas);
  const std::vector<double>& alphas() const { return alphas_; }
  void setOuterLoop(std::shared_ptr<OuterLoop> outer) { outer_ = std::move(outer); }
  const OuterLoop* outerLoop() const { return outer_.get(); }
  void setIterateMeasure(IterateMeasure measure) { measure_ = std::move(measure); }
  /// The measure of the current iterate (NaN without one).
  double measureIterate() const;
  void setCallbacks(std::vector<std::shared_ptr<Callback>> callbacks) {
    callbacks_ = std::move(callbacks);
  }
  double thAcceptStep() const { return thAcceptStep_; }

 protected:
  /// Feed-forward and feedback gains at knot k from Qu, Quu, Qux (Cholesky of Quu); false if Quu
  /// is not positive definite. Box-FDDP overrides it with the box QP.
  virtual bool computeGains(int k);
  /// d1, d2 after a backward pass (DDP: Σ Quᵀk and Σ kᵀQuu k). FDDP adds the gap terms.
  virtual void updateExpectedImprovement();
  /// Trial state at knot k from the free rollout xfree (x0 for k = 0, f(x̂_{k−1}, û_{k−1})
  /// otherwise). DDP: x̂_k = xfree (all gaps closed at once); FDDP keeps (1 − α) of each gap.
  virtual void trialState(int k, double alpha, RefConstVector xfree, RefVector xtry);
  /// Hook on the trial control û_k (Box-FDDP clamps it to the bounds).
  virtual void projectControl(int, RefVector) {}
  /// Recomputes fs from the datas (which hold calc at (xs, us)) and gapNorm.
  void computeGaps();

  std::shared_ptr<ocp::ShootingProblem> problem_;
  std::shared_ptr<OuterLoop> outer_;
  IterateMeasure measure_;
  int T_ = 0;
  std::vector<VectorX> xs_, us_, xsTry_, usTry_, fs_, dx_;
  std::vector<VectorX> Vx_, Qx_, Qu_, k_, Quuk_;
  std::vector<MatrixX> Vxx_, Qxx_, Qux_, Quu_, K_;
  std::vector<MatrixX> FxTVxx_, FuTVxx_;  // workspace: Fxᵀ V'xx (ndx × ndx), Fuᵀ V'xx (nu × ndx)
  /// The Q terms of knot k from Fx = E + P G, Fu = P H (backwardPass, structured knots).
  void structuredQ(int k, const ocp::DynamicsStructure& st);
  // workspace of structuredQ, sized for the largest knot (the sweep is sequential): W = V'xx P
  // (ndx × nv), S = Pᵀ W, M = J̃qᵀ W_q, A = J̃qᵀ V'qq J̃q (nv × nv), SG = S G, MG = M G (nv × ndx),
  // SH = S H (nv × nu), pv = Pᵀ V'x (nv)
  MatrixX sW_, sS_, sM_, sA_, sSG_, sMG_, sSH_;
  VectorX sPv_;
  bool exploitStructure_ = true;
  bool smallKnotKernels_ = true;
  std::vector<const detail::SmallKnot*> smallKnot_;  // per knot: its fixed-size kernel, or null
  const detail::SmallKnot* smallKernel(int k) const { return smallKnotKernels_ ? smallKnot_[k] : nullptr; }
  std::vector<Eigen::LLT<MatrixX>> QuuLLT_;
  VectorX tmpNdx_;  // ndx workspace

  double alphaTry_ = 0.0;  // α of the last forwardPass
  double cost_ = 0.0, costTry_ = 0.0, d1_ = 0.0, d2_ = 0.0, stop_ = 0.0, gapNorm_ = 0.0;
  double reg_ = 1e-9, regMin_ = 1e-9, regMax_ = 1e9, regFactor_ = 10.0;
  double thStop_ = 1e-9, thGap_ = 1e-9, thAcceptStep_ = 0.1;
  int iter_ = 0;
  bool converged_ = false;
  std::vector<double> alphas_;
  std::vector<std::shared_ptr<Callback>> callbacks_;
  IterationTrace trace_;
};

}  // namespace mcop::solvers
