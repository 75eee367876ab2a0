#pragma once
// The single formulation's augmented Lagrangian (problem.hpp, FormulationSpec): internal to
// mcop_problem (build.cpp builds its terms, formulation.cpp runs it).
#include <memory>
#include <vector>

#include "mcop/ocp/costs.hpp"
#include "mcop/ocp/residual.hpp"
#include "mcop/problem/problem.hpp"
#include "mcop/solvers/ddp.hpp"

namespace mcop::problem::detail {

/// One held point at one knot: the cost term ρ/2 ‖W (p(q_k) − (p_ref − y/ρ))‖² of `costs`, term
/// `term`, whose residual is `residual` (W = diag(1, 0, 1) for a planar contact, else I).
struct HoldTerm {
  int knot = 0;  ///< the state x_knot the term is evaluated at
  int frame = 0;
  bool planar = false;
  Vector3 reference = Vector3::Zero();  ///< p_ref: the point's position in the initial state
  std::shared_ptr<ocp::CostSum> costs;
  std::size_t term = 0;
  std::shared_ptr<ocp::ResidualFrameTranslation> residual;
};

/// The constraints h_i = W (p_i(q_k) − p_ref) = 0 by the method of multipliers (Hestenes 1969;
/// Nocedal & Wright, Numerical Optimization, §17.3): each inner solve minimises
///   J(x, u) + Σ_i ρ/2 ‖h_i + y_i/ρ‖²,
/// then y_i ← y_i + ρ h_i, and ρ ← growth ρ when ‖h‖∞ did not fall below ¼ of the round before,
/// until ‖h‖∞ ≤ tolerance or the rounds are spent.
class AugmentedLagrangian : public solvers::OuterLoop {
 public:
  AugmentedLagrangian(std::shared_ptr<const Model> model, const FormulationSpec& spec,
                      std::vector<HoldTerm> terms);
  void reset() override;
  bool update(const std::vector<VectorX>& xs, const std::vector<VectorX>& us) override;
  int rounds() const override { return rounds_; }
  double violation() const override { return violation_; }
  double penalty() const override { return rho_; }

 private:
  /// ‖h‖∞ at xs, each h_i into h_[i].
  double constraints(const std::vector<VectorX>& xs);
  void apply();
  std::shared_ptr<const Model> model_;
  Data data_;
  FormulationSpec spec_;
  std::vector<HoldTerm> terms_;
  std::vector<Vector3> y_, h_;
  double rho_ = 0.0, violation_ = 0.0, previous_ = 0.0;
  int rounds_ = 0;
};

}  // namespace mcop::problem::detail
