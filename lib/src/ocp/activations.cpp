#include "mcop/ocp/activations.hpp"

#include <cmath>
#include <limits>

#include "mcop/error.hpp"

namespace mcop::ocp {

ActivationQuadraticBarrier::ActivationQuadraticBarrier(const VectorX& lb, const VectorX& ub,
                                                       double beta)
    : Activation(static_cast<int>(lb.size())), lb_(lb), ub_(ub) {
  if (ub.size() != lb.size())
    throw Error("quadratic barrier: lower bound of size " + std::to_string(lb.size()) +
                ", upper bound of size " + std::to_string(ub.size()));
  if ((lb.array() > ub.array()).any()) throw Error("quadratic barrier: a lower bound exceeds its upper bound");
  if (!(beta > 0.0 && beta <= 1.0)) throw Error("quadratic barrier: beta must be in (0, 1]");
  if (beta < 1.0) {
    // Crocoddyl's ActivationBounds: shrink the box about its centre (finite bounds only).
    for (Eigen::Index i = 0; i < lb_.size(); ++i) {
      if (!std::isfinite(lb_[i]) || !std::isfinite(ub_[i])) continue;
      const double m = 0.5 * (lb_[i] + ub_[i]), h = 0.5 * (ub_[i] - lb_[i]);
      lb_[i] = m - beta * h;
      ub_[i] = m + beta * h;
    }
  }
}

// a = ½ Σ max(0, r − ub)² + max(0, lb − r)² (Crocoddyl quadratic-barrier.hpp).
void ActivationQuadraticBarrier::calc(ActivationData& d, RefConstVector r) const {
  double a = 0.0;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double above = std::max(0.0, r[i] - ub_[i]), below = std::max(0.0, lb_[i] - r[i]);
    a += above * above + below * below;
  }
  d.a = 0.5 * a;
}

void ActivationQuadraticBarrier::calcDiff(ActivationData& d, RefConstVector r) const {
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double above = std::max(0.0, r[i] - ub_[i]), below = std::max(0.0, lb_[i] - r[i]);
    d.Ar[i] = above - below;
    d.Arr[i] = (r[i] > ub_[i] || r[i] < lb_[i]) ? 1.0 : 0.0;
  }
}

ActivationSmoothAbs::ActivationSmoothAbs(int nr, double eps) : Activation(nr), eps_(eps) {
  if (!(eps > 0.0) || !std::isfinite(eps)) throw Error("smooth abs activation: eps must be > 0");
}

// a = Σ √(ε + r²) (Crocoddyl smooth-1norm.hpp).
void ActivationSmoothAbs::calc(ActivationData& d, RefConstVector r) const {
  d.a = (r.array().square() + eps_).sqrt().sum();
}

// Ar = r / √(ε + r²),  Arr = ε / (ε + r²)^{3/2}.
void ActivationSmoothAbs::calcDiff(ActivationData& d, RefConstVector r) const {
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double s = std::sqrt(eps_ + r[i] * r[i]);
    d.Ar[i] = r[i] / s;
    d.Arr[i] = eps_ / (s * s * s);
  }
}

}  // namespace mcop::ocp
