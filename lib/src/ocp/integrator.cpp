#include "mcop/ocp/integrator.hpp"

#include <cmath>

#include "mcop/error.hpp"
#include "mcop/multibody/configuration.hpp"

namespace mcop::ocp {

IntegratedActionData::IntegratedActionData(int nx, int ndx, int nu,
                                           std::shared_ptr<DiffActionData> d, double step, int liePrefix)
    : ActionData(nx, ndx, nu), diff(std::move(d)), dt(step), lie(liePrefix), vnext(VectorX::Zero(ndx / 2)),
      dq(VectorX::Zero(ndx / 2)), Jq(MatrixX::Zero(ndx / 2, ndx / 2)),
      Jv(MatrixX::Zero(ndx / 2, ndx / 2)), dvn_dx(MatrixX::Zero(ndx / 2, ndx)) {}

IntegratedActionEuler::IntegratedActionEuler(std::shared_ptr<DiffActionModel> diff, double dt)
    : ActionModel(diff ? diff->statePtr() : nullptr, diff ? diff->nu() : 0), diff_(std::move(diff)),
      dt_(dt) {
  if (!diff_) throw Error("Euler integrator: null differential model");
  if (!std::isfinite(dt_) || dt_ < 0.0) throw Error("Euler integrator: dt must be finite and ≥ 0");
  VectorX lo, hi;
  diff_->controlLimits(lo, hi);
  uLower_ = lo;
  uUpper_ = hi;
}

std::shared_ptr<ActionData> IntegratedActionEuler::createData() const {
  return std::make_shared<IntegratedActionData>(state_->nx(), state_->ndx(), nu_,
                                                diff_->createData(), dt_, diff_->state().liePrefix());
}

// v⁺ = v + a dt, q⁺ = q ⊕ v⁺ dt; cost dt·ℓ.
void IntegratedActionEuler::calc(ActionData& data, RefConstVector x, RefConstVector u) const {
  auto& d = static_cast<IntegratedActionData&>(data);
  const Model& m = diff_->state().model();
  const int nq = m.nq, nv = m.nv;
  diff_->calc(*d.diff, x, u);
  d.vnext = x.tail(nv) + dt_ * d.diff->xout;
  d.dq = dt_ * d.vnext;
  mcop::integrate(m, x.head(nq), d.dq, d.xnext.head(nq));
  d.xnext.tail(nv) = d.vnext;
  d.cost = dt_ * d.diff->cost;
}

void IntegratedActionEuler::calc(ActionData& data, RefConstVector x) const {
  auto& d = static_cast<IntegratedActionData&>(data);
  diff_->calcTerminal(*d.diff, x);
  d.xnext = x;
  d.cost = d.diff->cost;
}

// ∂v⁺/∂x = [0, I] + dt Fx_a,  ∂v⁺/∂u = dt Fu_a,
// ∂q⁺/∂x = [Jq, 0] + Jv dt ∂v⁺/∂x,  ∂q⁺/∂u = Jv dt ∂v⁺/∂u  (Jq, Jv: dIntegrate at (q, v⁺dt)).
// Jq and Jv are blockdiag(D, I) with D k × k, k = liePrefix (the root's dofs): only their first
// k rows are products, the others copies.
void IntegratedActionEuler::calcDiff(ActionData& data, RefConstVector x, RefConstVector u) const {
  auto& d = static_cast<IntegratedActionData&>(data);
  const Model& m = diff_->state().model();
  const int nq = m.nq, nv = m.nv, k = diff_->state().liePrefix(), n = nv - k;
  diff_->calcDiff(*d.diff, x, u);
  d.dvn_dx = dt_ * d.diff->Fx;
  d.dvn_dx.rightCols(nv).diagonal().array() += 1.0;
  d.Fx.bottomRows(nv) = d.dvn_dx;
  d.Fu.bottomRows(nv) = dt_ * d.diff->Fu;
  d.Fx.middleRows(k, n) = dt_ * d.dvn_dx.bottomRows(n);
  d.Fx.block(k, k, n, n).diagonal().array() += 1.0;
  d.Fu.middleRows(k, n) = (dt_ * dt_) * d.diff->Fu.bottomRows(n);
  if (k > 0) {
    mcop::dIntegrate(m, x.head(nq), d.dq, d.Jq, Argument::First);
    mcop::dIntegrate(m, x.head(nq), d.dq, d.Jv, Argument::Second);
    const auto Jv = d.Jv.topLeftCorner(k, k);
    d.Fx.topRows(k).noalias() = dt_ * Jv * d.dvn_dx.topRows(k);
    d.Fx.topLeftCorner(k, k) += d.Jq.topLeftCorner(k, k);
    d.Fu.topRows(k).noalias() = (dt_ * dt_) * Jv * d.diff->Fu.topRows(k);
  }
  const CostData& c = *d.diff->costs;
  d.Lx = dt_ * c.Lx;
  d.Lu = dt_ * c.Lu;
  d.Lxx = dt_ * c.Lxx;
  d.Lxu = dt_ * c.Lxu;
  d.Luu = dt_ * c.Luu;
}

void IntegratedActionEuler::calcDiff(ActionData& data, RefConstVector x) const {
  auto& d = static_cast<IntegratedActionData&>(data);
  diff_->calcDiffTerminal(*d.diff, x);
  const CostData& c = *d.diff->costs;
  d.Fx.setIdentity();
  d.Fu.setZero();
  d.Lx = c.Lx;
  d.Lxx = c.Lxx;
  d.Lu.setZero();
  d.Lxu.setZero();
  d.Luu.setZero();
}

void IntegratedActionEuler::quasiStatic(ActionData& data, RefVector u, RefConstVector x) const {
  auto& d = static_cast<IntegratedActionData&>(data);
  diff_->quasiStatic(*d.diff, u, x);
}

}  // namespace mcop::ocp
