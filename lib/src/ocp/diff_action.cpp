#include "mcop/ocp/diff_action.hpp"

#include <limits>

#include <Eigen/QR>

#include "mcop/algorithms/aba.hpp"
#include "mcop/algorithms/aba_derivatives.hpp"
#include "mcop/algorithms/jacobian.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/algorithms/rnea.hpp"
#include "mcop/error.hpp"

namespace mcop::ocp {

DiffActionData::DiffActionData(const Model& model, int nu, const std::shared_ptr<CostData>& c,
                               const std::vector<RigidContact>* contacts)
    : pin(model), costs(c), xout(VectorX::Zero(model.nv)), Fx(MatrixX::Zero(model.nv, 2 * model.nv)),
      Fu(MatrixX::Zero(model.nv, nu)), tau(VectorX::Zero(model.nv)) {
  if (contacts) contact = std::make_unique<ContactData>(model, *contacts);
  ctx.pin = &pin;
  ctx.contacts = contacts;
  ctx.contactData = contact.get();
}

DiffActionModel::DiffActionModel(std::shared_ptr<StateMultibody> state, Actuation actuation,
                                 std::shared_ptr<CostSum> costs, int extraControls)
    : state_(std::move(state)), actuation_(std::move(actuation)), costs_(std::move(costs)),
      nu_(actuation_.nu() + extraControls) {
  if (!state_ || !costs_) throw Error("differential action model: null state or costs");
  if (costs_->nu() != nu_)
    throw Error("differential action model: the costs are built for nu = " +
                std::to_string(costs_->nu()) + ", the model has nu = " + std::to_string(nu_) +
                (extraControls ? " (" + std::to_string(actuation_.nu()) + " torques and " +
                                     std::to_string(extraControls) + " contact forces)"
                               : std::string()));
  zeroU_ = VectorX::Zero(nu_);
}

void DiffActionModel::controlLimits(VectorX& lower, VectorX& upper) const {
  actuation_.effortLimits(state_->model(), lower, upper);
}

std::shared_ptr<DiffActionData> DiffActionModel::createData() const {
  return std::make_shared<DiffActionData>(state_->model(), nu(), costs_->createData(), nullptr);
}

void DiffActionModel::placeCostFrames(DiffActionData& d) const {
  const Model& m = state_->model();
  if (const std::vector<int>* frames = costs_->framesRead())
    updateFramePlacements(m, d.pin, *frames);
  else
    updateFramePlacements(m, d.pin);
}

// Terminal knots: kinematics at (q, v), costs with u = 0 (terminal residuals ignore u).
void DiffActionModel::calcTerminal(DiffActionData& d, RefConstVector x) const {
  const Model& m = state_->model();
  forwardKinematics(m, d.pin, x.head(m.nq), x.tail(m.nv));
  placeCostFrames(d);
  costs_->calc(*d.costs, d.ctx, x, zeroU_);
  d.cost = d.costs->cost;
}

void DiffActionModel::calcDiffTerminal(DiffActionData& d, RefConstVector x) const {
  const Model& m = state_->model();
  computeJointJacobians(m, d.pin, x.head(m.nq));
  costs_->calcDiff(*d.costs, d.ctx, x, zeroU_);
}

// Gravity compensation on the actuated dofs: u = g(q) restricted to them (exact when fully
// actuated; the best a floating base can do without contacts).
void DiffActionModel::quasiStatic(DiffActionData& d, RefVector u, RefConstVector x) const {
  const Model& m = state_->model();
  const VectorX& g = computeGeneralizedGravity(m, d.pin, x.head(m.nq));
  const std::vector<int>& dofs = actuation_.dofs();
  for (std::size_t i = 0; i < dofs.size(); ++i) u[static_cast<Eigen::Index>(i)] = g[dofs[i]];
}

DiffActionFreeFwd::DiffActionFreeFwd(std::shared_ptr<StateMultibody> state, Actuation actuation,
                                     std::shared_ptr<CostSum> costs)
    : DiffActionModel(std::move(state), std::move(actuation), std::move(costs)) {}

void DiffActionFreeFwd::calc(DiffActionData& d, RefConstVector x, RefConstVector u) const {
  const Model& m = state_->model();
  actuation_.calc(d.tau, u);
  d.xout = aba(m, d.pin, x.head(m.nq), x.tail(m.nv), d.tau);
  placeCostFrames(d);
  costs_->calc(*d.costs, d.ctx, x, u);
  d.cost = d.costs->cost;
}

// Fx = [∂v̇/∂q, ∂v̇/∂v], Fu = M⁻¹ S (the actuated columns of M⁻¹).
void DiffActionFreeFwd::calcDiff(DiffActionData& d, RefConstVector x, RefConstVector u) const {
  const Model& m = state_->model();
  computeABADerivatives(m, d.pin, x.head(m.nq), x.tail(m.nv), d.tau);
  d.Fx.leftCols(m.nv) = d.pin.ddq_dq;
  d.Fx.rightCols(m.nv) = d.pin.ddq_dv;
  const std::vector<int>& dofs = actuation_.dofs();
  for (std::size_t i = 0; i < dofs.size(); ++i)
    d.Fu.col(static_cast<Eigen::Index>(i)) = d.pin.ddq_dtau.col(dofs[i]);
  costs_->calcDiff(*d.costs, d.ctx, x, u);
}

DiffActionContactFwd::DiffActionContactFwd(std::shared_ptr<StateMultibody> state,
                                           Actuation actuation, std::shared_ptr<CostSum> costs,
                                           std::vector<RigidContact> contacts, double damping)
    : DiffActionContactFwd(std::move(state), std::move(actuation), std::move(costs),
                           std::move(contacts), damping, false) {}

namespace {
int contactRowsOf(const std::vector<RigidContact>& contacts) {
  int n = 0;
  for (const auto& k : contacts) n += k.dim();
  return n;
}
}  // namespace

DiffActionContactFwd::DiffActionContactFwd(std::shared_ptr<StateMultibody> state,
                                           Actuation actuation, std::shared_ptr<CostSum> costs,
                                           std::vector<RigidContact> contacts, double damping,
                                           bool forcesAsControls)
    // (the base is built first, from the parameter `contacts`, before contacts_ takes it over)
    : DiffActionModel(std::move(state), std::move(actuation), std::move(costs),
                      forcesAsControls ? contactRowsOf(contacts) : 0),
      contacts_(std::move(contacts)), damping_(damping), nc_(contactRowsOf(contacts_)) {
  if (contacts_.empty()) throw Error("contact dynamics: no contact (use free dynamics)");
}

std::shared_ptr<DiffActionData> DiffActionContactFwd::createData() const {
  return std::make_shared<DiffActionData>(state_->model(), nu(), costs_->createData(), &contacts_);
}

void DiffActionContactFwd::calc(DiffActionData& d, RefConstVector x, RefConstVector u) const {
  const Model& m = state_->model();
  actuation_.calc(d.tau, u);
  // A rank-deficient contact set leaves the unconstrained motion (status value, no throw).
  contactDynamics(m, d.pin, contacts_, *d.contact, x.head(m.nq), x.tail(m.nv), d.tau, damping_);
  d.xout = d.contact->ddq;
  placeCostFrames(d);
  costs_->calc(*d.costs, d.ctx, x, u);
  d.cost = d.costs->cost;
}

void DiffActionContactFwd::quasiStatic(DiffActionData& d, RefVector u, RefConstVector x) const {
  const Model& m = state_->model();
  const VectorX q = x.head(m.nq);
  const VectorX g = computeGeneralizedGravity(m, d.pin, q);
  // A scratch ContactData: the knot's own would capture its contact references here, at a state
  // that may not be where the contact is made.
  ContactData scratch(m, contacts_);
  contactDynamics(m, d.pin, contacts_, scratch, q, VectorX::Zero(m.nv), g);
  const std::vector<int>& dofs = actuation_.dofs();
  const Eigen::Index nu = static_cast<Eigen::Index>(dofs.size());
  MatrixX A = MatrixX::Zero(m.nv, nu + scratch.nc);
  for (Eigen::Index i = 0; i < nu; ++i) A(dofs[static_cast<std::size_t>(i)], i) = 1.0;
  A.rightCols(scratch.nc) = scratch.Jc.transpose();
  const VectorX sol = A.completeOrthogonalDecomposition().solve(g);
  u = sol.head(u.size());
}

void DiffActionContactFwd::calcDiff(DiffActionData& d, RefConstVector x, RefConstVector u) const {
  const Model& m = state_->model();
  contactDynamicsDerivatives(m, d.pin, contacts_, *d.contact, x.head(m.nq), x.tail(m.nv), d.tau);
  d.Fx.leftCols(m.nv) = d.contact->ddq_dq;
  d.Fx.rightCols(m.nv) = d.contact->ddq_dv;
  const std::vector<int>& dofs = actuation_.dofs();
  for (std::size_t i = 0; i < dofs.size(); ++i)
    d.Fu.col(static_cast<Eigen::Index>(i)) = d.contact->ddq_dtau.col(dofs[i]);
  costs_->calcDiff(*d.costs, d.ctx, x, u);
}

DiffActionForcesFwd::DiffActionForcesFwd(std::shared_ptr<StateMultibody> state,
                                         Actuation actuation, std::shared_ptr<CostSum> costs,
                                         std::vector<RigidContact> contacts)
    : DiffActionContactFwd(std::move(state), std::move(actuation), std::move(costs),
                           std::move(contacts), 0.0, true) {
  for (const auto& k : contacts_)
    if (k.kp != 0.0 || k.kd != 0.0)
      throw Error("forces as decision variables: contact '" + k.frameName +
                  "' has Baumgarte gains, which only the KKT contact dynamics uses");
}

void DiffActionForcesFwd::calc(DiffActionData& d, RefConstVector x, RefConstVector u) const {
  const Model& m = state_->model();
  const int nut = actuation_.nu();
  actuation_.calc(d.tau, u.head(nut));
  forcedDynamics(m, d.pin, contacts_, *d.contact, x.head(m.nq), x.tail(m.nv), d.tau, u.tail(nc_));
  d.xout = d.contact->ddq;
  placeCostFrames(d);
  costs_->calc(*d.costs, d.ctx, x, u);
  d.cost = d.costs->cost;
}

void DiffActionForcesFwd::calcDiff(DiffActionData& d, RefConstVector x, RefConstVector u) const {
  const Model& m = state_->model();
  forcedDynamicsDerivatives(m, d.pin, contacts_, *d.contact, x.head(m.nq), x.tail(m.nv));
  d.Fx.leftCols(m.nv) = d.contact->ddq_dq;
  d.Fx.rightCols(m.nv) = d.contact->ddq_dv;
  const std::vector<int>& dofs = actuation_.dofs();
  for (std::size_t i = 0; i < dofs.size(); ++i)
    d.Fu.col(static_cast<Eigen::Index>(i)) = d.contact->ddq_dtau.col(dofs[i]);
  d.Fu.rightCols(nc_) = d.contact->MinvJt;
  costs_->calcDiff(*d.costs, d.ctx, x, u);
}

void DiffActionForcesFwd::quasiStatic(DiffActionData& d, RefVector u, RefConstVector x) const {
  DiffActionContactFwd::quasiStatic(d, u, x);
}

void DiffActionForcesFwd::controlLimits(VectorX& lower, VectorX& upper) const {
  VectorX lo, hi;
  actuation_.effortLimits(state_->model(), lo, hi);
  const double inf = std::numeric_limits<double>::infinity();
  lower = VectorX::Constant(nu_, -inf);
  upper = VectorX::Constant(nu_, inf);
  lower.head(lo.size()) = lo;
  upper.head(hi.size()) = hi;
}

}  // namespace mcop::ocp
