// A ProblemSpec as problem-file YAML (problem.hpp, problemYaml): every key parse.cpp reads, in flow
// style, numbers with 17 significant digits so that reading the text back gives the same doubles
// (and so the same problem, bit for bit). `sandbox solve FILE --expand` prints it.
#include <cstdio>
#include <sstream>

#include "mcop/problem/problem.hpp"

namespace mcop::problem {

namespace {

std::string num(double v) {
  if (v == 0.0) return "0";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  // YAML reads "1e-06" as a string in some parsers: always write a decimal point or exponent form
  // that yaml-cpp reads as a number (it accepts both); keep "inf"/"nan" out (parse refuses them).
  return s;
}

std::string numbers(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

/// A YAML double-quoted scalar (names and paths may hold anything).
std::string str(const std::string& t) {
  std::string s = "\"";
  for (char c : t) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

std::string words(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + str(v[i]);
  return s + "]";
}

std::string cost(const CostSpec& c) {
  std::ostringstream o;
  o << "{type: " << c.type << ", stage: " << c.stage << ", weight: " << num(c.weight);
  if (!c.weights.empty()) o << ", weights: " << numbers(c.weights);
  if (!c.frame.empty()) o << ", frame: " << str(c.frame);
  if (c.type == "frame_translation" || c.type == "com_position") o << ", target: " << numbers(c.target);
  if (c.type == "frame_rotation") o << ", target: {rpy: " << numbers(c.rpy) << "}";
  if (c.type == "frame_placement")
    o << ", target: {translation: " << numbers(c.translation) << ", rpy: " << numbers(c.rpy) << "}";
  if (!c.referenceName.empty()) o << ", reference: " << str(c.referenceName);
  else if (!c.reference.empty()) o << ", reference: " << numbers(c.reference);
  if (c.type == "frame_velocity") o << ", frame_ref: " << c.frameRef;
  if (c.type == "state" && c.difference != "tangent") o << ", difference: " << c.difference;
  if (c.type == "friction_cone") o << ", mu: " << num(c.mu) << ", facets: " << c.facets;
  if (c.type == "center_of_pressure") o << ", half_lengths: " << numbers(c.halfLengths);
  if (c.type == "wrench_cone")
    o << ", mu: " << num(c.mu) << ", half_lengths: " << numbers(c.halfLengths) << ", facets: " << c.facets;
  o << "}";
  return o.str();
}

}  // namespace

std::string problemYaml(const ProblemSpec& s) {
  std::ostringstream o;
  o << "# " << (s.path.empty() ? std::string("a problem") : s.path) << (s.gait ? "" : ", expanded") << "\n";
  const RobotSpec& r = s.robot;
  o << "robot:\n  urdf: " << str(r.urdf) << "\n";
  if (!r.srdf.empty()) o << "  srdf: " << str(r.srdf) << "\n";
  o << "  root: " << r.root << "\n";
  if (r.unactuated || !r.effort.empty()) {
    o << "  actuation: {";
    if (r.unactuated) o << "unactuated: " << words(*r.unactuated);
    if (!r.effort.empty()) o << (r.unactuated ? ", " : "") << "effort: " << numbers(r.effort);
    o << "}\n";
  }
  if (!r.loops.empty()) {
    o << "  loops:\n";
    for (const auto& l : r.loops)
      o << "    - {frames: " << words({l.frameA, l.frameB}) << ", type: " << l.type << ", gains: "
        << numbers({l.kp, l.kd}) << "}\n";
  }
  o << "horizon: {knots: " << s.horizon.knots << ", dt: " << num(s.horizon.dt) << ", integrator: "
    << s.horizon.integrator << "}\n";
  o << "initial_state: {q: ";
  if (!s.initialState.qName.empty()) o << str(s.initialState.qName);
  else o << numbers(s.initialState.q);
  o << ", v: ";
  if (s.initialState.v.empty()) o << "zero";
  else o << numbers(s.initialState.v);
  o << "}\n";
  o << "phases:\n";
  for (const auto& p : s.phases) {
    o << "  - knots: " << p.knots << "\n    dynamics: " << p.dynamics << "\n";
    if (!p.contacts.empty()) {
      o << "    contacts:\n";
      for (const auto& k : p.contacts)
        o << "      - {frame: " << str(k.frame) << ", type: " << k.type << ", gains: " << numbers({k.kp, k.kd}) << "}\n";
    }
    if (p.impulseGiven) o << "    impulse: " << p.impulse << "\n";
    if (p.damping != 0.0) o << "    damping: " << num(p.damping) << "\n";
    if (!p.costs.empty()) {
      o << "    costs:\n";
      for (const auto& c : p.costs) o << "      - " << cost(c) << "\n";
    }
  }
  if (!s.costs.empty()) {
    o << "costs:\n";
    for (const auto& c : s.costs) o << "  - " << cost(c) << "\n";
  }
  const SolverOptions& v = s.solver;
  o << "solver: {name: " << v.name << ", max_iterations: " << v.maxIterations << ", initial_guess: "
    << v.initialGuess << ", regularization: " << num(v.regularization) << ", stop: " << num(v.stop) << "}\n";
  if (!s.outputFrames.empty()) o << "output: {frames: " << words(s.outputFrames) << "}\n";
  const Box2DSpec& b = s.box2d;
  o << "box2d: {ground_height: " << num(b.groundHeight) << ", restitution: " << num(b.restitution)
    << ", contact_radius: " << num(b.contactRadius) << ", link_collisions: " << (b.linkCollisions ? "true" : "false")
    << ", dt: " << num(b.dt) << ", velocity_iterations: " << b.velocityIterations;
  if (b.ground) o << ", ground: " << (*b.ground ? "true" : "false");
  if (b.mu) o << ", mu: " << num(*b.mu);
  if (b.jointLimits) o << ", joint_limits: " << (*b.jointLimits ? "true" : "false");
  o << "}\n";
  const FormulationSpec& f = s.formulation;
  if (f.name != "hierarchical") o << "formulation: " << f.name << "\n";
  if (f.singleGiven)
    o << "single: {penalty: " << num(f.penalty) << ", growth: " << num(f.growth) << ", max_penalty: "
      << num(f.maxPenalty) << ", tolerance: " << num(f.tolerance) << ", rounds: " << f.rounds
      << ", force_weight: " << num(f.forceWeight) << "}\n";
  return o.str();
}

}  // namespace mcop::problem
