#pragma once
/// \file residuals_centroidal.hpp
/// Residuals of the centroidal momentum (algorithms/centroidal.hpp), Crocoddyl's
/// ResidualModelCentroidalMomentum and ResidualModelCoMVelocity: they read oMi and v (calc) and
/// the world Jacobian J (calcDiff) of the shared workspace and keep their own terms.
#include "mcop/algorithms/centroidal.hpp"
#include "mcop/ocp/residual.hpp"

namespace mcop::ocp {

struct ResidualCentroidalData : ResidualData {
  ResidualCentroidalData(const Model& model, int nr, int ndx, int nu)
      : ResidualData(nr, ndx, nu, model.nv), terms(model) {}
  CentroidalTerms terms;
};

/// r = h_G − h_ref (6: [p; L_G], the linear momentum and the angular momentum about the centre of
/// mass, world axes), Rx = [∂h_G/∂q, A_G].
class ResidualCentroidalMomentum : public Residual {
 public:
  ResidualCentroidalMomentum(std::shared_ptr<const StateMultibody> state, const Vector6& ref, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  std::shared_ptr<ResidualData> createData() const override;
  std::string name() const override { return "centroidal_momentum"; }
  bool framesRead(std::vector<int>&) const override { return true; }  // none

 private:
  Vector6 ref_;
};

/// r = ċ − ċ_ref (3, world): the velocity of the centre of mass p / m, Rx = [∂p/∂q, A_G,lin] / m.
class ResidualCoMVelocity : public Residual {
 public:
  ResidualCoMVelocity(std::shared_ptr<const StateMultibody> state, const Vector3& ref, int nu);
  void calc(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
            RefConstVector u) const override;
  void calcDiff(ResidualData& d, const ResidualContext& ctx, RefConstVector x,
                RefConstVector u) const override;
  std::shared_ptr<ResidualData> createData() const override;
  std::string name() const override { return "com_velocity"; }
  bool framesRead(std::vector<int>&) const override { return true; }  // none

 private:
  Vector3 ref_;
};

}  // namespace mcop::ocp
