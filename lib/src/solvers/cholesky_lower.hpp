#pragma once
// L Lᵀ = A for the leading n × n block of a small symmetric matrix, in place (private to the
// solvers: the box QP's free block, the fixed-size sweep's Quu).
#include <Eigen/Core>
#include <cmath>

namespace mcop::solvers::detail {

/// Cholesky–Banachiewicz on the lower triangle of L's leading n × n block, which holds A on entry
/// and its factor on return (the strict upper triangle is neither read nor written). False if A is
/// not positive definite or not finite (L is then left part-way).
template <class Derived>
bool factorLowerInPlace(Eigen::MatrixBase<Derived>& L, int n) {
  for (int j = 0; j < n; ++j) {
    double s = L(j, j);
    for (int p = 0; p < j; ++p) s -= L(j, p) * L(j, p);
    if (!(s > 0.0) || !std::isfinite(s)) return false;
    const double ljj = std::sqrt(s);
    L(j, j) = ljj;
    for (int i = j + 1; i < n; ++i) {
      double t = L(i, j);
      for (int p = 0; p < j; ++p) t -= L(i, p) * L(j, p);
      L(i, j) = t / ljj;
    }
  }
  return true;
}

}  // namespace mcop::solvers::detail
