// Lesson checks that test a physics claim on the solved trajectory with an independent
// computation (lesson.hpp lists them): the identities the curriculum teaches, not the solver's
// own bookkeeping.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "checks_internal.hpp"
#include "mcop/algorithms/aba.hpp"
#include "mcop/algorithms/com.hpp"
#include "mcop/algorithms/crba.hpp"
#include "mcop/algorithms/energy.hpp"
#include "mcop/algorithms/rnea.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"

namespace mcop::problem {

namespace {

/// The differential model of running knot k when it integrates free dynamics (no contact, no
/// impulse), else null.
const ocp::DiffActionFreeFwd* freeKnot(const ocp::ActionModel& m) {
  const ocp::DiffActionModel* d = nullptr;
  if (auto* e = dynamic_cast<const ocp::IntegratedActionEuler*>(&m)) d = &e->differential();
  if (auto* r = dynamic_cast<const ocp::IntegratedActionRK4*>(&m)) d = &r->differential();
  return dynamic_cast<const ocp::DiffActionFreeFwd*>(d);
}

/// In free flight nothing but gravity acts on a robot whose root is free (or planar): its centre
/// of mass falls as a stone whatever the joints do, c̈ = g. Measured: the largest deviation
/// of the centre of mass's second difference (c_{k+1} − 2 c_k + c_{k−1}) / dt² from g over the
/// knots inside free-dynamics phases (m/s²). The continuous dynamics make it exactly g; what is
/// left is the integrator's error, largest where the joints accelerate fastest (RK4 at 10 ms on
/// the hopper: 0.49 m/s² at the first knot after take-off, about 0.01 m/s² mid-flight).
CheckResult checkBallistic(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 0.05);
  const Model& model = *ctx.built.model;
  if (ctx.built.spec.robot.root != "free" && ctx.built.spec.robot.root != "planar")
    return make(c, false, NAN, "the robot's root is fixed: it is never in flight");
  const auto& running = ctx.built.problem->runningModels();
  const auto& xs = ctx.result.xs;
  Data data(model);
  std::vector<Vector3> com(xs.size());
  for (std::size_t k = 0; k < xs.size(); ++k) com[k] = centerOfMass(model, data, xs[k].head(model.nq));
  const Vector3 g = model.gravity.head<3>();
  double worst = 0.0;
  int n = 0;
  std::size_t at = 0;
  for (std::size_t k = 1; k + 1 < xs.size() && k < running.size(); ++k) {
    if (!freeKnot(*running[k - 1]) || !freeKnot(*running[k])) continue;
    const double dt = running[k]->dt();
    if (!(dt > 0.0) || std::abs(running[k - 1]->dt() - dt) > 1e-12) continue;
    const Vector3 acc = (com[k + 1] - 2.0 * com[k] + com[k - 1]) / (dt * dt);
    const double dev = (acc - g).norm();
    ++n;
    if (dev > worst || n == 1) {
      worst = std::max(worst, dev);
      at = k;
    }
  }
  if (n == 0) return make(c, false, NAN, "no two consecutive free-dynamics knots: no flight to check");
  return make(c, worst <= tol, worst,
              "centre of mass over " + std::to_string(n) + " flight knots: largest |c̈ − g| " + fmt(worst) +
                  " m/s² at knot " + std::to_string(at) + " (tolerance " + fmt(tol) + ")");
}

/// Two ways to the same accelerations at every knot of the solution: ABA (Featherstone's O(n)
/// articulated-body algorithm, what the dynamics use) and M(q)⁻¹ (τ − h(q, v)) with M from CRBA
/// and h = RNEA(q, v, 0), solved by a Cholesky factorisation. τ = S u. Measured: the largest
/// |difference| (rad/s² or m/s²), against `tolerance` (default 1e-9 relative to max(1, |v̇|)).
CheckResult checkAbaCrba(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 1e-9);
  const Model& model = *ctx.built.model;
  const auto& xs = ctx.result.xs;
  const auto& us = ctx.result.us;
  Data a(model), b(model);
  VectorX tau(model.nv);
  double worst = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < us.size(); ++k) {
    if (us[k].size() != ctx.built.actuation.nu()) continue;  // impulse knots have no control
    const auto q = xs[k].head(model.nq);
    const auto v = xs[k].segment(model.nq, model.nv);
    ctx.built.actuation.calc(tau, us[k]);
    const VectorX ddqAba = aba(model, a, q, v, tau);
    const MatrixX M = crba(model, b, q);
    const VectorX h = rnea(model, b, q, v, VectorX::Zero(model.nv));
    const VectorX ddqCrba = M.llt().solve(tau - h);
    const double scale = std::max(1.0, ddqAba.lpNorm<Eigen::Infinity>());
    worst = std::max(worst, (ddqAba - ddqCrba).lpNorm<Eigen::Infinity>() / scale);
    ++n;
  }
  if (n == 0) return make(c, false, NAN, "no knot with controls");
  return make(c, worst <= tol, worst,
              "ABA vs CRBA + Cholesky at " + std::to_string(n) + " knots: largest relative difference " +
                  fmt(worst) + " (tolerance " + fmt(tol) + ")");
}

/// The mechanical energy E = T + V along the solution (kinetic ½ vᵀ M v, potential −Σ m gᵀ c)
/// against its initial value: for free motion without torques the exact dynamics keep it
/// constant, so the difference is the integrator's error. Measured: max_k |E_k − E_0| (J), or
/// the final |E_T − E_0| with `over: final`; passes when ≤ `value`.
CheckResult checkEnergy(const CheckContext& ctx, const LessonCheck& c) {
  const double value = c.number("value", 0.0);
  const auto it = c.args.find("over");
  const std::string over = it == c.args.end() ? "max" : it->second.text;
  if (over != "max" && over != "final")
    return make(c, false, NAN, "over must be max or final, got '" + over + "'");
  const Model& model = *ctx.built.model;
  Data d(model);
  const auto energy = [&](const VectorX& x) {
    const auto q = x.head(model.nq);
    return computeKineticEnergy(model, d, q, x.segment(model.nq, model.nv)) +
           computePotentialEnergy(model, d, q);
  };
  const auto& xs = ctx.result.xs;
  const double e0 = energy(xs.front());
  double worst = 0.0, last = 0.0;
  for (const auto& x : xs) {
    last = std::abs(energy(x) - e0);
    worst = std::max(worst, last);
  }
  const double m = over == "max" ? worst : last;
  return make(c, m <= value, m,
              std::string(over == "max" ? "largest" : "final") + " |E − E₀| " + fmt(m) + " J of E₀ = " +
                  fmt(e0) + " J (largest " + fmt(worst) + ", final " + fmt(last) + "; allowed " + fmt(value) + ")");
}

}  // namespace

void addPhysicsChecks(std::map<std::string, CheckKind>& r) {
  r["flight_is_ballistic"] = {{}, {"tolerance"}, checkBallistic};
  r["aba_matches_crba"] = {{}, {"tolerance"}, checkAbaCrba};
  r["energy_error_below"] = {{"value"}, {"over"}, checkEnergy};
}

}  // namespace mcop::problem
