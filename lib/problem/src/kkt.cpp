// The KKT system of one knot, written out (kkt.hpp).
#include "mcop/problem/kkt.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "mcop/algorithms/crba.hpp"
#include "mcop/algorithms/rnea.hpp"
#include "mcop/contact/contact_dynamics.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/impulse.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"

namespace mcop::problem {

namespace {

const ocp::DiffActionModel* differentialOf(const ocp::ActionModel& m) {
  if (auto* e = dynamic_cast<const ocp::IntegratedActionEuler*>(&m)) return &e->differential();
  if (auto* r = dynamic_cast<const ocp::IntegratedActionRK4*>(&m)) return &r->differential();
  return nullptr;
}

void describe(const std::vector<RigidContact>& contacts, KktSystem& k) {
  int row = 0;
  for (const RigidContact& c : contacts) {
    KktContactRows r;
    r.loop = c.isLoop();
    r.name = r.loop ? c.frameName + "–" + c.frame2Name : c.frameName;
    r.type = contactTypeName(c.type);
    r.row = row;
    r.dim = c.dim();
    static const char* planar[] = {"x", "z"};
    static const char* point[] = {"x", "y", "z"};
    static const char* flat[] = {"fx", "fy", "fz", "nx", "ny", "nz"};
    for (int i = 0; i < r.dim; ++i)
      k.rowNames.push_back(r.name + "." +
                           (c.type == ContactType::Planar ? planar[i] : c.type == ContactType::Point3D ? point[i] : flat[i]));
    row += r.dim;
    k.contacts.push_back(r);
  }
}

}  // namespace

KktSystem kktAt(const BuiltProblem& b, std::size_t knot, const VectorX& x, const VectorX& u) {
  const auto& running = b.problem->runningModels();
  if (knot >= running.size())
    throw Error("knot " + std::to_string(knot) + " does not exist (" + std::to_string(running.size()) +
                " running knots)");
  const Model& model = *b.model;
  const int nv = model.nv;
  if (x.size() != model.nq + nv) throw Error("kktAt: the state needs nq + nv entries");
  const auto q = x.head(model.nq);
  const auto v = x.segment(model.nq, nv);
  KktSystem k;
  k.knot = static_cast<int>(knot);
  k.nv = nv;
  Data data(model);
  const ocp::ActionModel& am = *running[knot];
  std::vector<RigidContact> contacts;
  VectorX tau = VectorX::Zero(nv);
  VectorX decided;  // the single formulation's forces
  if (auto* im = dynamic_cast<const ocp::ActionModelImpulse*>(&am)) {
    k.kind = "impulse";
    contacts = im->contacts();
    k.damping = im->damping();
    k.restitution = im->restitution();
  } else {
    const ocp::DiffActionModel* dm = differentialOf(am);
    if (!dm || u.size() != dm->nu())
      throw Error("kktAt: the control of knot " + std::to_string(knot) + " needs " +
                  std::to_string(dm ? dm->nu() : 0) + " entries, got " + std::to_string(u.size()));
    b.actuation.calc(tau, u.head(b.actuation.nu()));
    if (auto* fm = dynamic_cast<const ocp::DiffActionForcesFwd*>(dm)) {
      k.kind = "forces";  // the single formulation: λ is the control's tail
      contacts = fm->contacts();
      decided = u.tail(fm->nc());
    } else if (auto* cm = dynamic_cast<const ocp::DiffActionContactFwd*>(dm)) {
      k.kind = "contact";
      contacts = cm->contacts();
      k.damping = cm->damping();
    } else {
      k.kind = "free";
    }
  }
  describe(contacts, k);
  ContactData cd(model, contacts);
  const int nc = cd.nc;
  k.nc = nc;
  ContactStatus st = ContactStatus::Ok;
  if (k.kind == "impulse") {
    st = impulseDynamics(model, data, contacts, cd, q, v, k.restitution, k.damping);
  } else if (k.kind == "forces") {
    // v̇ from the decided forces; γ = J̇v as the KKT system would use (no gains in this formulation),
    // so the residual's lower rows are the contact points' acceleration J v̇ + J̇ v.
    forcedDynamics(model, data, contacts, cd, q, v, tau, decided);
    ContactData kkt(model, contacts);
    contactDynamics(model, data, contacts, kkt, q, v, tau, 0.0);
    cd.gamma = kkt.gamma;
  } else {
    st = contactDynamics(model, data, contacts, cd, q, v, tau, k.damping);
  }
  k.ok = st == ContactStatus::Ok;
  k.M = crba(model, data, q);
  k.J = cd.Jc;
  k.K = MatrixX::Zero(nv + nc, nv + nc);
  k.K.topLeftCorner(nv, nv) = k.M;
  k.K.topRightCorner(nv, nc) = k.J.transpose();
  k.K.bottomLeftCorner(nc, nv) = k.J;
  k.rhs = VectorX::Zero(nv + nc);
  k.unknown = VectorX::Zero(nv + nc);
  if (k.kind == "impulse") {
    k.rhs.head(nv) = k.M * v;
    k.rhs.tail(nc) = -k.restitution * (k.J * v);
    k.unknown << cd.vplus, -cd.impulse;
    k.free = v;
    k.forces = cd.impulse;
  } else {
    const VectorX h = rnea(model, data, q, v, VectorX::Zero(nv));
    k.rhs.head(nv) = tau - h;
    k.rhs.tail(nc) = -cd.gamma;
    k.unknown << cd.ddq, -cd.lambda;
    k.free = cd.ddq_free;
    k.forces = cd.lambda;
  }
  k.S = MatrixX::Zero(nc, nc);
  if (nc > 0) {  // (a free knot has no rows: Eigen's solve of an nv × 0 system binds a null pointer)
    k.S = k.J * k.M.llt().solve(k.J.transpose());
    const Eigen::SelfAdjointEigenSolver<MatrixX> es(0.5 * (k.S + k.S.transpose()), Eigen::EigenvaluesOnly);
    k.eigS = es.eigenvalues();
    Eigen::JacobiSVD<MatrixX> svd(k.J);
    svd.setThreshold(1e-9);
    k.rank = static_cast<int>(svd.rank());
  }
  k.residual = (k.K * k.unknown - k.rhs).lpNorm<Eigen::Infinity>();
  return k;
}

}  // namespace mcop::problem
