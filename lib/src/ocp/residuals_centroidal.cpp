#include "mcop/ocp/residuals_centroidal.hpp"

#include "mcop/error.hpp"

namespace mcop::ocp {

namespace {

CentroidalTerms& termsOf(ResidualData& d) { return static_cast<ResidualCentroidalData&>(d).terms; }

void requireMass(const Model& m, const char* what) {
  if (!(m.totalMass() > 0.0)) throw Error(std::string(what) + " residual: the model has no mass");
}

}  // namespace

ResidualCentroidalMomentum::ResidualCentroidalMomentum(std::shared_ptr<const StateMultibody> state,
                                                       const Vector6& ref, int nu)
    : Residual(state, 6, nu), ref_(ref) {
  requireMass(state->model(), "centroidal-momentum");
}

std::shared_ptr<ResidualData> ResidualCentroidalMomentum::createData() const {
  return std::make_shared<ResidualCentroidalData>(state_->model(), nr_, state_->ndx(), nu_);
}

void ResidualCentroidalMomentum::calc(ResidualData& d, const ResidualContext& ctx, RefConstVector,
                                      RefConstVector) const {
  CentroidalTerms& t = termsOf(d);
  centroidalMomentum(state_->model(), *ctx.pin, t);
  d.r = t.hg - ref_;
}

void ResidualCentroidalMomentum::calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector,
                                          RefConstVector) const {
  CentroidalTerms& t = termsOf(d);
  centroidalMomentumDerivatives(state_->model(), *ctx.pin, t);
  const int nv = state_->nv();
  d.Rx.leftCols(nv) = t.dhg_dq;
  d.Rx.rightCols(nv) = t.Ag;
}

ResidualCoMVelocity::ResidualCoMVelocity(std::shared_ptr<const StateMultibody> state, const Vector3& ref,
                                         int nu)
    : Residual(state, 3, nu), ref_(ref) {
  requireMass(state->model(), "centre-of-mass velocity");
}

std::shared_ptr<ResidualData> ResidualCoMVelocity::createData() const {
  return std::make_shared<ResidualCentroidalData>(state_->model(), nr_, state_->ndx(), nu_);
}

void ResidualCoMVelocity::calc(ResidualData& d, const ResidualContext& ctx, RefConstVector,
                               RefConstVector) const {
  CentroidalTerms& t = termsOf(d);
  centroidalMomentum(state_->model(), *ctx.pin, t);
  d.r = t.hg.head<3>() / t.mass - ref_;
}

void ResidualCoMVelocity::calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector,
                                   RefConstVector) const {
  CentroidalTerms& t = termsOf(d);
  centroidalMomentumDerivatives(state_->model(), *ctx.pin, t);
  const int nv = state_->nv();
  const double inv = 1.0 / t.mass;
  d.Rx.leftCols(nv) = inv * t.dhg_dq.topRows<3>();
  d.Rx.rightCols(nv) = inv * t.Ag.topRows<3>();
}

}  // namespace mcop::ocp
