#pragma once
/// \file integrator.hpp
/// Discrete action models from differential ones.
#include "mcop/ocp/action.hpp"
#include "mcop/ocp/diff_action.hpp"

namespace mcop::ocp {

struct IntegratedActionData : ActionData {
  IntegratedActionData(int nx, int ndx, int nu, std::shared_ptr<DiffActionData> diff, double dt = 0.0,
                       int lie = 0);
  /// Fx = E + P G, Fu = P H (DynamicsStructure), from the integrator's own Jq, Jv.
  DynamicsStructure structure() const override {
    return {static_cast<int>(vnext.size()), lie, dt, &Jq, &Jv};
  }
  std::shared_ptr<DiffActionData> diff;
  double dt = 0.0;  ///< the model's time step
  int lie = 0;      ///< the state's liePrefix
  VectorX vnext;   ///< nv
  VectorX dq;      ///< nv: vnext·dt
  MatrixX Jq, Jv;  ///< nv × nv: dIntegrate w.r.t. q and v at (q, vnext·dt)
  MatrixX dvn_dx;  ///< nv × ndx
};

/// Semi-implicit Euler: v⁺ = v + a(x, u)·dt, q⁺ = q ⊕ v⁺·dt; running cost dt·ℓ(x, u); terminal
/// cost ℓ_T(x) (dt = 0 builds a terminal model).
class IntegratedActionEuler : public ActionModel {
 public:
  IntegratedActionEuler(std::shared_ptr<DiffActionModel> diff, double dt);
  void calc(ActionData& data, RefConstVector x, RefConstVector u) const override;
  void calc(ActionData& data, RefConstVector x) const override;
  void calcDiff(ActionData& data, RefConstVector x, RefConstVector u) const override;
  void calcDiff(ActionData& data, RefConstVector x) const override;
  std::shared_ptr<ActionData> createData() const override;
  void quasiStatic(ActionData& data, RefVector u, RefConstVector x) const override;
  double dt() const override { return dt_; }
  std::string name() const override { return "euler"; }
  const DiffActionModel& differential() const { return *diff_; }

 private:
  std::shared_ptr<DiffActionModel> diff_;
  double dt_;
};

}  // namespace mcop::ocp
