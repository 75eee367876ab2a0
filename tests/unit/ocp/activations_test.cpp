// Ar and Arr of the activations against central finite differences of a and Ar.
#include <gtest/gtest.h>

#include "mcop/error.hpp"
#include "mcop/ocp/activations.hpp"
#include "numeric.hpp"

namespace mcop::test {
namespace {

using namespace mcop::ocp;

void checkActivation(const Activation& act, const VectorX& r, const std::string& what) {
  auto d = act.createData();
  act.calc(*d, r);
  act.calcDiff(*d, r);
  const double h = 1e-6;
  auto value = [&](const VectorX& rr) {
    auto dd = act.createData();
    act.calc(*dd, rr);
    return VectorX::Constant(1, dd->a);
  };
  auto grad = [&](const VectorX& rr) -> VectorX {
    auto dd = act.createData();
    act.calcDiff(*dd, rr);
    return dd->Ar;
  };
  const MatrixX Ar = fdVector(r, h, value).transpose();
  expectMatrixNear(d->Ar, Ar, fdTolerance(h, scaleOf(Ar)), what + " Ar");
  const MatrixX Arr = fdVector(r, h, grad);
  expectMatrixNear(MatrixX(d->Arr.asDiagonal()), Arr, fdTolerance(h, scaleOf(Arr)), what + " Arr");
}

TEST(Activations, QuadraticBarrierDerivativesMatchFiniteDifferences) {
  VectorX lb(6), ub(6), r(6);
  lb << -1, -1, -1, -2, -std::numeric_limits<double>::infinity(), 0;
  ub << 1, 1, 1, 2, 0.5, std::numeric_limits<double>::infinity();
  r << -1.7, 0.3, 1.4, 2.5, 0.9, -0.4;  // below, inside, above, above, above, below
  ActivationQuadraticBarrier act(lb, ub);
  checkActivation(act, r, "barrier");
  auto d = act.createData();
  act.calc(*d, r);
  // ½ (0.7² + 0.4² + 0.5² + 0.4² + 0.4²) by hand.
  EXPECT_NEAR(d->a, 0.5 * (0.49 + 0.16 + 0.25 + 0.16 + 0.16), 1e-14);
  ActivationQuadraticBarrier shrunk(lb, ub, 0.5);
  EXPECT_DOUBLE_EQ(shrunk.upper()[0], 0.5);
  EXPECT_DOUBLE_EQ(shrunk.lower()[3], -1.0);
  checkActivation(shrunk, r, "barrier beta 0.5");
  EXPECT_THROW(ActivationQuadraticBarrier(ub, lb), Error);
}

TEST(Activations, QuadraticBarrierIsZeroInside) {
  ActivationQuadraticBarrier act(VectorX::Constant(3, -1.0), VectorX::Constant(3, 1.0));
  auto d = act.createData();
  const VectorX r = VectorX::Constant(3, 0.5);
  act.calc(*d, r);
  act.calcDiff(*d, r);
  EXPECT_EQ(d->a, 0.0);
  EXPECT_EQ(d->Ar.norm(), 0.0);
  EXPECT_EQ(d->Arr.norm(), 0.0);
}

TEST(Activations, SmoothAbsDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(11);
  for (double eps : {1e-4, 1e-2, 1.0}) {
    ActivationSmoothAbs act(5, eps);
    checkActivation(act, randomVector(rng, 5), "smooth abs eps " + std::to_string(eps));
  }
  // Far from 0, a ≈ ‖r‖₁.
  ActivationSmoothAbs act(2, 1e-8);
  auto d = act.createData();
  act.calc(*d, Vector2(3.0, -4.0));
  EXPECT_NEAR(d->a, 7.0, 1e-8);
}

}  // namespace
}  // namespace mcop::test
