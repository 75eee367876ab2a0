// Checks and figure measures of floating-base motion (lesson 10): the centre of mass over the
// support polygon, and how far a frame turned about the vertical.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "checks_internal.hpp"
#include "mcop/algorithms/centroidal.hpp"
#include "mcop/algorithms/com.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/ocp/shooting_problem.hpp"

namespace mcop::problem {

namespace {

using Args = std::map<std::string, CheckArg>;

double cross2(const Vector2& o, const Vector2& a, const Vector2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Convex hull of points in the plane, counter-clockwise (Andrew's monotone chain).
std::vector<Vector2> hull(std::vector<Vector2> p) {
  std::sort(p.begin(), p.end(), [](const Vector2& a, const Vector2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Vector2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0.0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/// Signed distance of c inside the convex polygon h (counter-clockwise): the smallest distance to
/// its edges, negative outside. −∞ for fewer than three vertices (no area to stand on).
double insideMargin(const std::vector<Vector2>& h, const Vector2& c) {
  if (h.size() < 3) return -HUGE_VAL;
  double m = HUGE_VAL;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vector2& a = h[i];
    const Vector2& b = h[(i + 1) % h.size()];
    const Vector2 e = b - a;
    m = std::min(m, (e.x() * (c.y() - a.y()) - e.y() * (c.x() - a.x())) / e.norm());
  }
  return m;
}

/// The smallest margin of the CoM's ground projection inside the support polygon (the convex hull
/// of the contact points' ground projections), over the running knots with point or planar
/// contacts (frames: restrict the polygon to these contacts); the knot where it is smallest.
std::pair<double, std::size_t> supportMargin(const CheckContext& ctx, const std::vector<std::string>& only,
                                             int* knots, long only_knot = -1000000) {
  const Model& model = *ctx.built.model;
  Data d(model);
  const auto& running = ctx.built.problem->runningModels();
  double worst = HUGE_VAL;
  std::size_t at = 0;
  int n = 0;
  const long T = static_cast<long>(running.size());
  if (only_knot != -1000000 && only_knot < 0) only_knot += T;
  if (only_knot != -1000000 && (only_knot < 0 || only_knot >= T))
    throw Error("knot " + std::to_string(only_knot) + " is not a running knot (" + std::to_string(T) + ")");
  for (std::size_t k = 0; k < running.size(); ++k) {
    if (only_knot != -1000000 && static_cast<long>(k) != only_knot) continue;
    const auto* contacts = contactsOf(*running[k]);
    if (!contacts || contacts->empty()) continue;
    forwardKinematics(model, d, ctx.result.xs[k].head(model.nq));
    std::vector<Vector2> pts;
    for (const RigidContact& rc : *contacts) {
      if (rc.isLoop()) continue;
      if (!only.empty() && std::find(only.begin(), only.end(), rc.frameName) == only.end()) continue;
      const Vector3 p = updateFramePlacement(model, d, rc.frame).p;
      pts.emplace_back(p.x(), p.y());
    }
    if (pts.empty()) continue;
    ++n;
    const Vector3 c = centerOfMass(model, d, ctx.result.xs[k].head(model.nq));
    const double m = insideMargin(hull(pts), Vector2(c.x(), c.y()));
    if (m < worst) worst = m, at = k;
  }
  if (knots) *knots = n;
  return {worst, at};
}

/// `frames: "A B C"` (names separated by spaces or commas); empty: every contact.
std::vector<std::string> framesArg(const Args& args) {
  std::vector<std::string> out;
  const auto it = args.find("frames");
  if (it == args.end()) return out;
  std::string cur;
  for (const char ch : it->second.text + " ") {
    if (ch == ' ' || ch == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(ch);
    }
  }
  return out;
}

/// The CoM stands over its support: at every knot with contacts (or only running knot `knot`, −1 the
/// last), its ground projection lies inside the convex hull of the contact points by at least
/// `margin` (m, default 0). Measured: the smallest margin (negative: outside). `frames` restricts
/// the polygon to those contacts (the triangle a foot could leave).
CheckResult checkComInSupport(const CheckContext& ctx, const LessonCheck& c) {
  const double margin = c.number("margin", 0.0);
  if (ctx.built.model->nq > 0 && ctx.built.model->njoints > 1 &&
      ctx.built.model->joints[1].type == JointType::Planar)
    return make(c, false, NAN, "a planar model has no support polygon (its ground is a line)");
  int n = 0;
  const auto kt = c.args.find("knot");
  const long knot = kt != c.args.end() && kt->second.isNumber ? static_cast<long>(kt->second.number) : -1000000;
  double m = 0.0;
  std::size_t at = 0;
  try {
    std::tie(m, at) = supportMargin(ctx, framesArg(c.args), &n, knot);
  } catch (const Error& e) {
    return make(c, false, NAN, e.what());
  }
  if (n == 0) return make(c, false, NAN, "no knot with point contacts");
  return make(c, m >= margin, m,
              "the centre of mass over the support polygon at " + std::to_string(n) +
                  " contact knots: smallest margin " + fmt(m) + " m (knot " + std::to_string(at) +
                  "; at least " + fmt(margin) + ")");
}

/// The contact frames (no loops) of running knot k: its contact dynamics' or its impulse's.
std::vector<int> stanceFrames(const ocp::ActionModel& m) {
  const std::vector<RigidContact>* contacts = knotContactsOf(m);
  std::vector<int> out;
  if (contacts)
    for (const auto& rc : *contacts)
      if (!rc.isLoop()) out.push_back(rc.frame);
  return out;
}

/// A stance foot does not slip: each contact frame, over every run of consecutive knots in which
/// it is in contact (impulse knots included), stays where the run began. Measured: the largest
/// horizontal drift (m; x and y, x alone for a planar contact's plane) of any frame from its
/// position at the start of its run, over the run's states (the state after its last knot too).
CheckResult checkStanceSlip(const CheckContext& ctx, const LessonCheck& c) {
  const double slip = c.number("slip", 0.005);
  const Model& model = *ctx.built.model;
  const auto& running = ctx.built.problem->runningModels();
  const auto& xs = ctx.result.xs;
  Data d(model);
  std::map<int, Vector3> start;  // frames in stance now → where their run began
  double worst = 0.0;
  std::string where = "no stance foot moved";
  int runs = 0;
  for (std::size_t k = 0; k < running.size() && k < xs.size(); ++k) {
    forwardKinematics(model, d, xs[k].head(model.nq));
    const std::vector<int> now = stanceFrames(*running[k]);
    // A frame whose run ended at knot k−1 was last held from state k−1 to state k: compared at k.
    for (auto it = start.begin(); it != start.end();) {
      const Vector3 e = updateFramePlacement(model, d, it->first).p - it->second;
      const double h = std::hypot(e.x(), e.y());
      if (h > worst) {
        worst = h;
        where = model.frames[static_cast<std::size_t>(it->first)].name + " at state " + std::to_string(k) +
                " (" + fmt(e.x()) + ", " + fmt(e.y()) + ") m from where its stance began";
      }
      if (std::find(now.begin(), now.end(), it->first) == now.end()) it = start.erase(it);
      else ++it;
    }
    for (int f : now)
      if (!start.count(f)) {
        start[f] = updateFramePlacement(model, d, f).p;
        ++runs;
      }
  }
  if (!start.empty() && xs.size() > running.size()) {  // runs that last to the end: the final state
    forwardKinematics(model, d, xs.back().head(model.nq));
    for (const auto& [f, p0] : start) {
      const Vector3 e = updateFramePlacement(model, d, f).p - p0;
      const double h = std::hypot(e.x(), e.y());
      if (h > worst) {
        worst = h;
        where = model.frames[static_cast<std::size_t>(f)].name + " at the final state (" + fmt(e.x()) + ", " +
                fmt(e.y()) + ") m from where its stance began";
      }
    }
  }
  if (runs == 0) return make(c, false, NAN, "no knot with contacts: no stance to slip");
  return make(c, worst <= slip, worst,
              std::to_string(runs) + " stances: largest horizontal drift " + fmt(worst) + " m, " + where +
                  " (at most " + fmt(slip) + " m)");
}

/// The body advances as far as the feet: frame's x displacement from the first state to the last,
/// divided by the mean x displacement of every contact frame of the problem (where the planned
/// footholds put them), at least `ratio`. Measured: that ratio.
CheckResult checkBaseAdvances(const CheckContext& ctx, const LessonCheck& c) {
  const double ratio = c.number("ratio", 0.9);
  const Model& model = *ctx.built.model;
  const auto fa = c.args.find("frame");
  const std::string frame = fa != c.args.end() ? fa->second.text : std::string();
  if (!model.existFrame(frame)) return make(c, false, NAN, "no frame '" + frame + "'");
  const int f = model.getFrameId(frame);
  std::vector<int> feet;
  for (const auto& m : ctx.built.problem->runningModels())
    for (int k : stanceFrames(*m))
      if (std::find(feet.begin(), feet.end(), k) == feet.end()) feet.push_back(k);
  if (feet.empty()) return make(c, false, NAN, "no contact frames: no footholds to compare with");
  const auto& xs = ctx.result.xs;
  Data d(model);
  const auto xOf = [&](const VectorX& x, std::vector<double>& out) {
    forwardKinematics(model, d, x.head(model.nq));
    out.clear();
    out.push_back(updateFramePlacement(model, d, f).p.x());
    for (int k : feet) out.push_back(updateFramePlacement(model, d, k).p.x());
  };
  std::vector<double> a, b;
  xOf(xs.front(), a);
  xOf(xs.back(), b);
  double feetShift = 0.0;
  for (std::size_t i = 1; i < a.size(); ++i) feetShift += (b[i] - a[i]) / static_cast<double>(feet.size());
  const double base = b[0] - a[0];
  if (!(std::abs(feetShift) >= 1e-3))
    return make(c, false, NAN, "the feet did not advance (mean " + fmt(feetShift) + " m, under 1 mm): no distance was planned");
  const double r = base / feetShift;
  return make(c, r >= ratio, r,
              frame + " advanced " + fmt(base) + " m, the " + std::to_string(feet.size()) +
                  " feet " + fmt(feetShift) + " m on average: ratio " + fmt(r) + " (at least " + fmt(ratio) + ")");
}

/// The component of h_G = [m ċ; L_G] (world axes) a check or measure names: px py pz (N·s, the
/// linear momentum) or lx ly lz (N·m·s, the angular momentum about the centre of mass).
int momentumComponent(const std::map<std::string, CheckArg>& a) {
  const auto it = a.find("component");
  const std::string c = it != a.end() ? it->second.text : std::string("lz");
  static const char* names[] = {"px", "py", "pz", "lx", "ly", "lz"};
  for (int i = 0; i < 6; ++i)
    if (c == names[i]) return i;
  throw Error("component must be px, py, pz (linear momentum) or lx, ly, lz (angular momentum about the CoM), got '" + c + "'");
}

/// The largest |h_G[component]| over the solved states, and the state where it is.
std::pair<double, std::size_t> momentumPeak(const CheckContext& ctx, int component) {
  const Model& model = *ctx.built.model;
  Data d(model);
  CentroidalTerms t(model);
  double peak = 0.0;
  std::size_t at = 0;
  for (std::size_t k = 0; k < ctx.result.xs.size(); ++k) {
    const VectorX& x = ctx.result.xs[k];
    const Vector6 h = computeCentroidalMomentum(model, d, t, x.head(model.nq), x.tail(model.nv));
    if (std::abs(h[component]) > peak) peak = std::abs(h[component]), at = k;
  }
  return {peak, at};
}

/// The robot's momentum stays small: the largest |h_G[component]| over the trajectory is at most
/// `value` (default component lz: the angular momentum about the vertical through the CoM, the one
/// a walk's swinging legs generate and its arms can cancel).
CheckResult checkMomentumPeak(const CheckContext& ctx, const LessonCheck& c) {
  int comp = 0;
  try {
    comp = momentumComponent(c.args);
  } catch (const Error& e) {
    return make(c, false, NAN, e.what());
  }
  const double value = c.number("value", 0.0);
  const auto [peak, at] = momentumPeak(ctx, comp);
  static const char* names[] = {"p_x", "p_y", "p_z", "L_x", "L_y", "L_z"};
  return make(c, peak <= value, peak,
              std::string("largest |") + names[comp] + "| of the centroidal momentum " + fmt(peak) +
                  (comp < 3 ? " N·s" : " N·m·s") + " (state " + std::to_string(at) + "; at most " + fmt(value) + ")");
}

/// Every joint stays inside its URDF position limits and every control inside its effort limit,
/// within `tolerance` (rad or m; N·m or N). Measured: the largest excess over a limit (0 inside).
CheckResult checkWithinLimits(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 1e-6);
  const Model& model = *ctx.built.model;
  double worst = 0.0;
  std::string where = "every joint and control inside its limits";
  for (std::size_t k = 0; k < ctx.result.xs.size(); ++k)
    for (int j = 1; j < model.njoints; ++j) {
      const JointModel& jm = model.joints[static_cast<std::size_t>(j)];
      if (jm.type != JointType::Revolute && jm.type != JointType::Prismatic) continue;
      const double q = ctx.result.xs[k][jm.idx_q];
      const double e = std::max(model.lowerPositionLimit[jm.idx_q] - q, q - model.upperPositionLimit[jm.idx_q]);
      if (e > worst) worst = e, where = model.names[static_cast<std::size_t>(j)] + " at state " + std::to_string(k) + ": q = " + fmt(q);
    }
  const auto& dofs = ctx.built.actuation.dofs();
  for (std::size_t k = 0; k < ctx.result.us.size(); ++k)
    for (std::size_t i = 0; i < dofs.size() && static_cast<Eigen::Index>(i) < ctx.result.us[k].size(); ++i) {
      const double u = ctx.result.us[k][static_cast<Eigen::Index>(i)];
      const double e = std::abs(u) - model.effortLimit[dofs[i]];
      if (e > worst) worst = e, where = "control " + std::to_string(i) + " at knot " + std::to_string(k) + ": u = " + fmt(u);
    }
  return make(c, worst <= tol, worst,
              "largest excess over a position or effort limit " + fmt(worst) + " (" + where + "; tolerance " + fmt(tol) + ")");
}

}  // namespace

void addFloatingChecks(std::map<std::string, CheckKind>& r) {
  r["momentum_peak_below"] = {{"value"}, {"component"}, checkMomentumPeak};
  r["within_limits"] = {{}, {"tolerance"}, checkWithinLimits};
  r["com_in_support"] = {{}, {"margin", "frames", "knot"}, checkComInSupport};
  r["stance_slip"] = {{}, {"slip"}, checkStanceSlip};
  r["base_advances"] = {{"frame"}, {"ratio"}, checkBaseAdvances};
}

void addFloatingMeasures(std::map<std::string, FigureMeasure>& m) {
  // The centre of mass (world, m) at state `knot` (−1: the last), axis x | y | z.
  m["com_position"] = {{"knot", "axis"}, {}, [](const CheckContext& c, const Args& a) {
                         const Model& model = *c.built.model;
                         const auto it = a.find("axis");
                         const std::string axis = it != a.end() ? it->second.text : std::string();
                         const int ax = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
                         if (ax < 0) throw Error("axis must be x, y or z, got '" + axis + "'");
                         const auto N = static_cast<double>(c.result.xs.size());
                         const auto kt = a.find("knot");
                         double k = kt != a.end() && kt->second.isNumber ? kt->second.number : 0.0;
                         if (k < 0) k += N;
                         if (k < 0 || k >= N) throw Error("knot does not exist");
                         Data d(model);
                         return centerOfMass(model, d, c.result.xs[static_cast<std::size_t>(k)].head(model.nq))[ax];
                       }};
  // How far a frame turned about the world's z axis over the trajectory (rad, unwrapped: the sum of
  // the yaw increments between knots, so +170° and −190° differ).
  m["frame_yaw_turn"] = {{"frame"}, {}, [](const CheckContext& c, const Args& a) {
                           const Model& model = *c.built.model;
                           const auto it = a.find("frame");
                           const std::string frame = it != a.end() ? it->second.text : std::string();
                           if (!model.existFrame(frame)) throw Error("no frame '" + frame + "'");
                           const int f = model.getFrameId(frame);
                           Data d(model);
                           double turn = 0.0, prev = 0.0;
                           for (std::size_t k = 0; k < c.result.xs.size(); ++k) {
                             forwardKinematics(model, d, c.result.xs[k].head(model.nq));
                             const Matrix3& R = updateFramePlacement(model, d, f).R;
                             const double yaw = std::atan2(R(1, 0), R(0, 0));
                             if (k > 0) turn += std::remainder(yaw - prev, 2.0 * M_PI);
                             prev = yaw;
                           }
                           return turn;
                         }};
  // How far a joint moved: max − min of its coordinate over the states (rad or m).
  m["joint_range"] = {{"joint"}, {}, [](const CheckContext& c, const Args& a) {
                        const Model& model = *c.built.model;
                        const auto it = a.find("joint");
                        const std::string name = it != a.end() ? it->second.text : std::string();
                        if (!model.existJoint(name)) throw Error("no joint '" + name + "'");
                        const int q = model.joints[static_cast<std::size_t>(model.getJointId(name))].idx_q;
                        double lo = HUGE_VAL, hi = -HUGE_VAL;
                        for (const auto& x : c.result.xs) lo = std::min(lo, x[q]), hi = std::max(hi, x[q]);
                        return hi - lo;
                      }};
  // The smallest margin of the CoM inside the support polygon (m; com_in_support's measure).
  m["support_margin"] = {{}, {"frames", "knot"}, [](const CheckContext& c, const Args& a) {
                           int n = 0;
                           const auto kt = a.find("knot");
                           const long knot = kt != a.end() && kt->second.isNumber
                                                 ? static_cast<long>(kt->second.number)
                                                 : -1000000;
                           const double v = supportMargin(c, framesArg(a), &n, knot).first;
                           if (n == 0) throw Error("no knot with point contacts");
                           return v;
                         }};
}

}  // namespace mcop::problem
