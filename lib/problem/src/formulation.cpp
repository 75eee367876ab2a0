// The formulations of a contact plan (problem.hpp, FormulationSpec): the single formulation's
// augmented Lagrangian, and the physical-consistency measure both are judged by.
#include "formulation.hpp"

#include <algorithm>
#include <limits>

#include "mcop/algorithms/kinematics.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"

namespace mcop::problem {

namespace detail {

AugmentedLagrangian::AugmentedLagrangian(std::shared_ptr<const Model> model, const FormulationSpec& spec,
                                         std::vector<HoldTerm> terms)
    : model_(std::move(model)), data_(*model_), spec_(spec), terms_(std::move(terms)),
      y_(terms_.size(), Vector3::Zero()), h_(terms_.size(), Vector3::Zero()) {
  reset();
}

void AugmentedLagrangian::reset() {
  for (auto& y : y_) y.setZero();
  rho_ = spec_.penalty;
  violation_ = 0.0;
  previous_ = std::numeric_limits<double>::infinity();
  rounds_ = 0;
  apply();
}

// target = p_ref − y/ρ, weight ρ: the term is ρ/2 ‖W (p − p_ref) + y/ρ‖² (W y = y: y = Σ ρ W h).
void AugmentedLagrangian::apply() {
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    terms_[i].residual->setTarget(terms_[i].reference - y_[i] / rho_);
    terms_[i].costs->setWeight(terms_[i].term, rho_);
  }
}

double AugmentedLagrangian::constraints(const std::vector<VectorX>& xs) {
  const Model& m = *model_;
  double worst = 0.0;
  int lastKnot = -1;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const HoldTerm& t = terms_[i];
    if (t.knot != lastKnot) {
      forwardKinematics(m, data_, xs[static_cast<std::size_t>(t.knot)].head(m.nq));
      lastKnot = t.knot;
    }
    h_[i] = updateFramePlacement(m, data_, t.frame).p - t.reference;
    if (t.planar) h_[i].y() = 0.0;
    worst = std::max(worst, h_[i].lpNorm<Eigen::Infinity>());
  }
  return worst;
}

bool AugmentedLagrangian::update(const std::vector<VectorX>& xs, const std::vector<VectorX>&) {
  violation_ = constraints(xs);
  if (violation_ <= spec_.tolerance || rounds_ >= spec_.rounds) return false;
  for (std::size_t i = 0; i < terms_.size(); ++i) y_[i] += rho_ * h_[i];
  if (violation_ > 0.25 * previous_) rho_ = std::min(rho_ * spec_.growth, spec_.maxPenalty);
  previous_ = violation_;
  ++rounds_;
  apply();
  return true;
}

}  // namespace detail

namespace {

const ocp::DiffActionContactFwd* contactModelOf(const ocp::ActionModel& m) {
  const ocp::DiffActionModel* dm = nullptr;
  if (auto* e = dynamic_cast<const ocp::IntegratedActionEuler*>(&m)) dm = &e->differential();
  if (auto* r = dynamic_cast<const ocp::IntegratedActionRK4*>(&m)) dm = &r->differential();
  return dynamic_cast<const ocp::DiffActionContactFwd*>(dm);
}

bool sameHeld(const std::vector<HeldPoint>& a, const std::vector<HeldPoint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].frame != b[i].frame) return false;
  return true;
}

}  // namespace

std::vector<std::vector<HeldPoint>> heldPoints(const BuiltProblem& b) {
  std::vector<std::vector<HeldPoint>> held;
  for (const auto& m : b.problem->runningModels()) {
    held.emplace_back();
    if (const auto* cm = contactModelOf(*m))
      for (const auto& k : cm->contacts())
        if (!k.isLoop()) held.back().push_back({k.frame, k.type == ContactType::Planar});
  }
  return held;
}

double physicalConsistency(const BuiltProblem& b, const std::vector<VectorX>& xs) {
  return physicalConsistency(*b.model, heldPoints(b), xs);
}

double physicalConsistency(const Model& m, const std::vector<std::vector<HeldPoint>>& held,
                           const std::vector<VectorX>& xs) {
  Data d(m);
  const auto positions = [&](std::size_t j, const std::vector<HeldPoint>& pts, std::vector<Vector3>& out) {
    forwardKinematics(m, d, xs[j].head(m.nq));
    out.clear();
    for (const auto& p : pts) out.push_back(updateFramePlacement(m, d, p.frame).p);
  };
  double worst = 0.0;
  std::vector<Vector3> ref, now;
  std::size_t k = 0;
  while (k < held.size()) {
    if (held[k].empty()) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end + 1 < held.size() && sameHeld(held[end + 1], held[k])) ++end;
    positions(k, held[k], ref);
    for (std::size_t j = k + 1; j <= end + 1 && j < xs.size(); ++j) {
      positions(j, held[k], now);
      for (std::size_t i = 0; i < now.size(); ++i) {
        Vector3 e = now[i] - ref[i];
        if (held[k][i].planar) e.y() = 0.0;
        worst = std::max(worst, e.lpNorm<Eigen::Infinity>());
      }
    }
    k = end + 1;
  }
  return worst;
}

}  // namespace mcop::problem
