// Problem files meet Box2D (problem_replay.hpp).
#include "mcop/box2d/problem_replay.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/impulse.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"
#include "mcop/problem/lesson.hpp"

namespace mcop::box2d {

namespace {

/// The differential model and data of an integrated knot (Euler or RK4's first stage).
std::pair<const ocp::DiffActionModel*, const ocp::DiffActionData*> diffOf(const ocp::ActionModel& m,
                                                                         const ocp::ActionData& d) {
  if (auto* e = dynamic_cast<const ocp::IntegratedActionEuler*>(&m))
    if (auto* ed = dynamic_cast<const ocp::IntegratedActionData*>(&d))
      return {&e->differential(), ed->diff.get()};
  if (auto* r = dynamic_cast<const ocp::IntegratedActionRK4*>(&m))
    if (auto* rd = dynamic_cast<const ocp::ActionDataRK4*>(&d)) return {&r->differential(), rd->diff[0].get()};
  return {nullptr, nullptr};
}

/// A planar contact's force (x, z) or a 3D one, in world axes.
Vector3 worldForce(const RigidContact& k, const VectorX& lambda, Eigen::Index row) {
  switch (k.type) {
    case ContactType::Planar: return Vector3(lambda[row], 0.0, lambda[row + 1]);
    case ContactType::Point3D: return lambda.segment<3>(row);
    case ContactType::Flat6D: break;
  }
  return Vector3::Constant(NAN);  // a 6D contact is not planar: never mirrored
}

}  // namespace

MirrorOptions mirrorOptionsFor(const problem::BuiltProblem& b) {
  const auto& spec = b.spec;
  const std::string reason = notPlanarReason(*b.model);
  if (!reason.empty())
    throw MirrorError("Box2D mirrors planar models only, and '" + spec.robot.urdf + "' with root '" +
                      spec.robot.root + "' is not planar: " + reason);
  MirrorOptions o;
  o.dt = spec.box2d.dt;
  o.velocityIterations = spec.box2d.velocityIterations;
  o.groundHeight = spec.box2d.groundHeight;
  o.contactRadius = spec.box2d.contactRadius;
  o.linkCollisions = spec.box2d.linkCollisions;
  bool anyContact = false, limits = false;
  auto muOf = [&](const std::string& frame) -> double {
    for (const auto& c : spec.costs)
      if (c.type == "friction_cone" && c.frame == frame) return c.mu;
    for (const auto& p : spec.phases)
      for (const auto& c : p.costs)
        if (c.type == "friction_cone" && c.frame == frame) return c.mu;
    return spec.box2d.mu.value_or(1.0);
  };
  for (const auto& c : spec.costs) limits = limits || c.type == "joint_limits";
  for (const auto& p : spec.phases) {
    for (const auto& c : p.costs) limits = limits || c.type == "joint_limits";
    if (p.dynamics != "contact") continue;
    for (const auto& c : p.contacts) {
      anyContact = true;
      const bool known = std::any_of(o.contacts.begin(), o.contacts.end(),
                                     [&](const ContactSpec& s) { return s.frame == c.frame; });
      if (!known) o.contacts.push_back({c.frame, muOf(c.frame), spec.box2d.restitution});
    }
  }
  o.ground = spec.box2d.ground.value_or(anyContact);
  o.jointLimits = spec.box2d.jointLimits.value_or(limits);
  o.actuation = b.actuation.matrix();
  for (const auto& l : spec.robot.loops) o.loops.emplace_back(l.frameA, l.frameB);
  return o;
}

Trajectory trajectoryFor(const problem::BuiltProblem& b, const solvers::SolverDDP& solver,
                         bool ourForces) {
  Trajectory t;
  t.xs = solver.xs();
  t.us = solver.us();
  t.K = solver.K();
  // The single formulation's contact knots carry the forces after the torques (u = [u_τ; λ]):
  // Box2D is driven by the torques and their gains only, its contact makes its own forces.
  const Eigen::Index nu = b.actuation.nu();
  for (std::size_t k = 0; k < t.us.size(); ++k)
    if (t.us[k].size() > nu) {
      t.us[k] = VectorX(t.us[k].head(nu));
      if (k < t.K.size() && t.K[k].rows() > nu) t.K[k] = MatrixX(t.K[k].topRows(nu));
    }
  const auto& running = b.problem->runningModels();
  const std::size_t T = running.size();
  for (const auto& m : running) t.dts.push_back(m->dt());
  if (b.solver.name == "box-fddp") b.actuation.effortLimits(*b.model, t.lower, t.upper);

  const MirrorOptions o = mirrorOptionsFor(b);
  const std::size_t nc = o.contacts.size();
  auto indexOf = [&](const std::string& frame) -> std::size_t {
    for (std::size_t c = 0; c < nc; ++c)
      if (o.contacts[c].frame == frame) return c;
    return nc;
  };
  if (!ourForces) return t;
  b.problem->calc(t.xs, solver.us());
  t.forces.assign(T, std::vector<Vector3>(nc, Vector3::Constant(NAN)));
  t.impulses.assign(T, std::vector<Vector3>(nc, Vector3::Constant(NAN)));
  for (std::size_t k = 0; k < T; ++k) {
    const auto& model = *running[k];
    const auto& data = *b.problem->runningDatas()[k];
    if (auto* im = dynamic_cast<const ocp::ActionModelImpulse*>(&model)) {
      const auto* id = dynamic_cast<const ocp::ActionDataImpulse*>(&data);
      if (!id) continue;
      Eigen::Index row = 0;
      for (const auto& c : im->contacts()) {
        const std::size_t i = c.isLoop() ? nc : indexOf(c.frameName);
        if (i < nc) t.impulses[k][i] = worldForce(c, id->contact.impulse, row);
        row += c.dim();
      }
      continue;
    }
    const auto [dm, dd] = diffOf(model, data);
    const auto* cm = dynamic_cast<const ocp::DiffActionContactFwd*>(dm);
    if (!cm || !dd || !dd->contact) continue;
    Eigen::Index row = 0;
    for (const auto& c : cm->contacts()) {
      const std::size_t i = c.isLoop() ? nc : indexOf(c.frameName);
      if (i < nc) t.forces[k][i] = worldForce(c, dd->contact->lambda, row);
      row += c.dim();
    }
  }
  return t;
}

ProblemReplay replayProblem(const problem::BuiltProblem& b, const solvers::SolverDDP& solver,
                            bool ourForces) {
  ProblemReplay r;
  r.options = mirrorOptionsFor(b);
  const Trajectory t = trajectoryFor(b, solver, ourForces);
  Mirror mirror(b.model, r.options, &r.warnings);
  r.openLoop = replay(mirror, t, ReplayMode::OpenLoop, b.outputFrames);
  r.closedLoop = replay(mirror, t, ReplayMode::ClosedLoop, b.outputFrames);
  return r;
}

namespace {

problem::CheckResult box2dAgrees(const problem::CheckContext& ctx, const problem::LessonCheck& check) {
  problem::CheckResult r;
  r.kind = check.kind;
  std::string mode = "closed_loop";
  if (auto it = check.args.find("replay"); it != check.args.end()) mode = it->second.text;
  if (mode != "open_loop" && mode != "closed_loop") {
    r.detail = "replay must be open_loop or closed_loop, got '" + mode + "'";
    return r;
  }
  struct Tol {
    const char* name;
    const char* unit;
  };
  const Tol tols[] = {{"joint", "rad"}, {"translation", "m"}, {"frame", "m"}, {"force", "N"},
                      {"total_force", "N"}, {"impulse", "N·s"}};
  bool any = false;
  for (const auto& t : tols) any = any || check.args.count(t.name);
  if (!any) {
    r.detail = "name at least one tolerance: joint, translation, frame, force, total_force or impulse";
    return r;
  }
  ProblemReplay pr;
  try {
    pr.options = mirrorOptionsFor(ctx.built);
    Mirror mirror(ctx.built.model, pr.options, &pr.warnings);
    const Trajectory t = trajectoryFor(ctx.built, ctx.solver);
    pr.openLoop = replay(mirror, t,
                         mode == "open_loop" ? ReplayMode::OpenLoop : ReplayMode::ClosedLoop,
                         ctx.built.outputFrames);
  } catch (const Error& e) {
    r.detail = std::string("Box2D replay failed: ") + e.what();
    return r;
  }
  const ReplayResult& rr = pr.openLoop;
  std::ostringstream os;
  os.precision(4);
  os << mode << ":";
  double worst = 0.0;
  bool ok = rr.finite;
  for (const auto& t : tols) {
    if (!check.args.count(t.name)) continue;
    const double tol = check.number(t.name, 0.0);
    const std::string n = t.name;
    double v = n == "joint" ? rr.maxJointError
             : n == "translation" ? rr.maxTranslationError
             : n == "frame" ? rr.maxFrameError
             : n == "force" ? rr.maxForceError
             : n == "total_force" ? rr.maxTotalForceError
                            : rr.maxImpulseError;
    if (std::isnan(v)) {
      os << " " << n << ": nothing to compare;";
      ok = false;
      worst = std::max(worst, HUGE_VAL);
      continue;
    }
    const double ratio = tol > 0.0 ? v / tol : (v == 0.0 ? 0.0 : HUGE_VAL);
    worst = std::max(worst, ratio);
    ok = ok && v <= tol;
    os << " " << n << " " << v << " " << t.unit << (v <= tol ? " ≤ " : " > ") << tol << ";";
  }
  if (!rr.finite) os << " Box2D's state left the finite numbers;";
  if (!rr.notes.empty()) os << " " << rr.notes.front();
  r.passed = ok;
  r.measured = worst;
  r.detail = os.str();
  if (!r.detail.empty() && r.detail.back() == ';') r.detail.pop_back();
  return r;
}

/// The closed-loop replay of a solved problem, or a failed check result saying why not.
std::optional<ReplayResult> closedLoop(const problem::CheckContext& ctx, problem::CheckResult& r) {
  try {
    const MirrorOptions o = mirrorOptionsFor(ctx.built);
    Mirror mirror(ctx.built.model, o);
    return replay(mirror, trajectoryFor(ctx.built, ctx.solver), ReplayMode::ClosedLoop, ctx.built.outputFrames);
  } catch (const Error& e) {
    r.detail = std::string("Box2D replay failed: ") + e.what();
  }
  return std::nullopt;
}

/// The index of an output frame in the replay, or −1 (with r.detail saying so).
int outputFrame(const ReplayResult& rr, const std::string& frame, problem::CheckResult& r) {
  for (std::size_t f = 0; f < rr.frames.size(); ++f)
    if (rr.frames[f] == frame) return static_cast<int>(f);
  r.detail = "frame '" + frame + "' is not an output frame of the problem (output.frames): the replay does not record it";
  return -1;
}

/// box2d_advances {frame, ratio}: in the closed-loop replay, `frame` (the base) moves along x by at
/// least `ratio` (default 0.8) of what our plan moves it, x_T − x_0. Measured: Box2D's advance over
/// ours.
problem::CheckResult box2dAdvances(const problem::CheckContext& ctx, const problem::LessonCheck& check) {
  problem::CheckResult r;
  r.kind = check.kind;
  const double want = check.number("ratio", 0.8);
  const auto rr = closedLoop(ctx, r);
  if (!rr) return r;
  const std::string frame = check.args.at("frame").text;
  const int f = outputFrame(*rr, frame, r);
  if (f < 0) return r;
  const auto ours = problem::framePositions(*ctx.built.model, frame, ctx.result.xs);
  const auto& theirs = rr->framePositions[static_cast<std::size_t>(f)];
  const double planned = ours.back().x() - ours.front().x();
  const double got = theirs.back().x() - theirs.front().x();
  if (!(std::abs(planned) > 1e-9)) {
    r.detail = "the plan does not move '" + frame + "' along x";
    return r;
  }
  r.measured = rr->finite ? got / planned : NAN;
  r.passed = rr->finite && r.measured >= want;
  std::ostringstream os;
  os.precision(4);
  os << "closed loop: '" << frame << "' advances " << got << " m in Box2D, " << planned << " m in the plan (ratio "
     << r.measured << (r.passed ? " ≥ " : " < ") << want << ")";
  r.detail = os.str();
  return r;
}

/// box2d_stance_slip {slip}: in the closed-loop replay, every contact frame of the plan (an output
/// frame) stays put while our plan holds it: over each run of consecutive running knots in which
/// the frame is one of the knot's contacts, Box2D's position of it moves by at most `slip` (m,
/// default 0.01) in x from where the run starts. Measured: the largest such slip (m).
problem::CheckResult box2dStanceSlip(const problem::CheckContext& ctx, const problem::LessonCheck& check) {
  problem::CheckResult r;
  r.kind = check.kind;
  const double tol = check.number("slip", 0.01);
  const auto rr = closedLoop(ctx, r);
  if (!rr) return r;
  const auto& running = ctx.built.problem->runningModels();
  // Contact frames of each running knot (impulse knots carry the same contacts as the next knot).
  std::vector<std::vector<std::string>> in(running.size());
  for (std::size_t k = 0; k < running.size(); ++k) {
    const std::vector<RigidContact>* cs = nullptr;
    if (auto* im = dynamic_cast<const ocp::ActionModelImpulse*>(running[k].get())) cs = &im->contacts();
    const ocp::DiffActionModel* dm = nullptr;
    if (auto* e = dynamic_cast<const ocp::IntegratedActionEuler*>(running[k].get())) dm = &e->differential();
    if (auto* q = dynamic_cast<const ocp::IntegratedActionRK4*>(running[k].get())) dm = &q->differential();
    if (auto* cm = dynamic_cast<const ocp::DiffActionContactFwd*>(dm)) cs = &cm->contacts();
    if (cs)
      for (const auto& c : *cs)
        if (!c.isLoop()) in[k].push_back(c.frameName);
  }
  double worst = 0.0;
  std::string where;
  int runs = 0;
  std::set<std::string> frames;
  for (const auto& v : in) frames.insert(v.begin(), v.end());
  for (const auto& name : frames) {
    const int f = outputFrame(*rr, name, r);
    if (f < 0) return r;
    const auto& p = rr->framePositions[static_cast<std::size_t>(f)];
    std::size_t k = 0;
    while (k < in.size()) {
      if (std::find(in[k].begin(), in[k].end(), name) == in[k].end()) {
        ++k;
        continue;
      }
      const std::size_t start = k;
      while (k < in.size() && std::find(in[k].begin(), in[k].end(), name) != in[k].end()) ++k;
      ++runs;
      for (std::size_t j = start; j <= k && j < p.size(); ++j) {
        const double d = std::abs(p[j].x() - p[start].x());
        if (!(d <= worst)) {
          worst = std::isfinite(d) ? d : HUGE_VAL;
          where = name + " in its stance from knot " + std::to_string(start) + " (knot " + std::to_string(j) + ")";
        }
      }
    }
  }
  if (runs == 0) {
    r.detail = "the plan has no contact";
    return r;
  }
  r.measured = worst;
  r.passed = rr->finite && worst <= tol;
  std::ostringstream os;
  os.precision(4);
  os << "closed loop: over " << runs << " stances the largest slip in Box2D is " << worst << " m"
     << (where.empty() ? "" : " (" + where + ")") << (r.passed ? " ≤ " : " > ") << tol;
  r.detail = os.str();
  return r;
}

}  // namespace

void registerChecks() {
  problem::registerCheck("box2d_agrees",
                         {{}, {"replay", "joint", "translation", "frame", "force", "total_force", "impulse"}, box2dAgrees});
  problem::registerCheck("box2d_advances", {{"frame"}, {"ratio"}, box2dAdvances});
  problem::registerCheck("box2d_stance_slip", {{}, {"slip"}, box2dStanceSlip});
}

}  // namespace mcop::box2d
