#include "mcop/solvers/box_qp.hpp"

#include <algorithm>
#include <cmath>

#include "cholesky_lower.hpp"

namespace mcop::solvers {

BoxQP::BoxQP(int n, int maxIter)
    : n_(n),
      maxIter_(maxIter),
      x_(VectorX::Zero(n)),
      xn_(VectorX::Zero(n)),
      grad_(VectorX::Zero(n)),
      dir_(VectorX::Zero(n)),
      Hx_(VectorX::Zero(n)),
      Hxn_(VectorX::Zero(n)),
      work_(VectorX::Zero(n)),
      L_(MatrixX::Zero(n, n)),
      free_(n, 0),
      clamped_(n, 0) {}

// Clamped: at the lower bound with ∂/∂x_i > 0 or at the upper bound with ∂/∂x_i < 0
// (Tassa et al. 2014 eq. 16); all other variables are free.
void BoxQP::classify(RefConstVector lb, RefConstVector ub) {
  nf_ = 0;
  for (int i = 0; i < n_; ++i) {
    const bool c = (x_[i] <= lb[i] && grad_[i] > 0.0) || (x_[i] >= ub[i] && grad_[i] < 0.0);
    clamped_[i] = c ? 1 : 0;
    if (!c) free_[nf_++] = i;
  }
}

// H_ff = L Lᵀ (Cholesky–Banachiewicz on the gathered free block).
bool BoxQP::factorFree(RefConstMatrix H) {
  for (int j = 0; j < nf_; ++j)
    for (int i = j; i < nf_; ++i) L_(i, j) = H(free_[i], free_[j]);
  return detail::factorLowerInPlace(L_, nf_);
}

void BoxQP::solveFree(RefVector v) const {
  for (int i = 0; i < nf_; ++i) {  // L y = v
    double t = v[i];
    for (int p = 0; p < i; ++p) t -= L_(i, p) * v[p];
    v[i] = t / L_(i, i);
  }
  for (int i = nf_ - 1; i >= 0; --i) {  // Lᵀ x = y
    double t = v[i];
    for (int p = i + 1; p < nf_; ++p) t -= L_(p, i) * v[p];
    v[i] = t / L_(i, i);
  }
}

BoxQPStatus BoxQP::solve(RefConstMatrix H, RefConstVector g, RefConstVector lb,
                         RefConstVector ub, RefConstVector x0) {
  BoxQPStatus status = BoxQPStatus::MaxIterations;
  x_ = x0.cwiseMax(lb).cwiseMin(ub);
  Hx_.noalias() = H * x_;
  value_ = 0.5 * x_.dot(Hx_) + g.dot(x_);
  for (iters_ = 0; iters_ < maxIter_; ++iters_) {
    grad_ = g + Hx_;
    classify(lb, ub);
    if (nf_ == 0) {
      status = BoxQPStatus::AllClamped;
      break;
    }
    // Stationarity on the free variables, relative to the size of the terms of the gradient.
    double gmax = 0.0;
    for (int i = 0; i < nf_; ++i) gmax = std::max(gmax, std::abs(grad_[free_[i]]));
    const double scale = 1.0 + g.lpNorm<Eigen::Infinity>() + Hx_.lpNorm<Eigen::Infinity>();
    if (gmax <= thGrad_ * scale) {
      status = BoxQPStatus::Converged;
      break;
    }
    if (!factorFree(H)) return BoxQPStatus::NotPositiveDefinite;
    // Newton direction on the free set with the clamped variables fixed: Δx_f = −H_ff⁻¹ ∇_f.
    for (int i = 0; i < nf_; ++i) work_[i] = grad_[free_[i]];
    solveFree(work_);
    dir_.setZero();
    for (int i = 0; i < nf_; ++i) dir_[free_[i]] = -work_[i];
    const double slope = grad_.dot(dir_);  // < 0
    // Projected Armijo search: v(Π(x + s Δx)) − v(x) ≤ σ s ∇ᵀΔx.
    double step = 1.0;
    bool decreased = false;
    double vn = value_;
    while (step >= minStep_) {
      xn_ = (x_ + step * dir_).cwiseMax(lb).cwiseMin(ub);
      Hxn_.noalias() = H * xn_;
      vn = 0.5 * xn_.dot(Hxn_) + g.dot(xn_);
      if (vn - value_ <= armijo_ * step * slope) {
        decreased = true;
        break;
      }
      step *= stepDec_;
    }
    if (!decreased) {
      status = BoxQPStatus::SmallStep;
      break;
    }
    x_ = xn_;
    Hx_ = Hxn_;
    value_ = vn;
  }
  // Free set and factor of the returned point (for the feedback gains).
  grad_ = g + Hx_;
  classify(lb, ub);
  if (nf_ > 0 && !factorFree(H)) return BoxQPStatus::NotPositiveDefinite;
  return status;
}

void BoxQP::freeSolve(RefConstMatrix B, RefMatrix out) {
  out.setZero();
  for (Eigen::Index c = 0; c < B.cols(); ++c) {
    for (int i = 0; i < nf_; ++i) work_[i] = B(free_[i], c);
    solveFree(work_);
    for (int i = 0; i < nf_; ++i) out(free_[i], c) = -work_[i];
  }
}

}  // namespace mcop::solvers
