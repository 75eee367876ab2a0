// Problem files: YAML → ProblemSpec (schema, types, finite numbers). Names that need the robot
// (frames, postures, joints) are resolved in build.cpp.
//
// Cost types (every cost also takes `weight` (≥ 0, default 1) and `stage` (running | terminal | impulse,
// default running); `weights` (one per residual entry, ActivationWeightedQuad) where marked [w]):
//   state              {reference: posture name | [nx numbers], default x0,
//                       difference: tangent (x ⊖ x_ref, default) | naive (x − x_ref: the
//                       coordinates subtracted, nx entries; lesson 10)}               [w]
//   control            {reference: [nu numbers], default zeros}  running only          [w]
//   frame_translation  {frame, target: [x, y, z]}                                       [w]
//   frame_placement    {frame, target: {translation: [3], rpy: [3] (default zeros)}}    [w]
//   frame_rotation     {frame, target: {rpy: [r, p, y]}}  R = Rz(y) Ry(p) Rx(r)          [w]
//   frame_velocity     {frame, reference: [6 numbers] ([v; ω], default zeros),
//                       frame_ref: local | local_world_aligned (default local)}        [w]
//   com_position       {target: [x, y, z]}                                              [w]
//   com_velocity       {reference: [3 numbers] (ċ, world), default zeros}              [w]
//   centroidal_momentum {reference: [6 numbers] ([m ċ; L_G]: linear, then angular momentum
//                       about the CoM, world axes), default zeros}                      [w]
//   contact_force      {frame (a contact of every phase the cost is in),
//                       reference: [contact dim numbers], default zeros}  running only  [w]
//   friction_cone      {frame (a contact), mu (> 0), facets (≥ 3, default 4)}  running only;
//                       ActivationQuadraticBarrier(−∞, 0): only violations cost; the phase's
//                       touch-down impulse (its impulse knot) is held to the same cone
//   center_of_pressure {frame (a 6d contact), half_lengths: [lx, ly] (> 0)}  running only;
//                       the same barrier
//   wrench_cone        {frame (a 6d contact), mu (> 0), half_lengths: [lx, ly] (> 0), facets (≥ 3,
//                       default 4)}  running only; the same barrier on the whole contact wrench
//                       cone of the sole: friction, centre of pressure and yaw torque
//   joint_limits       {}  q within the URDF position limits (barrier; unbounded joints free)
//   torque_limits      {}  u within ±URDF effort (barrier)  running only
// Contact costs (contact_force, friction_cone, center_of_pressure, wrench_cone) belong to contact phases:
// a global one must name a contact of every phase.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "mcop/problem/problem.hpp"
#include "mcop/file.hpp"

namespace mcop::problem {

ProblemError::ProblemError(const std::string& key, int line, const std::string& message)
    : Error((key.empty() ? std::string() : key + ": ") + message +
            (line > 0 ? " (line " + std::to_string(line) + ")" : std::string())),
      key_(key), line_(line), message_(message) {}

namespace {

constexpr long long kMaxKnots = 100000;  // beyond this a horizon is a typo, not a problem

int lineOf(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

Where whereOf(const std::string& key, const YAML::Node& n) { return Where{key, lineOf(n)}; }

[[noreturn]] void fail(const std::string& key, const YAML::Node& n, const std::string& message) {
  throw ProblemError(key, lineOf(n), message);
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string quoted(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

/// A mapping whose keys must all be known: unknown and repeated keys are errors (typos).
class Map {
 public:
  Map(const YAML::Node& node, std::string key, const std::vector<std::string>& allowed)
      : node_(node), key_(std::move(key)) {
    if (!node.IsMap()) fail(key_, node, "expected a mapping, got " + quoted(node));
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      if (!kv.first.IsScalar()) fail(key_, kv.first, "keys must be plain words");
      if (!seen.insert(name).second) fail(path(name), kv.first, "key given twice");
      bool known = false;
      for (const auto& a : allowed) known = known || a == name;
      if (!known)
        fail(path(name), kv.first, "unknown key '" + name + "' (known here: " + join(allowed) + ")");
    }
  }
  bool has(const std::string& name) const { return node_[name].IsDefined(); }
  YAML::Node get(const std::string& name) const { return node_[name]; }
  YAML::Node require(const std::string& name) const {
    if (!has(name)) fail(path(name), node_, "missing (required)");
    return node_[name];
  }
  std::string path(const std::string& name) const { return key_.empty() ? name : key_ + "." + name; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string key_;
};

std::string readString(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar() || n.Scalar().empty()) fail(key, n, "expected a word, got " + quoted(n));
  return n.Scalar();
}

std::string readChoice(const YAML::Node& n, const std::string& key,
                       const std::vector<std::string>& choices) {
  const std::string s = readString(n, key);
  for (const auto& c : choices)
    if (s == c) return s;
  fail(key, n, "'" + s + "' is not one of " + join(choices));
}

double readDouble(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(key, n, "expected a number, got " + quoted(n));
  double x = 0.0;
  try {
    x = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, n, "expected a number, got " + quoted(n));
  }
  if (!std::isfinite(x)) fail(key, n, "must be finite, got " + quoted(n));
  return x;
}

double readNonNegative(const YAML::Node& n, const std::string& key) {
  const double x = readDouble(n, key);
  if (x < 0.0) fail(key, n, "must be ≥ 0, got " + quoted(n));
  return x;
}

long long readInteger(const YAML::Node& n, const std::string& key, long long lo, long long hi) {
  if (!n.IsScalar()) fail(key, n, "expected a whole number, got " + quoted(n));
  long long k = 0;
  try {
    k = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, n, "expected a whole number, got " + quoted(n));
  }
  if (k < lo || k > hi)
    fail(key, n, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " +
                     quoted(n));
  return k;
}

std::vector<double> readNumbers(const YAML::Node& n, const std::string& key, int size = -1) {
  if (!n.IsSequence()) fail(key, n, "expected a list of numbers, got " + quoted(n));
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i)
    v.push_back(readDouble(n[i], key + "[" + std::to_string(i) + "]"));
  if (size >= 0 && static_cast<int>(v.size()) != size)
    fail(key, n, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
  return v;
}

std::vector<std::string> readWords(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence()) fail(key, n, "expected a list of names, got " + quoted(n));
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n.size(); ++i)
    v.push_back(readString(n[i], key + "[" + std::to_string(i) + "]"));
  return v;
}

std::string resolvePath(const std::string& baseDir, const std::string& p) {
  std::filesystem::path path(p);
  if (path.is_relative()) path = std::filesystem::path(baseDir) / path;
  return path.lexically_normal().string();
}

RobotSpec readRobot(const YAML::Node& n, const std::string& baseDir) {
  const Map m(n, "robot", {"urdf", "srdf", "root", "actuation", "loops"});
  RobotSpec r;
  r.where = whereOf("robot.urdf", m.require("urdf"));
  r.urdf = resolvePath(baseDir, readString(m.get("urdf"), "robot.urdf"));
  if (m.has("srdf")) {
    r.srdfWhere = whereOf("robot.srdf", m.get("srdf"));
    r.srdf = resolvePath(baseDir, readString(m.get("srdf"), "robot.srdf"));
  }
  if (m.has("root")) {
    r.rootWhere = whereOf("robot.root", m.get("root"));
    r.root = readChoice(m.get("root"), "robot.root", {"fixed", "planar", "free"});
  }
  if (m.has("actuation")) {
    const Map a(m.get("actuation"), "robot.actuation", {"unactuated", "effort"});
    if (a.has("unactuated")) {
      r.unactuatedWhere = whereOf("robot.actuation.unactuated", a.get("unactuated"));
      r.unactuated = readWords(a.get("unactuated"), "robot.actuation.unactuated");
    }
    if (a.has("effort")) {
      r.effortWhere = whereOf("robot.actuation.effort", a.get("effort"));
      r.effort = readNumbers(a.get("effort"), "robot.actuation.effort");
      for (std::size_t i = 0; i < r.effort.size(); ++i)
        if (!(r.effort[i] > 0.0))
          fail("robot.actuation.effort[" + std::to_string(i) + "]", a.get("effort")[i],
               "an effort limit must be > 0, got " + quoted(a.get("effort")[i]));
    }
  }
  if (m.has("loops")) {
    const YAML::Node ls = m.get("loops");
    if (!ls.IsSequence()) fail("robot.loops", ls, "expected a list of loop closures, got " + quoted(ls));
    for (std::size_t i = 0; i < ls.size(); ++i) {
      const std::string lk = "robot.loops[" + std::to_string(i) + "]";
      const Map lm(ls[i], lk, {"frames", "type", "gains"});
      LoopSpec l;
      l.where = whereOf(lk + ".frames", lm.require("frames"));
      const std::vector<std::string> f = readWords(lm.get("frames"), lk + ".frames");
      if (f.size() != 2) fail(lk + ".frames", lm.get("frames"), "a loop closure joins two frames: [A, B]");
      l.frameA = f[0];
      l.frameB = f[1];
      if (lm.has("type")) l.type = readChoice(lm.get("type"), lk + ".type", {"planar", "3d"});
      if (lm.has("gains")) {
        const std::vector<double> g = readNumbers(lm.get("gains"), lk + ".gains", 2);
        if (!(g[0] >= 0.0) || !(g[1] >= 0.0)) fail(lk + ".gains", lm.get("gains"), "the gains [kp, kd] must be ≥ 0");
        l.kp = g[0];
        l.kd = g[1];
      }
      r.loops.push_back(l);
    }
  }
  return r;
}

HorizonSpec readHorizon(const YAML::Node& n) {
  const Map m(n, "horizon", {"knots", "dt", "integrator"});
  HorizonSpec h;
  h.where = whereOf("horizon", n);
  // knots may be left out when phases or a gait give them (0 here; readDocument sets the sum).
  if (m.has("knots")) h.knots = static_cast<int>(readInteger(m.get("knots"), "horizon.knots", 1, kMaxKnots));
  h.dt = readDouble(m.require("dt"), "horizon.dt");
  if (h.dt <= 0.0) fail("horizon.dt", m.get("dt"), "must be > 0, got " + quoted(m.get("dt")));
  // Beyond a second per knot no integrator of ours keeps a robot's dynamics meaningful: refused
  // up front rather than left to diverge into NaN.
  if (h.dt > kMaxDt)
    fail("horizon.dt", m.get("dt"), "must be at most " + std::to_string(static_cast<int>(kMaxDt)) + " s, got " + quoted(m.get("dt")));
  if (m.has("integrator")) {
    h.integratorWhere = whereOf("horizon.integrator", m.get("integrator"));
    h.integrator = readChoice(m.get("integrator"), "horizon.integrator", {"euler", "rk4"});
  }
  return h;
}

InitialStateSpec readInitialState(const YAML::Node& n) {
  const Map m(n, "initial_state", {"q", "v"});
  InitialStateSpec s;
  if (m.has("q")) {
    const YAML::Node q = m.get("q");
    s.qWhere = whereOf("initial_state.q", q);
    if (q.IsSequence()) {
      s.qName.clear();
      s.q = readNumbers(q, "initial_state.q");
    } else {
      s.qName = readString(q, "initial_state.q");
    }
  }
  if (m.has("v")) {
    const YAML::Node v = m.get("v");
    s.vWhere = whereOf("initial_state.v", v);
    if (v.IsSequence()) {
      s.v = readNumbers(v, "initial_state.v");
    } else if (readString(v, "initial_state.v") != "zero") {
      fail("initial_state.v", v, "expected 'zero' or a list of numbers, got " + quoted(v));
    }
  }
  return s;
}

CostSpec readCost(const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) fail(key, n, "expected a mapping, got " + quoted(n));
  if (!n["type"].IsDefined()) fail(key + ".type", n, "missing (required)");
  CostSpec c;
  c.where = whereOf(key, n);
  c.type = readChoice(n["type"], key + ".type",
                      {"state", "control", "frame_translation", "frame_placement", "frame_rotation",
                       "frame_velocity", "com_position", "com_velocity", "centroidal_momentum",
                       "contact_force", "friction_cone", "center_of_pressure", "wrench_cone",
                       "joint_limits", "torque_limits"});
  const bool barrier = c.type == "friction_cone" || c.type == "center_of_pressure" || c.type == "wrench_cone" ||
                       c.type == "joint_limits" || c.type == "torque_limits";
  std::vector<std::string> allowed{"type", "weight", "stage"};
  if (!barrier) allowed.push_back("weights");  // barriers have their own activation
  const bool isFrame = c.type == "frame_translation" || c.type == "frame_placement" ||
                       c.type == "frame_rotation";
  if (isFrame) {
    allowed.push_back("frame");
    allowed.push_back("target");
  } else if (c.type == "com_position") {
    allowed.push_back("target");
  } else if (c.type == "state") {
    allowed.insert(allowed.end(), {"reference", "difference"});
  } else if (c.type == "frame_velocity") {
    allowed.insert(allowed.end(), {"frame", "reference", "frame_ref"});
  } else if (c.type == "contact_force") {
    allowed.insert(allowed.end(), {"frame", "reference"});
  } else if (c.type == "friction_cone") {
    allowed.insert(allowed.end(), {"frame", "mu", "facets"});
  } else if (c.type == "center_of_pressure") {
    allowed.insert(allowed.end(), {"frame", "half_lengths"});
  } else if (c.type == "wrench_cone") {
    allowed.insert(allowed.end(), {"frame", "mu", "half_lengths", "facets"});
  } else if (!barrier) {
    allowed.push_back("reference");
  }
  const Map m(n, key, allowed);
  if (m.has("weight")) {
    c.weight = readNonNegative(m.get("weight"), key + ".weight");
    if (c.weight > kMaxWeight)
      fail(key + ".weight", m.get("weight"), "must be at most 1e12 (larger weights only overflow), got " +
                                                 quoted(m.get("weight")));
  }
  if (m.has("weights")) {
    c.weightsWhere = whereOf(key + ".weights", m.get("weights"));
    c.weights = readNumbers(m.get("weights"), key + ".weights");
    for (std::size_t i = 0; i < c.weights.size(); ++i)
      if (c.weights[i] < 0.0)
        fail(key + ".weights[" + std::to_string(i) + "]", m.get("weights")[i], "must be ≥ 0");
    if (c.weights.empty()) fail(key + ".weights", m.get("weights"), "must not be empty");
  }
  if (m.has("stage")) {
    c.stageWhere = whereOf(key + ".stage", m.get("stage"));
    c.stage = readChoice(m.get("stage"), key + ".stage", {"running", "terminal", "impulse"});
    if (c.stage == "impulse" && c.type != "contact_force" && c.type != "friction_cone")
      fail(key + ".stage", m.get("stage"), "only contact_force and friction_cone costs act on an impulse knot");
  } else {
    c.stageWhere = whereOf(key, n);
  }
  if (std::find(allowed.begin(), allowed.end(), "frame") != allowed.end()) {
    c.frameWhere = whereOf(key + ".frame", m.require("frame"));
    c.frame = readString(m.get("frame"), key + ".frame");
  }
  if (isFrame) {
    const YAML::Node t = m.require("target");
    if (c.type == "frame_translation") {
      c.target = readNumbers(t, key + ".target", 3);
    } else if (c.type == "frame_rotation") {
      const Map tm(t, key + ".target", {"rpy"});
      c.rpy = readNumbers(tm.require("rpy"), key + ".target.rpy", 3);
    } else {
      const Map tm(t, key + ".target", {"translation", "rpy"});
      c.translation = readNumbers(tm.require("translation"), key + ".target.translation", 3);
      c.rpy = tm.has("rpy") ? readNumbers(tm.get("rpy"), key + ".target.rpy", 3)
                            : std::vector<double>{0.0, 0.0, 0.0};
    }
  }
  if (c.type == "com_position") c.target = readNumbers(m.require("target"), key + ".target", 3);
  if (m.has("difference")) {
    c.differenceWhere = whereOf(key + ".difference", m.get("difference"));
    c.difference = readChoice(m.get("difference"), key + ".difference", {"tangent", "naive"});
  }
  if (m.has("frame_ref"))
    c.frameRef = readChoice(m.get("frame_ref"), key + ".frame_ref", {"local", "local_world_aligned"});
  if (c.type == "friction_cone" || c.type == "wrench_cone") {
    const YAML::Node mu = m.require("mu");
    c.muWhere = whereOf(key + ".mu", mu);
    c.mu = readDouble(mu, key + ".mu");
    if (c.mu <= 0.0) fail(key + ".mu", mu, "must be > 0, got " + quoted(mu));
    if (m.has("facets")) c.facets = static_cast<int>(readInteger(m.get("facets"), key + ".facets", 3, 1000));
  }
  if (c.type == "center_of_pressure" || c.type == "wrench_cone") {
    const YAML::Node h = m.require("half_lengths");
    c.halfLengths = readNumbers(h, key + ".half_lengths", 2);
    for (std::size_t i = 0; i < 2; ++i)
      if (c.halfLengths[i] <= 0.0)
        fail(key + ".half_lengths[" + std::to_string(i) + "]", h[i], "must be > 0, got " + quoted(h[i]));
  }
  if (m.has("reference")) {
    const YAML::Node r = m.get("reference");
    c.referenceWhere = whereOf(key + ".reference", r);
    if (r.IsSequence()) {
      const int size = c.type == "frame_velocity" || c.type == "centroidal_momentum" ? 6
                       : c.type == "com_velocity"                                  ? 3
                                                                                   : -1;
      c.reference = readNumbers(r, key + ".reference", size);
    } else if (c.type == "state") {
      c.referenceName = readString(r, key + ".reference");
    } else {
      fail(key + ".reference", r, "expected a list of numbers, got " + quoted(r));
    }
  }
  return c;
}

std::vector<CostSpec> readCosts(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence()) fail(key, n, "expected a list of costs, got " + quoted(n));
  std::vector<CostSpec> costs;
  for (std::size_t i = 0; i < n.size(); ++i)
    costs.push_back(readCost(n[i], key + "[" + std::to_string(i) + "]"));
  return costs;
}

PhaseSpec readPhase(const YAML::Node& n, const std::string& key) {
  const Map m(n, key, {"knots", "dynamics", "contacts", "costs", "impulse", "damping"});
  PhaseSpec p;
  p.where = whereOf(key, n);
  p.knots = static_cast<int>(readInteger(m.require("knots"), key + ".knots", 1, kMaxKnots));
  if (m.has("dynamics"))
    p.dynamics = readChoice(m.get("dynamics"), key + ".dynamics", {"free", "contact"});
  if (m.has("contacts")) {
    const YAML::Node cs = m.get("contacts");
    if (!cs.IsSequence()) fail(key + ".contacts", cs, "expected a list of contacts, got " + quoted(cs));
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const std::string ck = key + ".contacts[" + std::to_string(i) + "]";
      const Map cm(cs[i], ck, {"frame", "type", "gains"});
      ContactSpec c;
      c.where = whereOf(ck + ".frame", cm.require("frame"));
      c.frame = readString(cm.get("frame"), ck + ".frame");
      if (cm.has("type")) c.type = readChoice(cm.get("type"), ck + ".type", {"3d", "6d", "planar"});
      if (cm.has("gains")) {
        // Baumgarte stabilisation a_c + kd v_c + kp err_c = 0 (contact_model.hpp).
        const std::vector<double> g = readNumbers(cm.get("gains"), ck + ".gains", 2);
        if (!(g[0] >= 0.0) || !(g[1] >= 0.0))
          fail(ck + ".gains", cm.get("gains"), "the gains [kp, kd] must be ≥ 0");
        c.kp = g[0];
        c.kd = g[1];
      }
      for (const auto& other : p.contacts)
        if (other.frame == c.frame) fail(ck + ".frame", cm.get("frame"), "frame '" + c.frame + "' is in contact twice");
      p.contacts.push_back(c);
    }
  }
  if (p.dynamics == "free" && !p.contacts.empty())
    fail(key + ".contacts", m.get("contacts"), "a phase with free dynamics has no contacts (write dynamics: contact)");
  if (p.dynamics == "contact" && p.contacts.empty())
    fail(key + ".contacts", m.has("contacts") ? m.get("contacts") : n,
         "a phase with contact dynamics needs at least one contact");
  if (m.has("costs")) p.costs = readCosts(m.get("costs"), key + ".costs");
  if (m.has("damping")) {
    p.damping = readDouble(m.get("damping"), key + ".damping");
    if (!(p.damping >= 0.0) || p.damping > 1.0)
      fail(key + ".damping", m.get("damping"), "the contact damping must be in [0, 1], got " + quoted(m.get("damping")));
  }
  if (m.has("impulse")) {
    p.impulseGiven = true;
    p.impulseWhere = whereOf(key + ".impulse", m.get("impulse"));
    p.impulse = readChoice(m.get("impulse"), key + ".impulse", {"auto", "none"});
  } else {
    p.impulseWhere = whereOf(key, n);
  }
  return p;
}

SolverOptions readSolver(const YAML::Node& n) {
  const Map m(n, "solver", {"name", "max_iterations", "initial_guess", "regularization", "stop"});
  SolverOptions s;
  if (m.has("name")) s.name = readChoice(m.get("name"), "solver.name", {"ddp", "fddp", "box-fddp"});
  if (m.has("max_iterations"))
    s.maxIterations = static_cast<int>(readInteger(m.get("max_iterations"), "solver.max_iterations", 0, 100000));
  if (m.has("initial_guess"))
    s.initialGuess = readChoice(m.get("initial_guess"), "solver.initial_guess", {"rollout", "quasi_static", "zero"});
  if (m.has("regularization")) s.regularization = readNonNegative(m.get("regularization"), "solver.regularization");
  if (m.has("stop")) {
    s.stop = readDouble(m.get("stop"), "solver.stop");
    if (s.stop <= 0.0) fail("solver.stop", m.get("stop"), "must be > 0, got " + quoted(m.get("stop")));
  }
  return s;
}

std::string numText(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

// single: the augmented Lagrangian of formulation: single (problem.hpp, FormulationSpec).
void readSingle(const YAML::Node& n, FormulationSpec& f) {
  const Map m(n, "single", {"penalty", "growth", "max_penalty", "tolerance", "rounds", "force_weight"});
  f.singleGiven = true;
  f.singleWhere = whereOf("single", n);
  auto positive = [&](const char* key, double lo, double hi) {
    const double x = readDouble(m.get(key), std::string("single.") + key);
    if (!(x >= lo && x <= hi))
      fail(std::string("single.") + key, m.get(key), "must be in [" + numText(lo) + ", " + numText(hi) + "], got " +
                                                     quoted(m.get(key)));
    return x;
  };
  if (m.has("penalty")) f.penalty = positive("penalty", 1e-6, kMaxWeight);
  if (m.has("growth")) f.growth = positive("growth", 1.0, 1e3);
  if (m.has("max_penalty")) f.maxPenalty = positive("max_penalty", 1e-6, kMaxWeight);
  if (m.has("tolerance")) f.tolerance = positive("tolerance", 1e-9, 1.0);
  if (m.has("force_weight")) f.forceWeight = positive("force_weight", 0.0, kMaxWeight);
  if (m.has("rounds")) f.rounds = static_cast<int>(readInteger(m.get("rounds"), "single.rounds", 0, 1000));
  if (f.maxPenalty < f.penalty) fail("single.max_penalty", m.get("max_penalty"), "must be at least single.penalty");
}

Box2DSpec readBox2D(const YAML::Node& n) {
  const Map m(n, "box2d", {"ground", "ground_height", "mu", "restitution", "contact_radius",
                           "link_collisions", "joint_limits", "dt", "velocity_iterations"});
  Box2DSpec b;
  b.where = whereOf("box2d", n);
  auto flag = [&](const char* key) {
    const YAML::Node v = m.get(key);
    if (!v.IsScalar() || (v.Scalar() != "true" && v.Scalar() != "false"))
      fail(std::string("box2d.") + key, v, "expected true or false, got " + quoted(v));
    return v.Scalar() == "true";
  };
  if (m.has("ground")) b.ground = flag("ground");
  if (m.has("ground_height")) b.groundHeight = readDouble(m.get("ground_height"), "box2d.ground_height");
  if (m.has("mu")) b.mu = readNonNegative(m.get("mu"), "box2d.mu");
  if (m.has("restitution")) {
    b.restitution = readNonNegative(m.get("restitution"), "box2d.restitution");
    if (b.restitution > 1.0) fail("box2d.restitution", m.get("restitution"), "must be in [0, 1]");
  }
  if (m.has("contact_radius")) {
    b.contactRadius = readDouble(m.get("contact_radius"), "box2d.contact_radius");
    if (!(b.contactRadius > 0.0 && b.contactRadius <= 0.1))
      fail("box2d.contact_radius", m.get("contact_radius"), "must be in (0, 0.1] m");
  }
  if (m.has("link_collisions")) b.linkCollisions = flag("link_collisions");
  if (m.has("joint_limits")) b.jointLimits = flag("joint_limits");
  if (m.has("dt")) {
    b.dt = readDouble(m.get("dt"), "box2d.dt");
    if (!(b.dt >= 1e-5 && b.dt <= 0.05)) fail("box2d.dt", m.get("dt"), "must be in [1e-5, 0.05] s");
  }
  if (m.has("velocity_iterations"))
    b.velocityIterations = static_cast<int>(readInteger(m.get("velocity_iterations"), "box2d.velocity_iterations", 1, 10000));
  return b;
}

// gait: {feet: [{name, frames, type}], sequence: [{knots} | {swing: [feet], knots, length, height}]
//        or name: walk | trot | pace | bound | jump with steps, step_knots, support_knots,
//        step_length, step_height; mu, cone_weight, swing_weight, touchdown_weight, com_weight, com_weights,
//        impulse_weight, arc (parabola | smooth), gains, damping,
//        impulse} (README, "Gaits").
GaitSpec readGait(const YAML::Node& n, const std::string& root) {
  const Map m(n, "gait", {"feet", "sequence", "name", "steps", "step_knots", "support_knots", "step_length",
                          "step_height", "mu", "cone_weight", "swing_weight", "touchdown_weight", "com_weight", "com_weights", "impulse_weight", "arc", "gains",
                          "damping", "impulse"});
  GaitSpec g;
  g.where = whereOf("gait", n);
  const YAML::Node feet = m.require("feet");
  if (!feet.IsSequence() || feet.size() == 0) fail("gait.feet", feet, "expected a non-empty list of feet");
  for (std::size_t i = 0; i < feet.size(); ++i) {
    const std::string k = "gait.feet[" + std::to_string(i) + "]";
    const Map fm(feet[i], k, {"name", "frames", "type", "half_lengths"});
    GaitFoot f;
    f.where = whereOf(k, feet[i]);
    f.name = readString(fm.require("name"), k + ".name");
    f.frames = readWords(fm.require("frames"), k + ".frames");
    if (f.frames.empty()) fail(k + ".frames", fm.get("frames"), "a foot needs at least one contact frame");
    f.type = fm.has("type") ? readChoice(fm.get("type"), k + ".type", {"planar", "3d", "6d"})
                            : (root == "planar" ? "planar" : "3d");
    if (fm.has("half_lengths")) {
      if (f.type != "6d") fail(k + ".half_lengths", fm.get("half_lengths"), "half_lengths belong to a 6d foot (a sole)");
      f.halfLengths = readNumbers(fm.get("half_lengths"), k + ".half_lengths", 2);
      for (double h : f.halfLengths)
        if (!(h > 0.0) || h > 10.0) fail(k + ".half_lengths", fm.get("half_lengths"), "each half length must be in (0, 10] m");
    }
    for (const auto& o : g.feet)
      if (o.name == f.name) fail(k + ".name", fm.get("name"), "foot '" + f.name + "' is named twice");
    g.feet.push_back(f);
  }
  const auto footIndex = [&](const std::string& name, const std::string& key, const YAML::Node& at) {
    for (std::size_t i = 0; i < g.feet.size(); ++i)
      if (g.feet[i].name == name) return i;
    std::string names;
    for (const auto& f : g.feet) names += (names.empty() ? "" : ", ") + f.name;
    fail(key, at, "no foot '" + name + "' (feet: " + names + ")");
  };
  const auto number = [&](const char* key, double fallback, double lo) {
    if (!m.has(key)) return fallback;
    const double v = readDouble(m.get(key), std::string("gait.") + key);
    if (!(v >= lo)) fail(std::string("gait.") + key, m.get(key), "must be ≥ " + std::to_string(lo).substr(0, 4));
    return v;
  };
  g.mu = number("mu", 0.0, 0.0);
  g.coneWeight = number("cone_weight", 1000.0, 0.0);
  g.swingWeight = number("swing_weight", 1e4, 0.0);
  g.touchdownWeight = number("touchdown_weight", 1e7, 0.0);
  g.comWeight = number("com_weight", 0.0, 0.0);
  if (m.has("com_weights")) {
    g.comWeights = readNumbers(m.get("com_weights"), "gait.com_weights", 3);
    for (double w : g.comWeights)
      if (!(w >= 0.0) || w > kMaxWeight)
        fail("gait.com_weights", m.get("com_weights"), "each of the CoM cost's weights [x, y, z] must be in [0, 1e12]");
  }
  g.impulseWeight = number("impulse_weight", 0.0, 0.0);
  g.damping = number("damping", 0.0, 0.0);
  for (double w : {g.coneWeight, g.swingWeight, g.touchdownWeight, g.comWeight, g.impulseWeight})
    if (w > kMaxWeight) fail("gait", n, "a gait weight must be at most 1e12");
  if (g.damping > 1.0) fail("gait.damping", m.get("damping"), "the contact damping must be in [0, 1]");
  if (m.has("gains")) {
    const std::vector<double> gg = readNumbers(m.get("gains"), "gait.gains", 2);
    if (!(gg[0] >= 0.0) || !(gg[1] >= 0.0)) fail("gait.gains", m.get("gains"), "the gains [kp, kd] must be ≥ 0");
    g.kp = gg[0];
    g.kd = gg[1];
  }
  if (m.has("impulse")) g.impulse = readChoice(m.get("impulse"), "gait.impulse", {"auto", "none"});
  if (m.has("arc")) g.arc = readChoice(m.get("arc"), "gait.arc", {"parabola", "smooth"});
  if (m.has("sequence") == m.has("name"))
    fail("gait", n, "give either a sequence of steps or a gait name (walk, trot, pace, bound, jump)");
  if (m.has("sequence")) {
    const YAML::Node sq = m.get("sequence");
    if (!sq.IsSequence() || sq.size() == 0) fail("gait.sequence", sq, "expected a non-empty list of steps");
    for (std::size_t i = 0; i < sq.size(); ++i) {
      const std::string k = "gait.sequence[" + std::to_string(i) + "]";
      const Map sm(sq[i], k, {"knots", "swing", "length", "height"});
      GaitStep st;
      st.where = whereOf(k, sq[i]);
      st.knots = static_cast<int>(readInteger(sm.require("knots"), k + ".knots", 1, kMaxKnots));
      if (sm.has("swing")) {
        for (const auto& f : readWords(sm.get("swing"), k + ".swing")) {
          footIndex(f, k + ".swing", sm.get("swing"));
          st.swing.push_back(f);
        }
        if (st.swing.empty()) fail(k + ".swing", sm.get("swing"), "name the feet that swing");
      }
      if (sm.has("length")) st.length = readDouble(sm.get("length"), k + ".length");
      if (sm.has("height")) st.height = readNonNegative(sm.get("height"), k + ".height");
      if ((sm.has("length") || sm.has("height")) && st.swing.empty())
        fail(k, sq[i], "length and height belong to a swing (name its feet: swing: [...])");
      g.sequence.push_back(st);
    }
    return g;
  }
  g.name = readChoice(m.get("name"), "gait.name", {"walk", "trot", "pace", "bound", "jump"});
  for (const char* k : {"steps", "step_knots", "support_knots", "step_length"})
    if (!m.has(k)) fail(std::string("gait.") + k, n, std::string("a named gait needs ") + k);
  g.steps = static_cast<int>(readInteger(m.get("steps"), "gait.steps", 1, 1000));
  g.stepKnots = static_cast<int>(readInteger(m.get("step_knots"), "gait.step_knots", 1, kMaxKnots));
  g.supportKnots = static_cast<int>(readInteger(m.get("support_knots"), "gait.support_knots", 1, kMaxKnots));
  g.stepLength = readDouble(m.get("step_length"), "gait.step_length");
  g.stepHeight = m.has("step_height") ? readNonNegative(m.get("step_height"), "gait.step_height") : 0.0;
  // The swing groups of each gait, in order (feet for four legs: [LF, RF, LH, RH], Crocoddyl's
  // walking order RH, RF, LH, LF); walk with other counts swings the feet one by one as listed.
  std::vector<std::vector<std::size_t>> groups;
  const std::size_t nf = g.feet.size();
  if (g.name == "jump") {
    std::vector<std::size_t> all;
    for (std::size_t i = 0; i < nf; ++i) all.push_back(i);
    groups.push_back(all);
  } else if (g.name == "walk") {
    if (nf == 4) groups = {{3}, {1}, {2}, {0}};
    else
      for (std::size_t i = 0; i < nf; ++i) groups.push_back({i});
  } else {
    if (nf != 4) fail("gait.name", m.get("name"), g.name + " needs four feet [LF, RF, LH, RH], got " + std::to_string(nf));
    if (g.name == "trot") groups = {{0, 3}, {1, 2}};
    if (g.name == "pace") groups = {{0, 2}, {1, 3}};
    if (g.name == "bound") groups = {{0, 1}, {2, 3}};
  }
  for (int i = 0; i < g.steps; ++i) {
    GaitStep support;
    support.knots = g.supportKnots;
    support.where = g.where;
    g.sequence.push_back(support);
    GaitStep sw;
    sw.knots = g.stepKnots;
    sw.length = g.stepLength;
    sw.height = g.stepHeight;
    sw.where = g.where;
    for (std::size_t f : groups[static_cast<std::size_t>(i) % groups.size()]) sw.swing.push_back(g.feet[f].name);
    g.sequence.push_back(sw);
  }
  GaitStep last;
  last.knots = g.supportKnots;
  last.where = g.where;
  g.sequence.push_back(last);
  return g;
}

/// horizon.knots taken from the phases' or the gait's sum (refused beyond the horizon limit).
int knotsOfSum(long long total, const char* key, const YAML::Node& at) {
  if (total > kMaxKnots)
    fail(key, at, "the knots add up to " + std::to_string(total) + ", more than " + std::to_string(kMaxKnots));
  return static_cast<int>(total);
}

ProblemSpec readDocument(const YAML::Node& root, const std::string& baseDir, const std::string& source) {
  if (root.IsNull() || !root.IsDefined()) throw ProblemError("", 0, source + " is empty: expected a mapping");
  const Map m(root, "", {"robot", "horizon", "initial_state", "phases", "gait", "costs", "solver", "output", "box2d",
                         "formulation", "single"});
  ProblemSpec s;
  s.path = source;
  s.baseDir = baseDir;
  s.robot = readRobot(m.require("robot"), baseDir);
  s.horizon = readHorizon(m.require("horizon"));
  if (m.has("initial_state")) s.initialState = readInitialState(m.get("initial_state"));
  if (m.has("phases")) {
    const YAML::Node ph = m.get("phases");
    if (!ph.IsSequence() || ph.size() == 0)
      fail("phases", ph, "expected a non-empty list of phases, got " + quoted(ph));
    long long total = 0;
    for (std::size_t i = 0; i < ph.size(); ++i) {
      s.phases.push_back(readPhase(ph[i], "phases[" + std::to_string(i) + "]"));
      total += s.phases.back().knots;
    }
    if (s.horizon.knots == 0) s.horizon.knots = knotsOfSum(total, "phases", ph);
    if (total != s.horizon.knots)
      fail("horizon.knots", m.get("horizon")["knots"],
           std::to_string(s.horizon.knots) + " knots, but the phases add up to " + std::to_string(total));
    if (m.has("gait")) fail("gait", m.get("gait"), "a problem has either phases or a gait, not both");
  } else if (m.has("gait")) {
    s.gait = readGait(m.get("gait"), s.robot.root);
    long long total = 0;
    for (const auto& st : s.gait->sequence) total += st.knots;
    if (s.horizon.knots == 0) s.horizon.knots = knotsOfSum(total, "gait", m.get("gait"));
    if (total != s.horizon.knots)
      fail("horizon.knots", m.get("horizon")["knots"],
           std::to_string(s.horizon.knots) + " knots, but the gait's steps add up to " + std::to_string(total));
    PhaseSpec p;  // a placeholder until buildProblem expands the gait
    p.knots = s.horizon.knots;
    p.where = s.gait->where;
    p.impulseWhere = s.gait->where;
    s.phases.push_back(p);
  } else {
    if (s.horizon.knots == 0) fail("horizon.knots", m.get("horizon"), "missing (required without phases or a gait)");
    PhaseSpec p;  // one free-dynamics phase of all knots
    p.knots = s.horizon.knots;
    p.where = s.horizon.where;
    p.impulseWhere = s.horizon.where;
    s.phases.push_back(p);
  }
  if (m.has("costs")) s.costs = readCosts(m.get("costs"), "costs");
  if (m.has("solver")) s.solver = readSolver(m.get("solver"));
  if (m.has("box2d")) s.box2d = readBox2D(m.get("box2d"));
  if (m.has("formulation")) {
    s.formulation.name = readChoice(m.get("formulation"), "formulation", {"hierarchical", "single"});
    s.formulation.where = whereOf("formulation", m.get("formulation"));
  }
  if (m.has("single")) readSingle(m.get("single"), s.formulation);
  if (m.has("output")) {
    const Map o(m.get("output"), "output", {"frames"});
    s.outputWhere = whereOf("output.frames", o.has("frames") ? o.get("frames") : m.get("output"));
    if (o.has("frames")) s.outputFrames = readWords(o.get("frames"), "output.frames");
  }
  return s;
}

ProblemSpec parseText(const std::string& text, const std::string& baseDir, const std::string& source) {
  return readDocument(loadYaml(text), baseDir, source);
}

}  // namespace

void checkYamlDepth(const std::string& text) {
  std::vector<std::size_t> indents;  // block levels open at this point
  int flow = 0, line = 1;
  std::size_t i = 0;
  const auto fail = [&](int depth) {
    throw ProblemError("", line, "nested " + std::to_string(depth) + " levels deep; a problem or lesson file may "
                                 "nest at most " + std::to_string(kMaxYamlDepth));
  };
  while (i < text.size()) {
    // one line
    std::size_t indent = 0;
    while (i < text.size() && text[i] == ' ') ++indent, ++i;
    const bool blank = i >= text.size() || text[i] == '\n' || text[i] == '#';
    if (!blank && flow == 0) {
      while (!indents.empty() && indents.back() >= indent) indents.pop_back();
      indents.push_back(indent);
      int dashes = 0;  // "- - - x": one level per dash
      while (i + 1 < text.size() && text[i] == '-' && (text[i + 1] == ' ' || text[i + 1] == '\n')) {
        ++dashes;
        i += 2;
        while (i < text.size() && text[i] == ' ') ++i;
      }
      if (static_cast<int>(indents.size()) + dashes > kMaxYamlDepth) fail(static_cast<int>(indents.size()) + dashes);
      if (dashes) indents.back() = indent + 2 * static_cast<std::size_t>(dashes);
    }
    char quote = 0;
    for (; i < text.size() && text[i] != '\n'; ++i) {
      const char c = text[i];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '#' && (i == 0 || text[i - 1] == ' ')) {
        while (i < text.size() && text[i] != '\n') ++i;
        break;
      } else if (c == '[' || c == '{') {
        if (++flow + static_cast<int>(indents.size()) > kMaxYamlDepth) fail(flow + static_cast<int>(indents.size()));
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
    }
    ++i;
    ++line;
  }
}

namespace {

/// Counts the parser's events of one document (its first mark kept). YAML::LoadAll loops for ever
/// — growing memory until the machine runs out — on a text whose document starts with a `,`
/// (yaml-cpp 0.7: HandleNextDocument reports an empty document without consuming the token, again
/// and again; the fuzzer found it with a file of one comma), so the documents are walked here, two
/// at most.
class DocumentCounter : public YAML::EventHandler {
 public:
  int events = 0;
  YAML::Mark first;
  void OnDocumentStart(const YAML::Mark& m) override { note(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { note(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { note(m); }
  void OnSequenceEnd() override { ++events; }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { note(m); }
  void OnMapEnd() override { ++events; }

 private:
  void note(const YAML::Mark& m) {
    if (events++ == 0) first = m;
  }
};

}  // namespace

YAML::Node loadYaml(const std::string& text) {
  checkYamlDepth(text);
  try {
    // One document: a second one (after `---`) would otherwise be ignored without a word.
    std::istringstream in(text);
    YAML::Parser parser(in);
    int documents = 0;
    for (; documents < 2; ++documents) {  // never more than two: the second is already an error
      DocumentCounter c;
      if (!parser.HandleNextDocument(c)) break;
      if (documents == 1)
        throw ProblemError("", c.first.line >= 0 ? c.first.line + 1 : 0,
                           c.events <= 2 ? "YAML syntax error: a stray ',' where a value should begin (or a second, "
                                           "empty YAML document)"
                                         : "a second YAML document: a problem or lesson file holds one (remove the `---`)");
    }
    return documents == 0 ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw ProblemError("", e.mark.line >= 0 ? e.mark.line + 1 : 0,
                       "nested too deep for the YAML reader (at most " + std::to_string(kMaxYamlDepth) + " levels)");
  } catch (const YAML::ParserException& e) {
    throw ProblemError("", e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax error: " + e.msg);
  }
}

ProblemSpec parseProblemString(const std::string& yaml, const std::string& baseDir,
                               const std::string& sourceName) {
  return parseText(yaml, baseDir, sourceName);
}

ProblemSpec parseProblem(const std::string& path) {
  std::stringstream ss;
  try {
    ss << readRegularFile(path, kMaxTextFileBytes, "problem file");
  } catch (const Error& e) {
    throw ProblemError("", 0, e.what());
  }
  const std::filesystem::path p(path);
  const std::string base = p.has_parent_path() ? p.parent_path().string() : std::string(".");
  ProblemSpec s = parseText(ss.str(), base, path);
  return s;
}

}  // namespace mcop::problem
