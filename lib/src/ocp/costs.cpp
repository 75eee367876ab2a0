#include "mcop/ocp/costs.hpp"

#include <cmath>

#include <algorithm>

#include "mcop/error.hpp"

namespace mcop::ocp {

void CostSum::add(const std::string& name, std::shared_ptr<Residual> residual,
                  std::shared_ptr<Activation> activation, double weight) {
  if (!residual || !activation) throw Error("cost '" + name + "': null residual or activation");
  if (activation->nr() != residual->nr())
    throw Error("cost '" + name + "': activation of size " + std::to_string(activation->nr()) +
                " for a residual of size " + std::to_string(residual->nr()));
  if (residual->nu() != nu_)
    throw Error("cost '" + name + "': residual built for nu = " + std::to_string(residual->nu()) +
                ", the model has nu = " + std::to_string(nu_));
  if (!std::isfinite(weight) || weight < 0.0)
    throw Error("cost '" + name + "': the weight must be finite and non-negative");
  for (const CostTerm& t : terms_)
    if (t.name == name) throw Error("cost '" + name + "' added twice");
  if (!residual->framesRead(frames_)) allFrames_ = true;
  std::sort(frames_.begin(), frames_.end());
  frames_.erase(std::unique(frames_.begin(), frames_.end()), frames_.end());
  terms_.push_back(CostTerm{name, std::move(residual), std::move(activation), weight});
}

void CostSum::add(const std::string& name, std::shared_ptr<Residual> residual, double weight) {
  const int nr = residual ? residual->nr() : 0;
  add(name, std::move(residual), std::make_shared<ActivationQuad>(nr), weight);
}

std::shared_ptr<CostData> CostSum::createData() const {
  auto d = std::make_shared<CostData>(state_->ndx(), nu_);
  int nrMax = 0;
  for (const CostTerm& t : terms_) {
    d->residuals.push_back(t.residual->createData());
    d->activations.push_back(t.activation->createData());
    d->values.push_back(0.0);
    nrMax = std::max(nrMax, t.residual->nr());
  }
  d->ArrRx = MatrixX::Zero(nrMax, state_->ndx());
  d->ArrRu = MatrixX::Zero(nrMax, nu_);
  return d;
}

void CostSum::calc(CostData& d, const ResidualContext& ctx, RefConstVector x,
                   RefConstVector u) const {
  d.cost = 0.0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const CostTerm& t = terms_[i];
    t.residual->calc(*d.residuals[i], ctx, x, u);
    t.activation->calc(*d.activations[i], d.residuals[i]->r);
    d.values[i] = t.weight * d.activations[i]->a;
    d.cost += d.values[i];
  }
}

// Gauss–Newton: second derivatives of the residuals are dropped (Crocoddyl does the same).
// Arr is diagonal, and the blocks of Rx, Ru a residual declares zero (usesConfiguration,
// usesVelocity, usesControl) or identity (identityJacobianAfter) are skipped, so a state or a
// control regularisation adds diagonals instead of ndx × ndx × ndx products.
void CostSum::calcDiff(CostData& d, const ResidualContext& ctx, RefConstVector x,
                       RefConstVector u) const {
  const int nv = state_->nv(), ndx = state_->ndx();
  d.Lx.setZero();
  d.Lu.setZero();
  d.Lxx.setZero();
  d.Lxu.setZero();
  d.Luu.setZero();
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const CostTerm& t = terms_[i];
    const Residual& res = *t.residual;
    ResidualData& r = *d.residuals[i];
    ActivationData& a = *d.activations[i];
    res.calcDiff(r, ctx, x, u);
    t.activation->calcDiff(a, r.r);
    const double w = t.weight;
    const int nr = res.nr();
    const bool usesX = res.usesConfiguration() || res.usesVelocity();
    const bool usesU = res.usesControl() && nu_ > 0;
    const int k = res.identityJacobianAfter();
    if (k >= 0 && usesX != usesU) {
      // r's Jacobian w.r.t. its one variable z is blockdiag(D, I), D = R[:k, :k]:
      // ℓ_z += w [Dᵀ Ar_head; Ar_tail], ℓ_zz += w blockdiag(Dᵀ diag(Arr_head) D, diag(Arr_tail)).
      const MatrixX& R = usesX ? r.Rx : r.Ru;
      VectorX& Lz = usesX ? d.Lx : d.Lu;
      MatrixX& Lzz = usesX ? d.Lxx : d.Luu;
      const int n = nr - k;
      Lz.tail(n).noalias() += w * a.Ar.tail(n);
      Lzz.diagonal().tail(n).noalias() += w * a.Arr.tail(n);
      if (k > 0) {
        const auto D = R.topLeftCorner(k, k);
        auto ArrD = d.ArrRx.topLeftCorner(k, k);
        ArrD.noalias() = (w * a.Arr.head(k)).asDiagonal() * D;
        Lz.head(k).noalias() += D.transpose() * (w * a.Ar.head(k));
        Lzz.topLeftCorner(k, k).noalias() += D.transpose() * ArrD;
      }
      continue;
    }
    // General Jacobians: Rx is nonzero only in columns [c0, c0 + n).
    const int c0 = res.usesConfiguration() ? 0 : nv;
    const int n = !usesX ? 0 : (res.usesVelocity() ? ndx : nv) - c0;
    const auto Rx = r.Rx.middleCols(c0, n);
    auto ArrRx = d.ArrRx.topLeftCorner(nr, n);
    if (n > 0) {
      ArrRx.noalias() = (w * a.Arr).asDiagonal() * Rx;
      d.Lx.segment(c0, n).noalias() += Rx.transpose() * (w * a.Ar);
      d.Lxx.block(c0, c0, n, n).noalias() += Rx.transpose() * ArrRx;
    }
    if (usesU) {
      auto ArrRu = d.ArrRu.topRows(nr);
      ArrRu.noalias() = (w * a.Arr).asDiagonal() * r.Ru;
      d.Lu.noalias() += r.Ru.transpose() * (w * a.Ar);
      d.Luu.noalias() += r.Ru.transpose() * ArrRu;
      if (n > 0) d.Lxu.middleRows(c0, n).noalias() += Rx.transpose() * ArrRu;
    }
  }
}

void CostSum::setWeight(std::size_t i, double weight) {
  if (i >= terms_.size()) throw Error("CostSum::setWeight: no term " + std::to_string(i));
  if (!(weight >= 0.0) || !std::isfinite(weight))
    throw Error("CostSum::setWeight: the weight must be finite and ≥ 0");
  terms_[i].weight = weight;
}

}  // namespace mcop::ocp
