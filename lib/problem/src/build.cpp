// Problem files: ProblemSpec → core objects (robot model, action models per knot, shooting problem,
// initial guess). Errors keep the key and line the spec recorded.
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <filesystem>
#include <map>
#include <set>

#include "mcop/algorithms/com.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/contact/contact_model.hpp"
#include "mcop/multibody/configuration.hpp"
#include "mcop/multibody/data.hpp"
#include "mcop/multibody/srdf.hpp"
#include "mcop/multibody/urdf.hpp"
#include "mcop/ocp/activation.hpp"
#include "mcop/ocp/activations.hpp"
#include "mcop/ocp/actuation.hpp"
#include "mcop/ocp/costs.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/impulse.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"
#include "mcop/ocp/residual.hpp"
#include "mcop/ocp/residuals_centroidal.hpp"
#include "mcop/ocp/residuals_contact.hpp"
#include "mcop/ocp/residuals_frame.hpp"
#include "mcop/ocp/residuals_joint.hpp"
#include "mcop/problem/problem.hpp"
#include "formulation.hpp"

namespace mcop::problem {

Matrix3 rotationFromRpy(const std::vector<double>& rpy) {  // R = Rz(yaw) Ry(pitch) Rx(roll) (URDF)
  return (Eigen::AngleAxisd(rpy[2], Vector3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vector3::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Vector3::UnitX()))
      .toRotationMatrix();
}

namespace {

[[noreturn]] void fail(const Where& w, const std::string& message) {
  throw ProblemError(w.key, w.line, message);
}

VectorX toVector(const std::vector<double>& v) {
  VectorX x(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) x[static_cast<Eigen::Index>(i)] = v[i];
  return x;
}

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

/// Everything the cost builders need.
struct Context {
  const ProblemSpec& spec;
  std::shared_ptr<const Model> model;
  std::shared_ptr<ocp::StateMultibody> state;
  ocp::Actuation actuation;
  VectorX x0;
  /// Contact forces among the controls (the single formulation's contact knots): u = [u_τ; λ].
  int forces = 0;
};

/// A named SRDF posture as a configuration (nq); `w` names the key for errors.
VectorX posture(const Context& c, const std::string& name, const Where& w) {
  if (c.spec.robot.srdf.empty())
    fail(w, "posture '" + name + "' needs robot.srdf (a file of named postures)");
  std::error_code ec;  // a name too long for the file system is no file either (never a throw)
  if (!std::filesystem::exists(c.spec.robot.srdf, ec))
    fail(c.spec.robot.srdfWhere, "no file '" + c.spec.robot.srdf + "'");
  std::map<std::string, VectorX> postures;
  try {
    postures = loadSrdfPostures(*c.model, c.spec.robot.srdf);
  } catch (const Error& e) {
    fail(c.spec.robot.srdfWhere, e.what());
  }
  const auto it = postures.find(name);
  if (it == postures.end()) {
    std::string names;
    for (const auto& [n, q] : postures) names += (names.empty() ? "" : ", ") + n;
    fail(w, "no posture '" + name + "' in " + fileName(c.spec.robot.srdf) +
                (names.empty() ? " (it has none)" : " (it has: " + names + ")"));
  }
  return it->second;
}

int frameId(const Context& c, const std::string& name, const Where& w) {
  if (!c.model->existFrame(name)) fail(w, "no frame '" + name + "' in " + fileName(c.spec.robot.urdf));
  return c.model->getFrameId(name);
}

VectorX initialState(const Context& c) {
  const Model& model = *c.model;
  const InitialStateSpec& s = c.spec.initialState;
  VectorX q;
  if (!s.qName.empty()) {
    q = s.qName == "neutral" ? neutral(model) : posture(c, s.qName, s.qWhere);
  } else {
    q = toVector(s.q);
    if (q.size() != model.nq)
      fail(s.qWhere, "expected nq = " + std::to_string(model.nq) + " numbers, got " + std::to_string(q.size()));
    try {
      checkConfiguration(model, q, 1e-6);
    } catch (const Error& e) {
      fail(s.qWhere, e.what());
    }
  }
  VectorX v = VectorX::Zero(model.nv);
  if (!s.v.empty()) {
    if (static_cast<int>(s.v.size()) != model.nv)
      fail(s.vWhere, "expected nv = " + std::to_string(model.nv) + " numbers, got " + std::to_string(s.v.size()));
    v = toVector(s.v);
  }
  VectorX x(model.nq + model.nv);
  x << q, v;
  return x;
}

/// The phase a running cost is added to (contact costs look their frame up in `contacts`).
struct PhaseContext {
  const PhaseSpec& phase;
  std::string label;  ///< "phases[1]", or "the problem" when the file has no phases
  std::vector<RigidContact> contacts;
};

Matrix3 rotationRpy(const std::vector<double>& rpy) { return rotationFromRpy(rpy); }

bool isContactCost(const std::string& type) {
  return type == "contact_force" || type == "friction_cone" || type == "center_of_pressure" ||
         type == "wrench_cone";
}

/// Index of the contact on `cost.frame` in the phase (errors name cost.frame's key).
int contactIndex(const Context& c, const CostSpec& cost, const PhaseContext& p) {
  frameId(c, cost.frame, cost.frameWhere);
  for (std::size_t i = 0; i < p.phase.contacts.size(); ++i)
    if (p.phase.contacts[i].frame == cost.frame) return static_cast<int>(i);
  std::string names;
  for (const auto& k : p.phase.contacts) names += (names.empty() ? "" : ", ") + k.frame;
  fail(cost.frameWhere, "a " + cost.type + " cost needs frame '" + cost.frame + "' in contact, but in " +
                            p.label + " it is not" +
                            (names.empty() ? " (free dynamics: no contacts)" : " (contacts: " + names + ")"));
}

/// A box barrier (only violations cost).
std::shared_ptr<ocp::Activation> barrier(const VectorX& lb, const VectorX& ub) {
  return std::make_shared<ocp::ActivationQuadraticBarrier>(lb, ub);
}

/// Residual and activation of one cost term (activation null: quadratic, or `weights`).
struct Term {
  std::shared_ptr<ocp::Residual> residual;
  std::shared_ptr<ocp::Activation> activation;
};

Term makeContactTerm(const Context& c, const CostSpec& cost, const PhaseContext& p) {
  const int index = contactIndex(c, cost, p);
  const RigidContact& k = p.contacts[static_cast<std::size_t>(index)];
  // stage: impulse — the cost reads the touch-down impulse Λ of the phase's impulse knot (N·s).
  const bool impulse = cost.stage == "impulse";
  static const std::vector<int> none;
  const std::vector<int>& dofs = impulse ? none : c.actuation.dofs();
  constexpr double inf = std::numeric_limits<double>::infinity();
  const auto quantity = impulse        ? ocp::ContactQuantity::Impulse
                        : c.forces > 0 ? ocp::ContactQuantity::Decision
                                       : ocp::ContactQuantity::Force;
  if (cost.type == "contact_force") {
    VectorX ref = VectorX::Zero(k.dim());
    if (!cost.reference.empty()) {
      if (static_cast<int>(cost.reference.size()) != k.dim())
        fail(cost.referenceWhere, "expected " + std::to_string(k.dim()) + " numbers (the force of the " +
                                      contactTypeName(k.type) + " contact on '" + cost.frame + "'), got " +
                                      std::to_string(cost.reference.size()));
      ref = toVector(cost.reference);
    }
    return {std::make_shared<ocp::ResidualContactForce>(c.state, p.contacts, index, ref, dofs, quantity), nullptr};
  }
  std::shared_ptr<ocp::Residual> r;
  if (cost.type == "friction_cone") {
    r = std::make_shared<ocp::ResidualContactFrictionCone>(c.state, p.contacts, index, cost.mu, dofs,
                                                           cost.facets, Matrix3::Identity(), true, quantity);
  } else {  // center_of_pressure, wrench_cone
    if (k.type != ContactType::Flat6D)
      fail(cost.frameWhere, "a " + cost.type + " cost needs a 6d contact, but '" + cost.frame + "' is a " +
                                contactTypeName(k.type) + " contact in " + p.label);
    if (cost.type == "wrench_cone")
      r = std::make_shared<ocp::ResidualContactWrenchCone>(c.state, p.contacts, index, cost.mu, cost.halfLengths[0],
                                                           cost.halfLengths[1], dofs, cost.facets, quantity);
    else
      r = std::make_shared<ocp::ResidualContactCoP>(c.state, p.contacts, index, cost.halfLengths[0],
                                                    cost.halfLengths[1], dofs, quantity);
  }
  return {r, barrier(VectorX::Constant(r->nr(), -inf), VectorX::Zero(r->nr()))};
}

/// The residual of one cost term (its size is checked against `weights`).
std::shared_ptr<ocp::Residual> makeResidual(const Context& c, const CostSpec& cost) {
  const int nu = c.actuation.nu() + c.forces;
  const Model& model = *c.model;
  if (cost.type == "state") {
    VectorX xref = c.x0;
    if (!cost.referenceName.empty()) {
      xref.setZero();
      xref.head(model.nq) = posture(c, cost.referenceName, cost.referenceWhere);
    } else if (!cost.reference.empty()) {
      xref = toVector(cost.reference);
      if (xref.size() != model.nq + model.nv)
        fail(cost.referenceWhere, "expected nx = nq + nv = " + std::to_string(model.nq + model.nv) +
                                      " numbers, got " + std::to_string(xref.size()));
      VectorX q = xref.head(model.nq);
      try {
        checkConfiguration(model, q, 1e-6);
      } catch (const Error& e) {
        fail(cost.referenceWhere, e.what());
      }
      xref.head(model.nq) = q;
    }
    if (cost.difference == "naive") {
      try {
        return std::make_shared<ocp::ResidualStateNaive>(c.state, xref, nu);
      } catch (const Error& e) {
        fail(cost.differenceWhere, e.what());
      }
    }
    return std::make_shared<ocp::ResidualState>(c.state, xref, nu);
  }
  if (cost.type == "control") {
    // The torques' reference; under the single formulation the forces after them (reference 0,
    // weighted by the control cost's activation as addCost says).
    const int nut = c.actuation.nu();
    VectorX uref = VectorX::Zero(nu);
    if (!cost.reference.empty()) {
      if (static_cast<int>(cost.reference.size()) != nut)
        fail(cost.referenceWhere, "expected nu = " + std::to_string(nut) + " numbers, got " +
                                      std::to_string(cost.reference.size()));
      uref.head(nut) = toVector(cost.reference);
    }
    return std::make_shared<ocp::ResidualControl>(c.state, uref);
  }
  if (cost.type == "frame_translation") {
    const int f = frameId(c, cost.frame, cost.frameWhere);
    return std::make_shared<ocp::ResidualFrameTranslation>(
        c.state, f, Vector3(cost.target[0], cost.target[1], cost.target[2]), nu);
  }
  if (cost.type == "com_velocity" || cost.type == "centroidal_momentum") {
    VectorX ref = VectorX::Zero(cost.type == "com_velocity" ? 3 : 6);
    for (std::size_t i = 0; i < cost.reference.size(); ++i) ref[static_cast<Eigen::Index>(i)] = cost.reference[i];
    if (cost.type == "com_velocity") return std::make_shared<ocp::ResidualCoMVelocity>(c.state, Vector3(ref), nu);
    return std::make_shared<ocp::ResidualCentroidalMomentum>(c.state, Vector6(ref), nu);
  }
  if (cost.type == "com_position")
    return std::make_shared<ocp::ResidualCoMPosition>(
        c.state, Vector3(cost.target[0], cost.target[1], cost.target[2]), nu);
  if (cost.type == "frame_rotation")
    return std::make_shared<ocp::ResidualFrameRotation>(c.state, frameId(c, cost.frame, cost.frameWhere),
                                                        rotationRpy(cost.rpy), nu);
  if (cost.type == "frame_velocity") {
    Vector6 ref = Vector6::Zero();
    for (std::size_t i = 0; i < cost.reference.size(); ++i) ref[static_cast<Eigen::Index>(i)] = cost.reference[i];
    return std::make_shared<ocp::ResidualFrameVelocity>(
        c.state, frameId(c, cost.frame, cost.frameWhere), ref,
        cost.frameRef == "local" ? ReferenceFrame::LOCAL : ReferenceFrame::LOCAL_WORLD_ALIGNED, nu);
  }
  // frame_placement: target {translation, rpy}
  const int f = frameId(c, cost.frame, cost.frameWhere);
  const SE3 ref(rotationRpy(cost.rpy), Vector3(cost.translation[0], cost.translation[1], cost.translation[2]));
  return std::make_shared<ocp::ResidualFramePlacement>(c.state, f, ref, nu);
}

/// Barrier terms on the joints: q within the URDF position limits, u within ±effort.
Term makeLimitTerm(const Context& c, const CostSpec& cost) {
  const Model& model = *c.model;
  const int nu = c.actuation.nu() + c.forces;
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (cost.type == "torque_limits") {
    VectorX lo, hi;
    c.actuation.effortLimits(model, lo, hi);
    VectorX lb = VectorX::Constant(nu, -inf), ub = VectorX::Constant(nu, inf);  // forces: unbounded
    lb.head(lo.size()) = lo;
    ub.head(hi.size()) = hi;
    return {std::make_shared<ocp::ResidualJointTorque>(c.state, nu), barrier(lb, ub)};
  }
  // joint_limits: r = q ⊖ neutral (= q for revolute and prismatic joints), nv entries; joints
  // of other types (free, planar, continuous) and infinite limits stay unbounded.
  VectorX lb = VectorX::Constant(model.nv, -inf), ub = VectorX::Constant(model.nv, inf);
  for (int i = 1; i < model.njoints; ++i) {
    const JointModel& jm = model.joints[static_cast<std::size_t>(i)];
    if (jm.type != JointType::Revolute && jm.type != JointType::Prismatic) continue;
    const double lo = model.lowerPositionLimit[jm.idx_q], hi = model.upperPositionLimit[jm.idx_q];
    if (std::isfinite(lo)) lb[jm.idx_v] = lo;
    if (std::isfinite(hi)) ub[jm.idx_v] = hi;
  }
  return {std::make_shared<ocp::ResidualJointPosition>(c.state, nu), barrier(lb, ub)};
}

/// Add one cost to `sum`; `phase` is null for the terminal knot.
void addCost(const Context& c, ocp::CostSum& sum, const CostSpec& cost, const PhaseContext* phase) {
  const bool contact = isContactCost(cost.type);
  if (contact && cost.stage == "terminal")
    fail(cost.stageWhere, "a " + cost.type + " cost depends on the contact forces: it cannot be terminal");
  Term term;
  if (contact) {
    term = makeContactTerm(c, cost, *phase);
  } else if (cost.type == "joint_limits" || cost.type == "torque_limits") {
    term = makeLimitTerm(c, cost);
  } else {
    term.residual = makeResidual(c, cost);
  }
  auto residual = term.residual;
  if (cost.stage == "terminal" && residual->usesControl())
    fail(cost.stageWhere, "a " + cost.type + " cost depends on the control: it cannot be terminal");
  const std::string name = cost.where.key + "." + cost.type;
  if (term.activation) {
    sum.add(name, residual, term.activation, cost.weight);
    return;
  }
  if (cost.type == "control" && c.forces > 0) {
    // u = [u_τ; λ]: the control cost weighs the torques only (the forces have single.force_weight).
    const int nut = c.actuation.nu();
    if (!cost.weights.empty() && static_cast<int>(cost.weights.size()) != nut)
      fail(cost.weightsWhere, "expected " + std::to_string(nut) + " weights (one per control), got " +
                                  std::to_string(cost.weights.size()));
    VectorX w = VectorX::Zero(residual->nr());
    w.head(nut) = cost.weights.empty() ? VectorX::Ones(nut) : toVector(cost.weights);
    sum.add(name, residual, std::make_shared<ocp::ActivationWeightedQuad>(w), cost.weight);
    return;
  }
  if (cost.weights.empty()) {
    sum.add(name, residual, cost.weight);
    return;
  }
  if (static_cast<int>(cost.weights.size()) != residual->nr())
    fail(cost.weightsWhere, "expected " + std::to_string(residual->nr()) + " weights (one per entry of the " +
                                cost.type + " residual), got " + std::to_string(cost.weights.size()));
  sum.add(name, residual, std::make_shared<ocp::ActivationWeightedQuad>(toVector(cost.weights)), cost.weight);
}

/// The phase's contacts, then the robot's loop closures (after them, so a contact cost's index is
/// its position in the phase's list).
std::vector<RigidContact> makeContacts(const Context& c, const PhaseSpec& phase) {
  std::vector<RigidContact> contacts;
  for (const auto& k : phase.contacts) {
    frameId(c, k.frame, k.where);
    try {
      contacts.push_back(makeContact(*c.model, k.frame, parseContactType(k.type), k.kp, k.kd));
    } catch (const Error& e) {
      fail(k.where, e.what());
    }
  }
  for (const auto& l : c.spec.robot.loops) {
    frameId(c, l.frameA, l.where);
    frameId(c, l.frameB, l.where);
    try {
      contacts.push_back(makeLoop(*c.model, l.frameA, l.frameB, parseContactType(l.type), l.kp, l.kd));
    } catch (const Error& e) {
      fail(l.where, e.what());
    }
  }
  return contacts;
}

/// Whether a phase's knots integrate the constrained (KKT) dynamics: contacts or loop closures.
bool constrained(const Context& c, const PhaseSpec& phase) {
  return phase.dynamics == "contact" || !c.spec.robot.loops.empty();
}

std::shared_ptr<ocp::DiffActionModel> makeDiff(const Context& c, const PhaseSpec& phase,
                                               std::shared_ptr<ocp::CostSum> costs) {
  if (!constrained(c, phase))
    return std::make_shared<ocp::DiffActionFreeFwd>(c.state, c.actuation, std::move(costs));
  return std::make_shared<ocp::DiffActionContactFwd>(c.state, c.actuation, std::move(costs),
                                                     makeContacts(c, phase), phase.damping);
}

std::shared_ptr<ocp::ActionModel> integrate(const Context& c, std::shared_ptr<ocp::DiffActionModel> diff,
                                            double dt) {
  if (c.spec.horizon.integrator == "rk4")
    return std::make_shared<ocp::IntegratedActionRK4>(std::move(diff), dt);
  return std::make_shared<ocp::IntegratedActionEuler>(std::move(diff), dt);
}

/// Impulse knots: with `impulse: auto` (the default), a phase that adds a contact to the previous
/// phase's set starts with one impulse knot (ActionModelImpulse over all of the phase's contacts,
/// plastic impact). Impulse knots are extra knots: they do not count in `knots`, so T is the sum
/// of the phases' knots plus the number of impulses.
bool needsImpulse(const ProblemSpec& spec, std::size_t i) {
  if (i == 0 || spec.phases[i].impulse != "auto") return false;
  std::set<std::string> before;
  for (const auto& k : spec.phases[i - 1].contacts) before.insert(k.frame);
  for (const auto& k : spec.phases[i].contacts)
    if (!before.count(k.frame)) return true;
  return false;
}

/// The robot of a problem (errors name robot.urdf).
std::shared_ptr<Model> loadRobot(const RobotSpec& r) {
  std::error_code ec;  // a name too long for the file system is no file either (never a throw)
  if (!std::filesystem::exists(r.urdf, ec)) fail(r.where, "no file '" + r.urdf + "'");
  UrdfOptions opts;
  opts.root = parseRootJoint(r.root);
  try {
    return std::make_shared<Model>(buildModelFromUrdf(r.urdf, opts));
  } catch (const Error& e) {
    fail(r.where, e.what());
  }
}

/// The single formulation holds each contact point where it is in x0, so a phase may only keep or
/// drop the contacts of the phase before it (a touch-down would need the impulse as a decision
/// variable, which this formulation does not build); point contacts without gains or damping.
void checkSingle(const Context& c) {
  const ProblemSpec& spec = c.spec;
  const Where& w = spec.formulation.where;
  if (!spec.robot.loops.empty())
    fail(w, "the single formulation holds contact points on the ground; robot.loops needs formulation: hierarchical");
  for (std::size_t i = 0; i < spec.phases.size(); ++i) {
    const PhaseSpec& p = spec.phases[i];
    if (p.dynamics != "contact") continue;
    for (const auto& k : p.contacts) {
      if (k.type == "6d")
        fail(k.where, "the single formulation holds points: contact '" + k.frame + "' is 6d (use planar or 3d)");
      if (k.kp != 0.0 || k.kd != 0.0)
        fail(k.where, "contact '" + k.frame + "' has gains, which only the hierarchical (KKT) dynamics uses");
      bool before = i == 0;
      if (i > 0)
        for (const auto& j : spec.phases[i - 1].contacts) before = before || (spec.phases[i - 1].dynamics == "contact" && j.frame == k.frame);
      if (!before)
        fail(p.where, "the single formulation holds every contact point where it is in the initial state: '" + k.frame +
                          "' touches down in phases[" + std::to_string(i) +
                          "', which needs formulation: hierarchical (impulse dynamics)");
    }
    if (p.damping != 0.0) fail(p.where, "damping belongs to the hierarchical (KKT) dynamics");
  }
}

/// The single formulation's terms of one knot: for each contact point, ρ/2 ‖W (p − p_ref) + y/ρ‖²
/// (recorded in `holds` for the augmented Lagrangian; p_ref its position in x0), and ½ w ‖λ‖².
void addSingleTerms(const Context& c, ocp::CostSum& sum, const std::shared_ptr<ocp::CostSum>& handle,
                    const std::vector<RigidContact>& contacts, int knot, std::vector<detail::HoldTerm>& holds) {
  const Model& model = *c.model;
  Data d(model);
  forwardKinematics(model, d, c.x0.head(model.nq));
  const int nu = sum.nu();
  for (const auto& k : contacts) {
    detail::HoldTerm t;
    t.knot = knot;
    t.frame = k.frame;
    t.planar = k.type == ContactType::Planar;
    t.reference = updateFramePlacement(model, d, k.frame).p;
    t.residual = std::make_shared<ocp::ResidualFrameTranslation>(c.state, k.frame, t.reference, nu);
    t.costs = handle;
    t.term = sum.terms().size();
    sum.add("single.hold." + k.frameName, t.residual,
            std::make_shared<ocp::ActivationWeightedQuad>(Vector3(1.0, t.planar ? 0.0 : 1.0, 1.0)),
            c.spec.formulation.penalty);
    holds.push_back(t);
  }
  if (c.forces > 0 && c.spec.formulation.forceWeight > 0.0) {
    VectorX w = VectorX::Zero(nu);
    w.tail(c.forces).setOnes();
    sum.add("single.force_weight", std::make_shared<ocp::ResidualControl>(c.state, VectorX::Zero(nu)),
            std::make_shared<ocp::ActivationWeightedQuad>(w), c.spec.formulation.forceWeight);
  }
}

}  // namespace

// The gait block (README, "Gaits"): each support step is one contact phase on every foot's frames;
// each swing step is one-knot phases (so each knot carries its own arc target) in contact on the
// other feet, or free when every foot swings; the phase after a swing starts with one knot whose
// costs put the landed frames where the step ends (a contact phase holds a frame wherever it first
// touches), and adds their contacts, so `impulse: auto` puts an impulse knot at the touch-down.
// The arc of a swing of length L and height H at knot k of N: p₀ + s L x̂ + 4 H s (1 − s) ẑ,
// s = k / N, for each frame of each swinging foot (p₀ its position at the start of the swing).
ProblemSpec expandGait(const ProblemSpec& in) {
  if (!in.gait) return in;
  const GaitSpec& g = *in.gait;
  const std::shared_ptr<Model> model = loadRobot(in.robot);
  Context c{in, model, nullptr, ocp::Actuation(), VectorX()};
  c.x0 = initialState(c);
  Data data(*model);
  forwardKinematics(*model, data, c.x0.head(model->nq));
  // Each frame of each foot: its position (updated by every swing) and its foot.
  std::map<std::string, Vector3> pos;
  std::map<std::string, const GaitFoot*> footOf;
  for (std::size_t i = 0; i < g.feet.size(); ++i)
    for (const auto& f : g.feet[i].frames) {
      const Where w{"gait.feet[" + std::to_string(i) + "].frames", g.feet[i].where.line};
      const int id = frameId(c, f, w);
      if (footOf.count(f)) fail(w, "frame '" + f + "' belongs to two feet");
      pos[f] = updateFramePlacement(*model, data, id).p;
      footOf[f] = &g.feet[i];
    }
  const bool planar = in.robot.root == "planar";
  // A 6d foot (a sole) keeps the orientation it has at x0 through its swing and lands with it
  // (frame_placement), or it would touch down tilted and its contact would hold it so.
  std::map<std::string, std::vector<double>> rpy0;
  for (const auto& [fr, foot] : footOf)
    if (foot->type == "6d") {
      const Matrix3& R = updateFramePlacement(*model, data, model->getFrameId(fr)).R;
      rpy0[fr] = {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
    }
  const auto translation = [&](const std::string& frame, const Vector3& target, double weight, Where w) {
    CostSpec k;
    k.type = "frame_translation";
    k.frame = frame;
    k.target = {target.x(), target.y(), target.z()};
    if (const auto it = rpy0.find(frame); it != rpy0.end()) {
      k.type = "frame_placement";
      k.translation = k.target;
      k.target.clear();
      k.rpy = it->second;
    }
    if (planar && k.type == "frame_translation") k.weights = {1.0, 0.0, 1.0};
    k.weight = weight;
    k.where = w;  // (its cost is named after where.key: one per frame and role)
    k.frameWhere = w;
    k.weightsWhere = w;
    k.stageWhere = w;
    return k;
  };
  // The CoM follows the feet (com_weight > 0): c0 moved along x by the mean displacement of the
  // feet's frames from x0, lifted in a flight by the mean arc; weighted per axis by com_weights.
  const std::map<std::string, Vector3> pos0 = pos;
  const Vector3 c0 = centerOfMass(*model, data, c.x0.head(model->nq));
  const auto comCost = [&](double shift, double lift, Where w) {
    CostSpec k;
    k.type = "com_position";
    const Vector3 t = c0 + Vector3(shift, 0.0, lift);
    k.target = {t.x(), t.y(), t.z()};
    k.weights = g.comWeights;  // by default [1, 0, 1]: free sideways, a body sways over its stance feet
    k.weight = g.comWeight;
    k.where = Where{w.key + ".com", w.line};
    k.weightsWhere = k.stageWhere = k.where;
    return k;
  };
  const auto meanShift = [&](const std::vector<std::string>& swinging, double along) {
    double sum = 0.0;
    for (const auto& [fr, p] : pos) {
      const bool up = std::find(swinging.begin(), swinging.end(), fr) != swinging.end();
      sum += p.x() - pos0.at(fr).x() + (up ? along : 0.0);
    }
    return sum / static_cast<double>(pos.size());
  };
  // The swing arc at s ∈ [0, 1): how far along (of L) and how high (H) the foot is.
  const bool smooth = g.arc == "smooth";
  const auto along = [smooth](double u) { return smooth ? u * u * (3.0 - 2.0 * u) : u; };
  const auto lift = [smooth](double u, double h) {
    return smooth ? 16.0 * h * u * u * (1.0 - u) * (1.0 - u) : 4.0 * h * u * (1.0 - u);
  };
  ProblemSpec s = in;
  s.gait.reset();
  s.phases.clear();
  std::vector<std::string> landed;  // frames that touched down at the end of the last swing
  for (std::size_t i = 0; i < g.sequence.size(); ++i) {
    const GaitStep& st = g.sequence[i];
    const Where w{"gait.sequence[" + std::to_string(i) + "]", st.where.line};
    std::vector<std::string> swinging, support;
    for (const auto& f : g.feet) {
      const bool up = std::find(st.swing.begin(), st.swing.end(), f.name) != st.swing.end();
      for (const auto& fr : f.frames) (up ? swinging : support).push_back(fr);
    }
    const auto phase = [&](int knots) {
      PhaseSpec p;
      p.knots = knots;
      p.where = w;
      p.impulseWhere = w;
      p.impulse = g.impulse;
      p.impulseGiven = true;
      p.damping = g.damping;
      p.dynamics = support.empty() ? "free" : "contact";
      for (const auto& fr : support) {
        ContactSpec k;
        k.frame = fr;
        k.type = footOf[fr]->type;
        k.kp = g.kp;
        k.kd = g.kd;
        k.where = w;
        p.contacts.push_back(k);
        if (g.mu > 0.0) {
          CostSpec cone;
          cone.type = footOf[fr]->halfLengths.empty() ? "friction_cone" : "wrench_cone";
          cone.halfLengths = footOf[fr]->halfLengths;
          cone.frame = fr;
          cone.mu = g.mu;
          cone.weight = g.coneWeight;
          cone.where = cone.frameWhere = cone.muWhere = cone.stageWhere = w;
          cone.where.key += "." + fr;
          p.costs.push_back(cone);
        }
      }
      return p;
    };
    int first = 0;  // knots already written for this step
    if (!landed.empty()) {  // the touch-down knot
      PhaseSpec p = phase(1);
      for (const auto& fr : landed) {
        p.costs.push_back(translation(fr, pos[fr], g.touchdownWeight, Where{w.key + "." + fr + ".touchdown", w.line}));
        if (g.impulseWeight > 0.0 && g.impulse == "auto") {  // a soft landing: ‖Λ‖² of the landing foot
          CostSpec k;
          k.type = "contact_force";
          k.frame = fr;
          k.stage = "impulse";
          k.weight = g.impulseWeight;
          k.where = k.frameWhere = k.stageWhere = k.referenceWhere = Where{w.key + "." + fr + ".landing", w.line};
          p.costs.push_back(k);
        }
      }
      for (const auto& fr : swinging)
        p.costs.push_back(translation(fr, pos[fr], g.swingWeight, Where{w.key + "." + fr + ".swing", w.line}));
      if (g.comWeight > 0.0) p.costs.push_back(comCost(meanShift({}, 0.0), 0.0, w));
      s.phases.push_back(p);
      first = 1;
      landed.clear();
    }
    if (st.swing.empty()) {
      if (st.knots > first) {
        PhaseSpec p = phase(st.knots - first);
        if (g.comWeight > 0.0) p.costs.push_back(comCost(meanShift({}, 0.0), 0.0, w));
        s.phases.push_back(p);
      }
      continue;
    }
    for (int k = first; k < st.knots; ++k) {
      PhaseSpec p = phase(1);
      const double u = static_cast<double>(k) / st.knots;
      for (const auto& fr : swinging) {
        const Vector3 t = pos[fr] + Vector3(along(u) * st.length, 0.0, lift(u, st.height));
        p.costs.push_back(translation(fr, t, g.swingWeight, Where{w.key + "." + fr + ".swing", w.line}));
      }
      if (g.comWeight > 0.0)
        p.costs.push_back(comCost(meanShift(swinging, along(u) * st.length), support.empty() ? lift(u, st.height) : 0.0, w));
      s.phases.push_back(p);
    }
    for (const auto& fr : swinging) pos[fr].x() += st.length;
    landed = swinging;
  }
  if (!landed.empty())
    fail(Where{"gait.sequence", g.where.line}, "the gait ends in a swing: end it with a support step (its feet must land)");
  return s;
}

BuiltProblem buildProblem(const ProblemSpec& spec) {
  if (spec.gait) return buildProblem(expandGait(spec));
  BuiltProblem b;
  b.spec = spec;
  b.solver = spec.solver;

  // robot
  const std::shared_ptr<Model> model = loadRobot(spec.robot);
  b.model = model;
  auto state = std::make_shared<ocp::StateMultibody>(b.model);
  ocp::Actuation actuation;
  try {
    actuation = spec.robot.unactuated ? ocp::Actuation::except(*model, *spec.robot.unactuated)
                                      : ocp::Actuation::floatingBase(*model);
  } catch (const Error& e) {
    fail(spec.robot.unactuatedWhere, e.what());
  }
  if (!spec.robot.effort.empty()) {
    // The problem's effort limits replace the URDF's on the actuated dofs (before anything reads
    // them: the integrators' control bounds, torque_limits, the Box2D mirror).
    if (static_cast<int>(spec.robot.effort.size()) != actuation.nu())
      fail(spec.robot.effortWhere, "expected nu = " + std::to_string(actuation.nu()) + " effort limits (one per control), got " +
                                       std::to_string(spec.robot.effort.size()));
    for (int i = 0; i < actuation.nu(); ++i)
      model->effortLimit[actuation.dofs()[static_cast<std::size_t>(i)]] = spec.robot.effort[static_cast<std::size_t>(i)];
  }
  b.actuation = actuation;
  Context c{spec, b.model, state, actuation, VectorX()};
  c.x0 = initialState(c);

  // Every cost is checked (frames, references, sizes) even where it ends up unused.
  std::vector<const CostSpec*> terminalCosts;
  for (const auto& k : spec.costs) {
    if (k.stage == "terminal") terminalCosts.push_back(&k);
    if (k.stage == "impulse")
      fail(k.stageWhere, "an impulse cost belongs to the phase whose touch-down it weighs (not to the global costs)");
  }
  for (std::size_t i = 0; i < spec.phases.size(); ++i)
    for (const auto& k : spec.phases[i].costs) {
      if (k.stage == "impulse" && (!needsImpulse(spec, i) || spec.formulation.name == "single"))
        fail(k.stageWhere, "phases[" + std::to_string(i) +
                               "] starts with no impulse knot (no contact touches down there): nothing for an impulse cost to weigh");
      if (k.stage == "terminal") {
        if (i + 1 != spec.phases.size())
          fail(k.stageWhere, "a terminal cost belongs to the last phase (or to the global costs)");
        terminalCosts.push_back(&k);
      }
    }

  // The impulse knot of a phase (no control, no duration): the phase's friction_cone costs (its
  // own and the global ones) also keep the touch-down impulse inside the cone, with the same μ,
  // facets and weight — a rigid impact whose impulse leaves the cone would need the floor to grip.
  auto impulseCosts = [&](const PhaseSpec& phase, const std::string& label) {
    auto sum = std::make_shared<ocp::CostSum>(state, 0);
    const PhaseContext pc{phase, label, makeContacts(c, phase)};
    constexpr double inf = std::numeric_limits<double>::infinity();
    auto add = [&](const CostSpec& cost) {
      if ((cost.type != "friction_cone" && cost.type != "wrench_cone") || cost.stage != "running") return;
      const int index = contactIndex(c, cost, pc);
      std::shared_ptr<ocp::Residual> r;
      if (cost.type == "friction_cone")
        r = std::make_shared<ocp::ResidualContactFrictionCone>(state, pc.contacts, index, cost.mu, std::vector<int>{},
                                                               cost.facets, Matrix3::Identity(), true,
                                                               ocp::ContactQuantity::Impulse);
      else  // a sole's impact wrench: inside the same friction, CoP and yaw limits
        r = std::make_shared<ocp::ResidualContactWrenchCone>(state, pc.contacts, index, cost.mu, cost.halfLengths[0],
                                                             cost.halfLengths[1], std::vector<int>{}, cost.facets,
                                                             ocp::ContactQuantity::Impulse);
      sum->add(cost.where.key + "." + cost.type + ".impulse", r,
               barrier(VectorX::Constant(r->nr(), -inf), VectorX::Zero(r->nr())), cost.weight);
    };
    for (const auto& k : spec.costs) add(k);
    for (const auto& k : phase.costs) add(k);
    for (const auto& k : phase.costs)  // stage: impulse (this phase's touch-down only)
      if (k.stage == "impulse") addCost(c, *sum, k, &pc);
    return sum;
  };

  // running knots, phase by phase (one action model shared by the knots of a phase; under the
  // single formulation one per contact knot, each with its own augmented-Lagrangian terms)
  const bool single = spec.formulation.name == "single";
  if (single) checkSingle(c);
  std::vector<detail::HoldTerm> holds;
  std::vector<std::shared_ptr<ocp::ActionModel>> running;
  std::shared_ptr<ocp::DiffActionModel> lastDiff;
  for (std::size_t i = 0; i < spec.phases.size(); ++i) {
    const PhaseSpec& phase = spec.phases[i];
    if (single && constrained(c, phase)) {
      const std::string label = "phases[" + std::to_string(i) + "]";
      PhaseContext pc{phase, label, makeContacts(c, phase)};
      Context ck = c;
      for (const auto& k : pc.contacts) ck.forces += k.dim();
      for (int k = 0; k < phase.knots; ++k) {
        auto costs = std::make_shared<ocp::CostSum>(state, actuation.nu() + ck.forces);
        for (const auto& cost : spec.costs)
          if (cost.stage == "running") addCost(ck, *costs, cost, &pc);
        for (const auto& cost : phase.costs)
          if (cost.stage == "running") addCost(ck, *costs, cost, &pc);
        addSingleTerms(ck, *costs, costs, pc.contacts, static_cast<int>(running.size()), holds);
        running.push_back(integrate(c, std::make_shared<ocp::DiffActionForcesFwd>(
                                           state, actuation, costs, pc.contacts), spec.horizon.dt));
      }
      continue;
    }
    if (single && i > 0 && constrained(c, spec.phases[i - 1]) && phase.knots > 0) {
      // Take-off: the last contact knot's forces act until the state after it, where the points
      // must still be where they are held: that knot gets its own model with the hold terms.
      const PhaseContext pc{phase, "phases[" + std::to_string(i) + "]", {}};
      auto costs = std::make_shared<ocp::CostSum>(state, actuation.nu());
      for (const auto& k : spec.costs)
        if (k.stage == "running") addCost(c, *costs, k, &pc);
      for (const auto& k : phase.costs)
        if (k.stage == "running") addCost(c, *costs, k, &pc);
      addSingleTerms(c, *costs, costs, makeContacts(c, spec.phases[i - 1]), static_cast<int>(running.size()), holds);
      running.push_back(integrate(c, makeDiff(c, phase, costs), spec.horizon.dt));
      auto rest = std::make_shared<ocp::CostSum>(state, actuation.nu());
      for (const auto& k : spec.costs)
        if (k.stage == "running") addCost(c, *rest, k, &pc);
      for (const auto& k : phase.costs)
        if (k.stage == "running") addCost(c, *rest, k, &pc);
      auto action = integrate(c, makeDiff(c, phase, rest), spec.horizon.dt);
      for (int k = 1; k < phase.knots; ++k) running.push_back(action);
      continue;
    }
    if (needsImpulse(spec, i))
      running.push_back(std::make_shared<ocp::ActionModelImpulse>(
          state, makeContacts(c, phase), impulseCosts(phase, "phases[" + std::to_string(i) + "]"), 0.0,
          phase.damping));
    const bool unnamed = spec.phases.size() == 1 && phase.where.key == spec.horizon.where.key;
    const PhaseContext pc{phase, unnamed ? std::string("the problem (no phases)") : "phases[" + std::to_string(i) + "]",
                          constrained(c, phase) ? makeContacts(c, phase) : std::vector<RigidContact>{}};
    auto costs = std::make_shared<ocp::CostSum>(state, actuation.nu());
    for (const auto& k : spec.costs)
      if (k.stage == "running") addCost(c, *costs, k, &pc);
    for (const auto& k : phase.costs)
      if (k.stage == "running") addCost(c, *costs, k, &pc);
    auto diff = makeDiff(c, phase, costs);
    auto action = integrate(c, diff, spec.horizon.dt);
    for (int k = 0; k < phase.knots; ++k) running.push_back(action);
  }

  // terminal knot: the dynamics of the last phase, the terminal costs, dt = 0
  auto tcosts = std::make_shared<ocp::CostSum>(state, actuation.nu());
  for (const CostSpec* k : terminalCosts) addCost(c, *tcosts, *k, nullptr);
  if (single && constrained(c, spec.phases.back()))  // the last state is held too
    addSingleTerms(c, *tcosts, tcosts, makeContacts(c, spec.phases.back()), static_cast<int>(running.size()), holds);
  auto terminal = integrate(c, makeDiff(c, spec.phases.back(), tcosts), 0.0);

  for (std::size_t i = 0; i < spec.outputFrames.size(); ++i)
    frameId(c, spec.outputFrames[i],
            Where{"output.frames[" + std::to_string(i) + "]", spec.outputWhere.line});
  b.outputFrames = spec.outputFrames;

  b.problem = std::make_shared<ocp::ShootingProblem>(c.x0, std::move(running), terminal);
  if (single) b.outer = std::make_shared<detail::AugmentedLagrangian>(b.model, spec.formulation, std::move(holds));

  // initial guess
  const int T = b.problem->T();
  b.us0.resize(T);
  for (int k = 0; k < T; ++k) b.us0[k] = VectorX::Zero(b.problem->runningModels()[k]->nu());
  b.xs0.assign(T + 1, c.x0);
  if (spec.solver.initialGuess == "rollout") {
    b.problem->rollout(b.us0, b.xs0);
  } else if (spec.solver.initialGuess == "quasi_static") {
    b.problem->quasiStatic(b.us0, b.xs0);
  }
  return b;
}

BuiltProblem loadProblem(const std::string& path) { return buildProblem(parseProblem(path)); }

std::vector<Vector3> framePositions(const Model& model, const std::string& frame,
                                    const std::vector<VectorX>& xs) {
  const int f = model.getFrameId(frame);
  Data data(model);
  std::vector<Vector3> p;
  p.reserve(xs.size());
  for (const auto& x : xs) {
    forwardKinematics(model, data, x.head(model.nq));
    p.push_back(updateFramePlacement(model, data, f).p);
  }
  return p;
}

}  // namespace mcop::problem
