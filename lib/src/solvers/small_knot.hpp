#pragma once
// Fixed-size Riccati steps for the knots of small fixed-base robots (an arm of 6 or 7 joints:
// ndx 12 / nu 6, ndx 14 / nu 7). At these sizes a knot's sweep costs a few thousand flops, and
// Eigen's dynamic-size products spend more time choosing, blocking and packing than multiplying
// (the GEMM kernels and their packing were two thirds of the kinova reach's backward pass). With
// the sizes known at compile time every product is a coefficient-based loop the compiler unrolls,
// the temporaries live on the stack, and Quu's Cholesky factor and its solves are plain loops.
// The numbers are the generic sweep's to rounding (tests/unit/problem/small_knot_test.cpp).
//
// Private to the solver (lib/src): SolverDDP::backwardPass picks a kernel per knot at
// construction, by (ndx, nu).
#include <Eigen/Core>

#include "mcop/ocp/action.hpp"

namespace mcop::solvers::detail {

struct SmallKnot {
  /// The Q terms of one knot from its derivatives d and the next knot's V'x, V'xx. dt > 0: Fx and
  /// Fu have semi-implicit Euler's structure on a fixed base (ocp::DynamicsStructure with lie 0:
  /// Fx = E + P G, Fu = P H, P = [dt I; I], E = [I 0; 0 0]); dt = 0: dense.
  void (*q)(const ocp::ActionData& d, double dt, const MatrixX& Vxx, const VectorX& Vx, VectorX& Qx,
            VectorX& Qu, MatrixX& Qxx, MatrixX& Quu, MatrixX& Qux);
  /// k = −Quu⁻¹ Qu, K = −Quu⁻¹ Qux by Cholesky (Quu's lower triangle); false if Quu is not
  /// positive definite (k and K are then left unspecified).
  bool (*gains)(const MatrixX& Quu, const VectorX& Qu, const MatrixX& Qux, VectorX& k, MatrixX& K);
  /// The value of the policy: Quuk = Quu k, Vx = Qx + Kᵀ (Quu k + Qu) + Quxᵀ k,
  /// Vxx = Qxx + Quxᵀ K (its upper triangle mirrored) + reg I, then the gap term Vx += Vxx fs.
  void (*value)(const VectorX& Qx, const VectorX& Qu, const MatrixX& Qxx, const MatrixX& Quu,
                const MatrixX& Qux, const VectorX& k, const MatrixX& K, const VectorX& fs,
                double reg, VectorX& Quuk, VectorX& Vx, MatrixX& Vxx);
  int ndx, nu;
};

/// The kernel for knots of ndx × nu, or nullptr if there is none for these sizes.
const SmallKnot* smallKnot(Eigen::Index ndx, Eigen::Index nu);

}  // namespace mcop::solvers::detail
