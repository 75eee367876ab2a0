// Lesson checks and figure measures on the constrained dynamics of a solved trajectory (lesson 06:
// Gauss's principle, the KKT matrix, closed loops), each against a computation that does not use
// the library's Delassus route: an SVD null-space solution of Gauss's problem, the weight m g, the
// loop's frames placed by forward kinematics.
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "checks_internal.hpp"
#include "mcop/contact/friction.hpp"
#include "mcop/algorithms/centroidal.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/impulse.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"
#include "mcop/problem/kkt.hpp"

namespace mcop::problem {

namespace {

/// Gauss's principle without the library's KKT code: the minimiser of ½ (a − a₀)ᵀ M (a − a₀)
/// subject to J a = c, by an orthonormal basis N of ker J (SVD): a = a_p + N z, a_p = J⁺ c,
/// z = (Nᵀ M N)⁻¹ Nᵀ M (a₀ − a_p).
VectorX gaussMinimiser(const MatrixX& M, const MatrixX& J, const VectorX& c, const VectorX& a0) {
  Eigen::JacobiSVD<MatrixX> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(1e-9);
  const Eigen::Index nv = J.cols(), r = svd.rank();
  const VectorX ap = svd.solve(c);
  const MatrixX N = svd.matrixV().rightCols(nv - r);
  const MatrixX NtM = N.transpose() * M;
  const VectorX z = (NtM * N).ldlt().solve(NtM * (a0 - ap));
  return ap + N * z;
}

/// The KKT system of every constrained running knot of the solution (contact or impulse).
template <class F>
int forConstrainedKnots(const CheckContext& ctx, F&& f) {
  const auto& xs = ctx.result.xs;
  const auto& us = ctx.result.us;
  int n = 0;
  for (std::size_t k = 0; k < us.size(); ++k) {
    const KktSystem s = kktAt(ctx.built, k, xs[k], us[k]);
    if (s.nc == 0) continue;
    ++n;
    f(k, s);
  }
  return n;
}

/// v̇ (v⁺ at impulse knots) is the M-metric projection of the free acceleration (the pre-impact
/// velocity) onto the constraint J v̇ = −γ (J v⁺ = −e J v⁻). Measured: the largest difference
/// between the library's solution and the SVD minimiser, relative to max(1, |v̇|).
CheckResult checkGauss(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 1e-8);
  double worst = 0.0;
  std::size_t at = 0;
  int failed = 0;
  const int n = forConstrainedKnots(ctx, [&](std::size_t k, const KktSystem& s) {
    if (!s.ok) {
      ++failed;
      return;
    }
    const VectorX ref = gaussMinimiser(s.M, s.J, s.rhs.tail(s.nc), s.free);
    const VectorX got = s.unknown.head(s.nv);
    const double d = (got - ref).lpNorm<Eigen::Infinity>() / std::max(1.0, ref.lpNorm<Eigen::Infinity>());
    if (d > worst) worst = d, at = k;
  });
  if (n == 0) return make(c, false, NAN, "no knot with contacts or loops");
  if (failed) return make(c, false, NAN, std::to_string(failed) + " of " + std::to_string(n) +
                                            " constrained knots are rank-deficient beyond the damping");
  return make(c, worst <= tol, worst,
              "Gauss's principle at " + std::to_string(n) + " constrained knots: largest relative difference " +
                  fmt(worst) + " between the KKT solution and the null-space minimiser (knot " + std::to_string(at) +
                  "; tolerance " + fmt(tol) + ")");
}

/// The world-axes force of contact rows (planar, 3d, 6d: the force part turned to world axes).
Vector3 worldForce(const Model& model, Data& d, const RigidContact& c, const VectorX& forces, int row) {
  if (c.type == ContactType::Planar) return Vector3(forces[row], 0.0, forces[row + 1]);
  if (c.type == ContactType::Point3D) return forces.segment<3>(row);
  const SE3& oMf = updateFramePlacement(model, d, c.frame);
  return oMf.R * forces.segment<3>(row);
}


/// Standing still, the contacts carry the robot's weight: Σ f_z (world, loop closures excluded)
/// = m g at every contact knot. Measured: the largest |Σ f_z − m g| (N).
CheckResult checkWeight(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 0.5);
  const Model& model = *ctx.built.model;
  const double mg = model.totalMass() * model.gravity.head<3>().norm();
  Data d(model);
  double worst = 0.0;
  std::size_t at = 0;
  const int n = forConstrainedKnots(ctx, [&](std::size_t k, const KktSystem& s) {
    if (s.kind != "contact") return;
    const auto* contacts = contactsOf(*ctx.built.problem->runningModels()[k]);
    forwardKinematics(model, d, ctx.result.xs[k].head(model.nq));
    double fz = 0.0;
    for (std::size_t i = 0; i < contacts->size(); ++i) {
      const RigidContact& rc = (*contacts)[i];
      if (!rc.isLoop()) fz += worldForce(model, d, rc, s.forces, s.contacts[i].row).z();
    }
    if (std::abs(fz - mg) > worst) worst = std::abs(fz - mg), at = k;
  });
  if (n == 0) return make(c, false, NAN, "no knot with contacts");
  return make(c, worst <= tol, worst,
              "Σ f_z against the weight m g = " + fmt(mg) + " N at " + std::to_string(n) +
                  " contact knots: largest difference " + fmt(worst) + " N (knot " + std::to_string(at) +
                  "; tolerance " + fmt(tol) + ")");
}

/// The loop closures stay closed: the largest distance between the two frames of each loop over
/// the trajectory's states (m), by forward kinematics.
double loopGap(const CheckContext& ctx) {
  const Model& model = *ctx.built.model;
  Data d(model);
  double worst = 0.0;
  for (const auto& l : ctx.built.spec.robot.loops) {
    const int a = model.getFrameId(l.frameA), b = model.getFrameId(l.frameB);
    for (const auto& x : ctx.result.xs) {
      forwardKinematics(model, d, x.head(model.nq));
      Vector3 g = updateFramePlacement(model, d, a).p - updateFramePlacement(model, d, b).p;
      if (l.type == "planar") g.y() = 0.0;
      worst = std::max(worst, g.norm());
    }
  }
  return worst;
}

CheckResult checkLoop(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 1e-3);
  if (ctx.built.spec.robot.loops.empty()) return make(c, false, NAN, "the robot has no loop closure");
  const double g = loopGap(ctx);
  return make(c, g <= tol, g,
              "largest gap between the frames of " + std::to_string(ctx.built.spec.robot.loops.size()) +
                  " loop closure(s) over the trajectory: " + fmt(g) + " m (tolerance " + fmt(tol) + ")");
}

/// Contact is unilateral and frictional: at every contact knot (and impulse knot) of the solution,
/// each contact's force (impulse) in world axes has f_z ≥ 0 and |f_t| ≤ μ f_z (the true cone, not a
/// pyramid). Measured: the largest violation, max(−f_z, |f_t| − μ f_z), in N (N·s at impulse knots).
/// Loop closures are internal forces and are skipped. `mu` is the friction coefficient.
CheckResult checkUnilateral(const CheckContext& ctx, const LessonCheck& c) {
  const double mu = c.number("mu", 1.0);
  const double tol = c.number("tolerance", 1e-6);
  if (!(mu >= 0.0)) return make(c, false, NAN, "mu must be ≥ 0");
  const Model& model = *ctx.built.model;
  Data d(model);
  double worst = 0.0, minFz = HUGE_VAL;
  std::string where;
  const auto& running = ctx.built.problem->runningModels();
  const int n = forConstrainedKnots(ctx, [&](std::size_t k, const KktSystem& s) {
    const std::vector<RigidContact>* contacts = knotContactsOf(*running[k]);
    if (!contacts) return;
    forwardKinematics(model, d, ctx.result.xs[k].head(model.nq));
    for (std::size_t i = 0; i < contacts->size(); ++i) {
      const RigidContact& rc = (*contacts)[i];
      if (rc.isLoop()) continue;
      const Vector3 f = worldForce(model, d, rc, s.forces, s.contacts[i].row);
      const double ft = std::hypot(f.x(), f.y());
      const double v = std::max(-f.z(), ft - mu * f.z());
      minFz = std::min(minFz, f.z());
      if (v > worst) {
        worst = v;
        where = rc.frameName + " at knot " + std::to_string(k) + (s.kind == "impulse" ? " (impulse)" : "") +
                ": f = (" + fmt(f.x()) + ", " + fmt(f.y()) + ", " + fmt(f.z()) + ")";
      }
    }
  });
  if (n == 0) return make(c, false, NAN, "no knot with contacts");
  return make(c, worst <= tol, worst,
              "largest violation of f_z ≥ 0 and |f_t| ≤ " + fmt(mu) + " f_z over " + std::to_string(n) +
                  " contact knots: " + fmt(worst) + (where.empty() ? std::string() : " (" + where + ")") +
                  "; smallest f_z " + fmt(minFz) + " (tolerance " + fmt(tol) + ")");
}

/// A sole is a rectangle, not a point: at every knot where a 6d contact holds it (and at each
/// impulse), its wrench [f; τ] in the sole's frame must be one the floor can give through the
/// sole's area — f_z ≥ 0 and |f_t| ≤ μ f_z (the true cone); the centre of pressure inside the
/// rectangle, |τ_x| ≤ ly f_z and |τ_y| ≤ lx f_z; and the yaw torque within what the sole's friction
/// can resist, τ_min ≤ τ_z ≤ τ_max with (Caron, Pham and Nakamura 2015, four corners in their
/// friction pyramids) τ_max = μ(lx + ly) f_z − |ly f_x + μ τ_x| − |lx f_y + μ τ_y| and
/// τ_min = −μ(lx + ly) f_z + |ly f_x − μ τ_x| + |lx f_y − μ τ_y|. `half_lengths: [lx, ly]` (m),
/// `mu`. Measured: the largest excess over these bounds, in N or N·m (N·s, N·m·s at an impulse).
CheckResult checkSoleWrench(const CheckContext& ctx, const LessonCheck& c) {
  const double mu = c.number("mu", 1.0);
  const double tol = c.number("tolerance", 1e-6);
  const auto hl = c.args.find("half_lengths");
  if (hl == c.args.end() || !hl->second.isList || hl->second.list.size() != 2 || !(hl->second.list[0] > 0.0) ||
      !(hl->second.list[1] > 0.0))
    return make(c, false, NAN, "half_lengths must be [lx, ly], the sole's half lengths (m, > 0)");
  const double X = hl->second.list[0], Y = hl->second.list[1];
  if (!(mu > 0.0)) return make(c, false, NAN, "mu must be > 0");
  const WrenchCone cwc(mu, X, Y);
  double worst = 0.0;
  std::string where;
  int soles = 0;
  const auto& running = ctx.built.problem->runningModels();
  const int n = forConstrainedKnots(ctx, [&](std::size_t k, const KktSystem& s) {
    const std::vector<RigidContact>* contacts = knotContactsOf(*running[k]);
    if (!contacts) return;
    for (std::size_t i = 0; i < contacts->size(); ++i) {
      const RigidContact& rc = (*contacts)[i];
      if (rc.type != ContactType::Flat6D) continue;
      ++soles;
      const auto w = s.forces.segment<6>(s.contacts[i].row);
      const double fx = w[0], fy = w[1], fz = w[2], tx = w[3], ty = w[4], tz = w[5];
      // the yaw rows of the contact wrench cone (WrenchCone, tested against corner forces)
      const Vector6 wv = w;
      const double yaw = (cwc.A.bottomRows(8) * wv).maxCoeff();
      const std::pair<double, const char*> parts[] = {
          {-fz, "f_z < 0"},
          {std::hypot(fx, fy) - mu * fz, "friction |f_t| > μ f_z"},
          {std::abs(tx) - Y * fz, "centre of pressure outside the sole (y)"},
          {std::abs(ty) - X * fz, "centre of pressure outside the sole (x)"},
          {yaw, "yaw torque beyond the sole's friction"}};
      for (const auto& [v, what] : parts)
        if (v > worst) {
          worst = v;
          where = rc.frameName + " at knot " + std::to_string(k) + (s.kind == "impulse" ? " (impulse)" : "") + ": " +
                  what + ", wrench (" + fmt(fx) + ", " + fmt(fy) + ", " + fmt(fz) + "; " + fmt(tx) + ", " + fmt(ty) +
                  ", " + fmt(tz) + ")";
        }
    }
  });
  if (n == 0 || soles == 0) return make(c, false, NAN, "no knot with a 6d contact (a sole)");
  return make(c, worst <= tol, worst,
              std::to_string(soles) + " sole wrenches (μ " + fmt(mu) + ", sole ±" + fmt(X) + " × ±" + fmt(Y) +
                  " m): largest excess " + fmt(worst) + (where.empty() ? std::string(" (none)") : " (" + where + ")") +
                  " (tolerance " + fmt(tol) + ")");
}

/// A sole stands flat: at every knot where a 6d contact holds it (impulses included), the angle
/// between its normal (the frame's z axis) and the world's vertical is at most `angle` (rad,
/// default 0.02). A sole that lands tilted is held tilted by its contact, its heel or toe in the
/// floor. Measured: the largest tilt (rad).
CheckResult checkSoleFlat(const CheckContext& ctx, const LessonCheck& c) {
  const double limit = c.number("angle", 0.02);
  const Model& model = *ctx.built.model;
  Data d(model);
  double worst = 0.0;
  std::string where;
  int soles = 0;
  const auto& running = ctx.built.problem->runningModels();
  for (std::size_t k = 0; k < running.size() && k < ctx.result.xs.size(); ++k) {
    const std::vector<RigidContact>* contacts = knotContactsOf(*running[k]);
    if (!contacts) continue;
    bool kinematics = false;
    for (const auto& rc : *contacts) {
      if (rc.type != ContactType::Flat6D) continue;
      if (!kinematics) forwardKinematics(model, d, ctx.result.xs[k].head(model.nq)), kinematics = true;
      ++soles;
      const double tilt = std::acos(std::clamp(updateFramePlacement(model, d, rc.frame).R(2, 2), -1.0, 1.0));
      if (tilt > worst || where.empty()) {
        worst = std::max(worst, tilt);
        where = rc.frameName + " at knot " + std::to_string(k);
      }
    }
  }
  if (soles == 0) return make(c, false, NAN, "no knot with a 6d contact (a sole)");
  return make(c, worst <= limit, worst,
              std::to_string(soles) + " soles held: largest tilt from the horizontal " + fmt(worst) + " rad (" + where +
                  "; at most " + fmt(limit) + ")");
}

/// The wrench of the contacts of a constrained knot about the centre of mass G, world axes:
/// Σ [f_c; (p_c − G) × f_c + R τ_c] (τ_c: the moment of a 6d contact). Loop closures are internal.
Vector6 contactWrench(const Model& model, Data& d, const std::vector<RigidContact>& contacts,
                      const KktSystem& s, const Vector3& G) {
  Vector6 w = Vector6::Zero();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const RigidContact& rc = contacts[i];
    if (rc.isLoop()) continue;
    const int row = s.contacts[i].row;
    const Vector3 f = worldForce(model, d, rc, s.forces, row);
    const SE3& oMf = updateFramePlacement(model, d, rc.frame);
    w.head<3>() += f;
    w.tail<3>() += (oMf.p - G).cross(f);
    if (rc.type == ContactType::Flat6D) w.tail<3>() += oMf.R * s.forces.segment<3>(row + 3);
  }
  return w;
}

/// Newton and Euler for the whole robot, with h_G the centroidal momentum (algorithms/centroidal.hpp)
/// and W = Σ contact wrenches about G + [m g; 0], the forces from each knot's KKT system:
///  - between knots, from the solved states alone: (h_G(x_k+1) − h_G(x_k)) / dt = W_k, within the
///    integrator's O(dt) error (W is the force at the start of each interval, which moves fastest at
///    touch-down and lift-off). Measured: the largest error relative to m g (`tolerance`);
///  - at each knot, exactly: ∂h_G/∂q v + A_G v̇ = W_k with v̇ the knot's acceleration — the KKT
///    solution obeys Newton and Euler (`exact_tolerance`, relative to m g);
///  - across an impulse knot, exactly: Δh_G = Σ contact impulses about G (`impulse_tolerance`,
///    relative to max(|Δh_G|, m g · 1 s)).
/// A planar root holds the robot in the x–z plane: the plane pushes back out of it (f_y, τ_x, τ_z
/// whenever the legs sit off the plane), so there only f_x, f_z and τ_y balance. A fixed root is
/// refused: the ground holds it.
CheckResult checkMomentumBalance(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 0.05);
  const double itol = c.number("impulse_tolerance", 1e-6);
  const double etol = c.number("exact_tolerance", 1e-6);
  const Model& model = *ctx.built.model;
  const double m = model.totalMass();
  const Vector3 mg = m * model.gravity.head<3>();
  const double scale = std::max(mg.norm(), 1e-12);
  const JointType root = model.njoints > 1 ? model.joints[1].type : JointType::Revolute;
  if (root != JointType::FreeFlyer && root != JointType::Planar)
    return make(c, false, NAN, "the robot's root is fixed: the ground holds it, so its momentum does not balance");
  Vector6 mask = Vector6::Ones();
  if (root == JointType::Planar) mask << 1, 0, 1, 0, 1, 0;  // f_x, f_z, τ_y
  const auto& xs = ctx.result.xs;
  const auto& us = ctx.result.us;
  const auto& running = ctx.built.problem->runningModels();
  // h_G and G of every state
  Data d(model);
  CentroidalTerms t(model);
  std::vector<Vector6> h(xs.size());
  std::vector<Vector3> G(xs.size());
  for (std::size_t k = 0; k < xs.size(); ++k) {
    h[k] = computeCentroidalMomentum(model, d, t, xs[k].head(model.nq), xs[k].tail(model.nv));
    G[k] = t.com;
  }
  double worst = 0.0, worstImpulse = 0.0, worstExact = 0.0;
  std::string where, whereImpulse, whereExact;
  int knots = 0, impulses = 0;
  for (std::size_t k = 0; k < us.size(); ++k) {
    const Vector6 dh = h[k + 1] - h[k];
    const KktSystem s = kktAt(ctx.built, k, xs[k], us[k]);
    const auto* im = dynamic_cast<const ocp::ActionModelImpulse*>(running[k].get());
    const std::vector<RigidContact>* contacts = im ? &im->contacts() : contactsOf(*running[k]);
    Vector6 w = Vector6::Zero();
    if (contacts && s.nc > 0) {
      forwardKinematics(model, d, xs[k].head(model.nq));
      w = contactWrench(model, d, *contacts, s, G[k]);
    }
    if (im) {
      ++impulses;
      const double e = (dh - w).cwiseProduct(mask).norm() / std::max(dh.cwiseProduct(mask).norm(), scale);
      if (e > worstImpulse) worstImpulse = e, whereImpulse = "knot " + std::to_string(k);
      continue;
    }
    const double dt = running[k]->dt();
    if (!(dt > 0.0)) continue;
    ++knots;
    w.head<3>() += mg;
    const double e = (dh / dt - w).cwiseProduct(mask).norm() / scale;
    if (e > worst) worst = e, where = "knot " + std::to_string(k);
    const VectorX v = xs[k].tail(model.nv);
    computeCentroidalMomentumDerivatives(model, d, t, xs[k].head(model.nq), v);
    const Vector6 rate = t.dhg_dq * v + t.Ag * s.unknown.head(model.nv);
    const double ex = (rate - w).cwiseProduct(mask).norm() / scale;
    if (ex > worstExact) worstExact = ex, whereExact = "knot " + std::to_string(k);
  }
  if (knots == 0) return make(c, false, NAN, "no running knot with a time step");
  const bool pass = worst <= tol && worstImpulse <= itol && worstExact <= etol;
  std::string detail = "ḣ_G = Σ contact wrenches + m g over " + std::to_string(knots) +
                       " intervals: largest error " + fmt(worst) + " of m g" +
                       (where.empty() ? std::string() : " (" + where + ")") + " (tolerance " + fmt(tol) +
                       "); at the knots, A_G v̇ + ∂h_G/∂q v = W to " + fmt(worstExact) + " of m g" +
                       (whereExact.empty() ? std::string() : " (" + whereExact + ")") + " (tolerance " +
                       fmt(etol) + ")";
  if (impulses > 0)
    detail += "; Δh_G = Σ impulses at " + std::to_string(impulses) + " impulse knots: largest relative error " +
              fmt(worstImpulse) + (whereImpulse.empty() ? std::string() : " (" + whereImpulse + ")") +
              " (tolerance " + fmt(itol) + ")";
  return make(c, pass, worst, detail);
}

using Args = std::map<std::string, CheckArg>;
double arg(const Args& a, const std::string& name, double fallback) {
  const auto it = a.find(name);
  return it != a.end() && it->second.isNumber ? it->second.number : fallback;
}
std::string argText(const Args& a, const std::string& name) {
  const auto it = a.find(name);
  return it != a.end() ? it->second.text : std::string();
}

/// The KKT system of the figure's knot (−1: the last running knot).
KktSystem kktOf(const CheckContext& ctx, const Args& a) {
  const auto T = static_cast<double>(ctx.result.us.size());
  double k = arg(a, "knot", 0);
  if (k < 0) k += T;
  if (k < 0 || k >= T) throw Error("knot " + std::to_string(static_cast<long long>(arg(a, "knot", 0))) +
                                   " is not a running knot (" + std::to_string(ctx.result.us.size()) + ")");
  const auto i = static_cast<std::size_t>(k);
  return kktAt(ctx.built, i, ctx.result.xs[i], ctx.result.us[i]);
}

}  // namespace

/// The contacts of a running knot (null unless it integrates contact dynamics).
const std::vector<RigidContact>* contactsOf(const ocp::ActionModel& m) {
  const ocp::DiffActionModel* dm = nullptr;
  if (auto* e = dynamic_cast<const ocp::IntegratedActionEuler*>(&m)) dm = &e->differential();
  if (auto* r = dynamic_cast<const ocp::IntegratedActionRK4*>(&m)) dm = &r->differential();
  if (auto* cm = dynamic_cast<const ocp::DiffActionContactFwd*>(dm)) return &cm->contacts();
  return nullptr;
}

const std::vector<RigidContact>* knotContactsOf(const ocp::ActionModel& m) {
  if (auto* im = dynamic_cast<const ocp::ActionModelImpulse*>(&m)) return &im->contacts();
  return contactsOf(m);
}

void addContactChecks(std::map<std::string, CheckKind>& r) {
  r["gauss_principle"] = {{}, {"tolerance"}, checkGauss};
  r["contacts_carry_weight"] = {{}, {"tolerance"}, checkWeight};
  r["loop_closed"] = {{}, {"tolerance"}, checkLoop};
  r["forces_unilateral"] = {{}, {"mu", "tolerance"}, checkUnilateral};
  r["sole_wrench_inside"] = {{"half_lengths"}, {"mu", "tolerance"}, checkSoleWrench};
  r["sole_flat"] = {{}, {"angle"}, checkSoleFlat};
  r["momentum_balance"] = {{}, {"tolerance", "exact_tolerance", "impulse_tolerance"}, checkMomentumBalance};
}

void addContactMeasures(std::map<std::string, FigureMeasure>& m) {
  // The largest yaw torque |τ_z| a sole (6d contact, its own frame) takes from the floor over the
  // contact knots (N·m; impulse knots not counted): how much of a walk's yaw the feet resist.
  m["sole_yaw_peak"] = {{}, {}, [](const CheckContext& c, const Args&) {
                          const auto& running = c.built.problem->runningModels();
                          double peak = 0.0;
                          int soles = 0;
                          forConstrainedKnots(c, [&](std::size_t k, const KktSystem& s) {
                            const std::vector<RigidContact>* contacts = contactsOf(*running[k]);
                            if (!contacts || s.kind == "impulse") return;
                            for (std::size_t i = 0; i < contacts->size(); ++i)
                              if ((*contacts)[i].type == ContactType::Flat6D) {
                                ++soles;
                                peak = std::max(peak, std::abs(s.forces[s.contacts[i].row + 5]));
                              }
                          });
                          if (soles == 0) throw Error("no knot with a 6d contact (a sole)");
                          return peak;
                        }};
  // m g of the whole robot (N).
  m["weight"] = {{}, {}, [](const CheckContext& c, const Args&) {
                   return c.built.model->totalMass() * c.built.model->gravity.head<3>().norm();
                 }};
  // The KKT system of a knot: rows nc, rank of J, smallest Delassus eigenvalue, ‖K·x − b‖∞.
  m["kkt_rows"] = {{"knot"}, {}, [](const CheckContext& c, const Args& a) { return double(kktOf(c, a).nc); }};
  m["kkt_rank"] = {{"knot"}, {}, [](const CheckContext& c, const Args& a) { return double(kktOf(c, a).rank); }};
  m["delassus_min_eig"] = {{"knot"}, {}, [](const CheckContext& c, const Args& a) {
                             const KktSystem s = kktOf(c, a);
                             if (s.nc == 0) throw Error("knot has no contact");
                             return s.eigS[0];
                           }};
  m["kkt_residual"] = {{"knot"}, {}, [](const CheckContext& c, const Args& a) { return kktOf(c, a).residual; }};
  // A contact's force at a knot (world axes, N; N·s at an impulse knot): frame, axis x | y | z;
  // a loop closure is named by its first frame.
  m["contact_force"] = {{"knot", "frame", "axis"}, {}, [](const CheckContext& c, const Args& a) {
                          const KktSystem s = kktOf(c, a);
                          const std::string axis = argText(a, "axis");
                          const int ax = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
                          if (ax < 0) throw Error("axis must be x, y or z, got '" + axis + "'");
                          const Model& model = *c.built.model;
                          const std::string frame = argText(a, "frame");
                          Data d(model);
                          const auto k = static_cast<std::size_t>(s.knot);
                          forwardKinematics(model, d, c.result.xs[k].head(model.nq));
                          const auto& running = c.built.problem->runningModels();
                          const std::vector<RigidContact>* contacts = knotContactsOf(*running[k]);
                          if (contacts)
                            for (std::size_t i = 0; i < contacts->size(); ++i)
                              if ((*contacts)[i].frameName == frame)
                                return worldForce(model, d, (*contacts)[i], s.forces, s.contacts[i].row)[ax];
                          throw Error("frame '" + frame + "' is not in contact at knot " + std::to_string(k));
                        }};
  m["loop_gap"] = {{}, {}, [](const CheckContext& c, const Args&) { return loopGap(c); }};
  // A frame's world position or linear velocity (world axes) at state `knot` (−1: the last).
  const auto frameAt = [](const CheckContext& c, const Args& a, bool velocity) {
    const Model& model = *c.built.model;
    const std::string frame = argText(a, "frame");
    if (!model.existFrame(frame)) throw Error("no frame '" + frame + "'");
    const std::string axis = argText(a, "axis");
    const int ax = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
    if (ax < 0) throw Error("axis must be x, y or z, got '" + axis + "'");
    const auto N = static_cast<double>(c.result.xs.size());
    double k = arg(a, "knot", 0);
    if (k < 0) k += N;
    if (k < 0 || k >= N) throw Error("knot " + std::to_string(static_cast<long long>(arg(a, "knot", 0))) + " does not exist");
    const VectorX& x = c.result.xs[static_cast<std::size_t>(k)];
    Data d(model);
    forwardKinematics(model, d, x.head(model.nq), x.segment(model.nq, model.nv));
    const int f = model.getFrameId(frame);
    const SE3& oMf = updateFramePlacement(model, d, f);
    if (!velocity) return oMf.p[ax];
    return frameVelocity(model, d, f, ReferenceFrame::LOCAL_WORLD_ALIGNED)[ax];
  };
  m["frame_position"] = {{"knot", "frame", "axis"}, {}, [frameAt](const CheckContext& c, const Args& a) { return frameAt(c, a, false); }};
  m["frame_velocity"] = {{"knot", "frame", "axis"}, {}, [frameAt](const CheckContext& c, const Args& a) { return frameAt(c, a, true); }};
}

}  // namespace mcop::problem
