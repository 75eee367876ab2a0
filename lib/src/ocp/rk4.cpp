#include "mcop/ocp/rk4.hpp"

#include <cmath>

#include "mcop/error.hpp"

namespace mcop::ocp {
namespace {
constexpr std::array<double, 4> kC{0.0, 0.5, 0.5, 1.0};  // RK4 nodes (Butcher tableau)
constexpr std::array<double, 4> kW{1.0, 2.0, 2.0, 1.0};  // RK4 weights × 6
}  // namespace

ActionDataRK4::ActionDataRK4(int nx, int ndx, int nu,
                             std::array<std::shared_ptr<DiffActionData>, 4> stages)
    : ActionData(nx, ndx, nu), diff(std::move(stages)), dxrk(VectorX::Zero(ndx)),
      J1(MatrixX::Zero(ndx, ndx)), J2(MatrixX::Zero(ndx, ndx)), ddx_dx(MatrixX::Zero(ndx, ndx)),
      ddx_du(MatrixX::Zero(ndx, nu)), tmpXX(MatrixX::Zero(ndx, ndx)),
      tmpXU(MatrixX::Zero(ndx, nu)), tmpUU(MatrixX::Zero(nu, nu)) {
  for (int i = 0; i < 4; ++i) {
    y[i] = VectorX::Zero(nx);
    k[i] = VectorX::Zero(ndx);
    ck[i] = VectorX::Zero(ndx);
    dy_dx[i] = MatrixX::Zero(ndx, ndx);
    dy_du[i] = MatrixX::Zero(ndx, nu);
    dk_dx[i] = MatrixX::Zero(ndx, ndx);
    dk_du[i] = MatrixX::Zero(ndx, nu);
  }
}

IntegratedActionRK4::IntegratedActionRK4(std::shared_ptr<DiffActionModel> diff, double dt)
    : ActionModel(diff ? diff->statePtr() : nullptr, diff ? diff->nu() : 0), diff_(std::move(diff)),
      dt_(dt) {
  if (!diff_) throw Error("RK4 integrator: null differential model");
  if (!std::isfinite(dt_) || dt_ < 0.0) throw Error("RK4 integrator: dt must be finite and ≥ 0");
  VectorX lo, hi;
  diff_->controlLimits(lo, hi);
  uLower_ = lo;
  uUpper_ = hi;
}

std::shared_ptr<ActionData> IntegratedActionRK4::createData() const {
  return std::make_shared<ActionDataRK4>(
      state_->nx(), state_->ndx(), nu_,
      std::array<std::shared_ptr<DiffActionData>, 4>{diff_->createData(), diff_->createData(),
                                                     diff_->createData(), diff_->createData()});
}

// y_i = x ⊕ c_i k_{i−1}, k_i = dt [v(y_i); a(y_i, u)], x⁺ = x ⊕ Σ w_i k_i / 6 (Crocoddyl
// integrated-action-rk4; Hairer, Nørsett & Wanner, "Solving ODEs I", §II.1).
void IntegratedActionRK4::calc(ActionData& data, RefConstVector x, RefConstVector u) const {
  auto& d = static_cast<ActionDataRK4&>(data);
  const int nv = diff_->state().nv();
  d.dxrk.setZero();
  d.cost = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (i == 0) {
      d.ck[0].setZero();
      d.y[0] = x;
    } else {
      d.ck[i] = kC[i] * d.k[i - 1];
      state_->integrate(x, d.ck[i], d.y[i]);
    }
    diff_->calc(*d.diff[i], d.y[i], u);
    d.k[i].head(nv) = dt_ * d.y[i].tail(nv);
    d.k[i].tail(nv) = dt_ * d.diff[i]->xout;
    d.dxrk += (kW[i] / 6.0) * d.k[i];
    d.cost += (kW[i] / 6.0) * dt_ * d.diff[i]->cost;
  }
  state_->integrate(x, d.dxrk, d.xnext);
}

void IntegratedActionRK4::calc(ActionData& data, RefConstVector x) const {
  auto& d = static_cast<ActionDataRK4&>(data);
  diff_->calcTerminal(*d.diff[0], x);
  d.xnext = x;
  d.cost = d.diff[0]->cost;
}

void IntegratedActionRK4::calcDiff(ActionData& data, RefConstVector x, RefConstVector u) const {
  auto& d = static_cast<ActionDataRK4&>(data);
  const int nv = diff_->state().nv();
  d.ddx_dx.setZero();
  d.ddx_du.setZero();
  d.Lx.setZero();
  d.Lu.setZero();
  d.Lxx.setZero();
  d.Lxu.setZero();
  d.Luu.setZero();
  for (int i = 0; i < 4; ++i) {
    // ∂y_i/∂(x, u) = J₁(x, c_i k_{i−1}) + J₂(x, c_i k_{i−1}) c_i ∂k_{i−1}/∂(x, u).
    if (i == 0) {
      d.dy_dx[0].setIdentity();
      d.dy_du[0].setZero();
    } else {
      state_->Jintegrate(x, d.ck[i], d.dy_dx[i], Jac::First);
      state_->Jintegrate(x, d.ck[i], d.J2, Jac::Second);
      d.dy_dx[i].noalias() += kC[i] * d.J2 * d.dk_dx[i - 1];
      d.dy_du[i].noalias() = kC[i] * d.J2 * d.dk_du[i - 1];
    }
    DiffActionData& s = *d.diff[i];
    diff_->calcDiff(s, d.y[i], u);
    // ∂k_i = dt [∂v(y_i); ∂a(y_i, u)] with ∂v/∂y = [0, I], ∂a/∂y = Fx_i, ∂a/∂u = Fu_i.
    d.dk_dx[i].topRows(nv) = dt_ * d.dy_dx[i].bottomRows(nv);
    d.dk_dx[i].bottomRows(nv).noalias() = dt_ * s.Fx * d.dy_dx[i];
    d.dk_du[i].topRows(nv) = dt_ * d.dy_du[i].bottomRows(nv);
    d.dk_du[i].bottomRows(nv) = dt_ * s.Fu;
    d.dk_du[i].bottomRows(nv).noalias() += dt_ * s.Fx * d.dy_du[i];
    const double w = kW[i] / 6.0;
    d.ddx_dx += w * d.dk_dx[i];
    d.ddx_du += w * d.dk_du[i];
    // Stage cost w dt ℓ(y_i(x, u), u): chain rule, Gauss–Newton stage Hessians.
    const CostData& c = *s.costs;
    const double wc = w * dt_;
    d.Lx.noalias() += wc * d.dy_dx[i].transpose() * c.Lx;
    d.Lu.noalias() += wc * d.dy_du[i].transpose() * c.Lx;
    d.Lu += wc * c.Lu;
    d.tmpXX.noalias() = c.Lxx * d.dy_dx[i];
    d.Lxx.noalias() += wc * d.dy_dx[i].transpose() * d.tmpXX;
    d.tmpXU.noalias() = c.Lxx * d.dy_du[i];
    d.Lxu.noalias() += wc * d.dy_dx[i].transpose() * d.tmpXU;
    d.Luu.noalias() += wc * d.dy_du[i].transpose() * d.tmpXU;
    d.Lxu.noalias() += wc * d.dy_dx[i].transpose() * c.Lxu;
    d.tmpUU.noalias() = d.dy_du[i].transpose() * c.Lxu;
    d.Luu += wc * (d.tmpUU + d.tmpUU.transpose());
    d.Luu += wc * c.Luu;
  }
  // x⁺ = x ⊕ Δ: Fx = J₁(x, Δ) + J₂(x, Δ) ∂Δ/∂x,  Fu = J₂(x, Δ) ∂Δ/∂u.
  state_->Jintegrate(x, d.dxrk, d.J1, Jac::First);
  state_->Jintegrate(x, d.dxrk, d.J2, Jac::Second);
  d.Fx = d.J1;
  d.Fx.noalias() += d.J2 * d.ddx_dx;
  d.Fu.noalias() = d.J2 * d.ddx_du;
}

void IntegratedActionRK4::calcDiff(ActionData& data, RefConstVector x) const {
  auto& d = static_cast<ActionDataRK4&>(data);
  diff_->calcDiffTerminal(*d.diff[0], x);
  const CostData& c = *d.diff[0]->costs;
  d.Fx.setIdentity();
  d.Fu.setZero();
  d.Lx = c.Lx;
  d.Lxx = c.Lxx;
  d.Lu.setZero();
  d.Lxu.setZero();
  d.Luu.setZero();
}

void IntegratedActionRK4::quasiStatic(ActionData& data, RefVector u, RefConstVector x) const {
  auto& d = static_cast<ActionDataRK4&>(data);
  diff_->quasiStatic(*d.diff[0], u, x);
}

}  // namespace mcop::ocp
