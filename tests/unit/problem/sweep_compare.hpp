#pragma once
// Two backward passes compared knot by knot (structured_backward_test.cpp, small_knot_test.cpp):
// the sweeps of two solvers on one problem, which sum in different orders.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "mcop/solvers/ddp.hpp"

namespace mcop::problem {

inline double relErr(const MatrixX& a, const MatrixX& b) {
  const double scale = std::max(1.0, std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()));
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

// Both solvers on one problem (so on the same derivatives), d the reference sweep. The two sweeps sum in different orders, and the sweep carries each knot's rounding upstream
// (about 1e-10 relative after the biped's 150 knots); a wrong term shows at 1e-3 and above.
inline void expectSameSweep(const solvers::SolverDDP& s, const solvers::SolverDDP& d, const std::string& where) {
  double worst = 0.0;
  for (int k = 0; k < s.T(); ++k) {
    const std::string at = where + ", knot " + std::to_string(k);
    const double e = std::max({relErr(s.Qxx()[k], d.Qxx()[k]), relErr(s.Qx()[k], d.Qx()[k]),
                               relErr(s.Vxx()[k], d.Vxx()[k]), relErr(s.Vx()[k], d.Vx()[k])});
    EXPECT_LT(e, 1e-8) << at << ": Qxx, Qx, Vxx or Vx";
    worst = std::max(worst, e);
    if (s.k()[k].size() == 0) continue;
    const double f = std::max({relErr(s.Quu()[k], d.Quu()[k]), relErr(s.Qux()[k], d.Qux()[k]),
                               relErr(s.Qu()[k], d.Qu()[k])});
    EXPECT_LT(f, 1e-8) << at << ": Quu, Qux or Qu";
    // the gains solve with Quu: the Q terms' rounding grows with its condition number
    const Eigen::JacobiSVD<MatrixX> svd(d.Quu()[k]);
    const double cond = svd.singularValues()(0) / svd.singularValues().tail(1)(0);
    const double g = std::max(relErr(s.K()[k], d.K()[k]), relErr(s.k()[k], d.k()[k]));
    EXPECT_LT(g, 1e-8 * std::max(1.0, cond)) << at << ": K or k (cond(Quu) = " << cond << ")";
    worst = std::max(worst, f);
  }
  EXPECT_NEAR(s.d1(), d.d1(), 1e-8 * std::max(1.0, std::abs(d.d1()))) << where;
  EXPECT_NEAR(s.d2(), d.d2(), 1e-8 * std::max(1.0, std::abs(d.d2()))) << where;
  ::testing::Test::RecordProperty(where, std::to_string(worst));
}

}  // namespace mcop::problem
