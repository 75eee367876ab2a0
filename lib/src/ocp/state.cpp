#include "mcop/ocp/state.hpp"

#include "mcop/error.hpp"
#include "mcop/multibody/configuration.hpp"

namespace mcop::ocp {

void StateVector::integrate(RefConstVector x, RefConstVector dx, RefVector out) const {
  out = x + dx;
}
void StateVector::diff(RefConstVector x0, RefConstVector x1, RefVector out) const { out = x1 - x0; }
void StateVector::Jintegrate(RefConstVector, RefConstVector, RefMatrix J, Jac) const {
  J.setIdentity();
}
void StateVector::Jdiff(RefConstVector, RefConstVector, RefMatrix J, Jac which) const {
  J.setIdentity();
  if (which == Jac::First) J = -J;
}

StateMultibody::StateMultibody(std::shared_ptr<const Model> model)
    : State(model ? model->nq + model->nv : 0, model ? 2 * model->nv : 0), model_(std::move(model)) {
  if (!model_) throw Error("StateMultibody: null model");
  liePrefix_ = mcop::liePrefix(*model_);
}

VectorX StateMultibody::zero() const {
  VectorX x = VectorX::Zero(nx());
  x.head(nq()) = neutral(*model_);
  return x;
}

// x ⊕ dx = [q ⊕ dq; v + dv].
void StateMultibody::integrate(RefConstVector x, RefConstVector dx, RefVector out) const {
  const int nq_ = nq(), nv_ = nv();
  mcop::integrate(*model_, x.head(nq_), dx.head(nv_), out.head(nq_));
  out.tail(nv_) = x.tail(nv_) + dx.tail(nv_);
}

// x1 ⊖ x0 = [q1 ⊖ q0; v1 − v0].
void StateMultibody::diff(RefConstVector x0, RefConstVector x1, RefVector out) const {
  const int nq_ = nq(), nv_ = nv();
  mcop::difference(*model_, x0.head(nq_), x1.head(nq_), out.head(nv_));
  out.tail(nv_) = x1.tail(nv_) - x0.tail(nv_);
}

void StateMultibody::Jintegrate(RefConstVector x, RefConstVector dx, RefMatrix J, Jac which) const {
  const int nq_ = nq(), nv_ = nv();
  J.setZero();
  mcop::dIntegrate(*model_, x.head(nq_), dx.head(nv_), J.topLeftCorner(nv_, nv_),
                   which == Jac::First ? Argument::First : Argument::Second);
  J.bottomRightCorner(nv_, nv_).setIdentity();
}

void StateMultibody::Jdiff(RefConstVector x0, RefConstVector x1, RefMatrix J, Jac which) const {
  const int nq_ = nq(), nv_ = nv();
  J.setZero();
  mcop::dDifference(*model_, x0.head(nq_), x1.head(nq_), J.topLeftCorner(nv_, nv_),
                    which == Jac::First ? Argument::First : Argument::Second);
  J.bottomRightCorner(nv_, nv_).setIdentity();
  if (which == Jac::First) J.bottomRightCorner(nv_, nv_) *= -1.0;
}

}  // namespace mcop::ocp
