// Replays of a solved trajectory in the Box2D mirror (replay.hpp).
#include "mcop/box2d/replay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mcop/algorithms/kinematics.hpp"
#include "mcop/multibody/configuration.hpp"
#include "mcop/multibody/data.hpp"

namespace mcop::box2d {

const char* replayModeName(ReplayMode m) {
  return m == ReplayMode::OpenLoop ? "open_loop" : "closed_loop";
}

namespace {

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

struct Coordinate {
  std::string name;
  bool angular = false;
  int index = 0;  ///< idx_q of the joint
  enum Kind { Plain, Wrapped, RootX, RootZ, RootPitch } kind = Plain;
};

std::vector<Coordinate> coordinatesOf(const Model& m) {
  std::vector<Coordinate> out;
  for (int i = 1; i < m.njoints; ++i) {
    const auto& j = m.joints[static_cast<std::size_t>(i)];
    const std::string& n = m.names[static_cast<std::size_t>(i)];
    switch (j.type) {
      case JointType::Planar:
        out.push_back({"root_x", false, j.idx_q, Coordinate::RootX});
        out.push_back({"root_z", false, j.idx_q, Coordinate::RootZ});
        out.push_back({"root_pitch", true, j.idx_q, Coordinate::RootPitch});
        break;
      case JointType::Revolute: out.push_back({n, true, j.idx_q, Coordinate::Plain}); break;
      case JointType::RevoluteUnbounded: out.push_back({n, true, j.idx_q, Coordinate::Wrapped}); break;
      case JointType::Prismatic: out.push_back({n, false, j.idx_q, Coordinate::Plain}); break;
      case JointType::FreeFlyer: break;
    }
  }
  return out;
}

double coordinateError(const Coordinate& c, const VectorX& qa, const VectorX& qb) {
  const int i = c.index;
  switch (c.kind) {
    case Coordinate::Plain: return qa[i] - qb[i];
    case Coordinate::Wrapped: return wrap(std::atan2(qa[i + 1], qa[i]) - std::atan2(qb[i + 1], qb[i]));
    case Coordinate::RootX: return qa[i] - qb[i];
    case Coordinate::RootZ: return qa[i + 1] - qb[i + 1];
    case Coordinate::RootPitch:
      return wrap(std::atan2(qa[i + 3], qa[i + 2]) - std::atan2(qb[i + 3], qb[i + 2]));
  }
  return 0.0;
}

}  // namespace

ReplayResult replay(Mirror& mirror, const Trajectory& traj, ReplayMode mode,
                    const std::vector<std::string>& frames) {
  const Model& m = mirror.model();
  const int nq = m.nq, nv = m.nv, nu = mirror.nu();
  const std::size_t T = traj.us.size();
  if (traj.xs.size() != T + 1) throw Error("Box2D replay: needs T + 1 states for T controls");
  if (traj.dts.size() != T) throw Error("Box2D replay: needs one duration per running knot");
  if (mode == ReplayMode::ClosedLoop && traj.K.size() != T)
    throw Error("Box2D replay: closed loop needs one gain matrix per running knot");
  for (std::size_t k = 0; k <= T; ++k)
    if (traj.xs[k].size() != nq + nv) throw Error("Box2D replay: state " + std::to_string(k) + " has the wrong size");
  const std::size_t nc = mirror.options().contacts.size();
  const bool bounded = traj.lower.size() == nu && traj.upper.size() == nu;

  ReplayResult r;
  r.mode = mode;
  r.dt = mirror.dt();
  r.xs.reserve(T + 1);
  r.us.assign(T, VectorX());
  r.forces.assign(T, std::vector<Vector3>(nc, Vector3::Constant(NAN)));
  r.touching.assign(T, std::vector<char>(nc, 0));
  r.t.assign(T + 1, 0.0);

  std::vector<int> frameIds;
  for (const auto& f : frames) frameIds.push_back(m.getFrameId(f));
  r.frames = frames;
  r.framePositions.assign(frames.size(), {});
  auto recordFrames = [&](bool ok) {
    for (std::size_t f = 0; f < frameIds.size(); ++f) {
      const Frame& fr = m.frames[static_cast<std::size_t>(frameIds[f])];
      r.framePositions[f].push_back(ok ? mirror.bodyPoint(fr.parentJoint, fr.placement.p)
                                       : Vector3::Constant(NAN));
    }
  };

  mirror.reset(traj.xs[0]);
  r.xs.push_back(mirror.state());
  recordFrames(true);
  std::vector<bool> wasActive(nc, false);
  VectorX u(nu), dx(2 * nv), qref(nq), vref(nv);
  double time = 0.0;
  for (std::size_t k = 0; k < T; ++k) {
    const double D = traj.dts[k];
    const int n = D > 0.0 ? std::max(1, static_cast<int>(std::lround(D / mirror.dt()))) : 0;
    const double h = n > 0 ? D / n : 0.0;
    const bool hasControl = traj.us[k].size() == nu && n > 0;
    std::vector<Vector3> impulseSum(nc, Vector3::Zero());
    for (int s = 0; s < n && r.finite; ++s) {
      if (!hasControl) {
        u.setZero();
      } else if (mode == ReplayMode::OpenLoop) {
        u = traj.us[k];
      } else {
        // x_ref(t) between the knots; dx = x ⊖ x_ref (tangent at x_ref)
        const double a = static_cast<double>(s) / n;
        qref = interpolate(m, traj.xs[k].head(nq), traj.xs[k + 1].head(nq), a);
        vref = (1.0 - a) * traj.xs[k].tail(nv) + a * traj.xs[k + 1].tail(nv);
        const VectorX x = mirror.state();
        difference(m, qref, x.head(nq), dx.head(nv));
        dx.tail(nv) = x.tail(nv) - vref;
        u = traj.us[k] + traj.K[k] * dx;
      }
      if (bounded) u = u.cwiseMax(traj.lower).cwiseMin(traj.upper);
      if (s == 0) r.us[k] = u;
      mirror.stepControl(u, h);
      const auto imp = mirror.lastImpulses();
      const auto act = mirror.lastActive();
      for (std::size_t c = 0; c < nc; ++c) {
        impulseSum[c] += imp[c];
        if (act[c]) r.touching[k][c] = 1;
        // a first touch after the first step (contacts that touch from the start are resting)
        if (act[c] && !wasActive[c] && mirror.steps() > 1) r.impacts.push_back({time + s * h, c, imp[c]});
        wasActive[c] = act[c];
      }
      if (!mirror.state().allFinite()) r.finite = false;
    }
    if (hasControl && r.us[k].size() == 0) r.us[k] = u;
    if (traj.us[k].size() == 0) r.us[k] = VectorX();
    for (std::size_t c = 0; c < nc; ++c)
      if (n > 0 && r.touching[k][c]) r.forces[k][c] = impulseSum[c] / D;
    time += D;
    r.t[k + 1] = time;
    if (r.finite) {
      r.xs.push_back(mirror.state());
      recordFrames(true);
    } else {
      r.xs.push_back(VectorX::Constant(nq + nv, NAN));
      recordFrames(false);
    }
  }
  r.steps = mirror.steps();

  // Deviation per coordinate.
  const auto coords = coordinatesOf(m);
  for (const auto& c : coords) {
    r.coordinates.push_back(c.name);
    r.angular.push_back(c.angular ? 1 : 0);
  }
  const auto nk = static_cast<Eigen::Index>(coords.size());
  r.maxAbs = VectorX::Zero(nk);
  r.finalAbs = VectorX::Zero(nk);
  for (std::size_t k = 0; k <= T; ++k) {
    VectorX d(nk);
    for (Eigen::Index c = 0; c < nk; ++c) {
      d[c] = coordinateError(coords[static_cast<std::size_t>(c)], traj.xs[k].head(nq), r.xs[k].head(nq));
      const double a = std::isfinite(d[c]) ? std::abs(d[c]) : std::numeric_limits<double>::infinity();
      r.maxAbs[c] = std::max(r.maxAbs[c], a);
      if (k == T) r.finalAbs[c] = a;
    }
    r.deviation.push_back(d);
  }
  for (Eigen::Index c = 0; c < nk; ++c) {
    if (coords[static_cast<std::size_t>(c)].angular) {
      r.maxJointError = std::max(r.maxJointError, r.maxAbs[c]);
      r.finalJointError = std::max(r.finalJointError, r.finalAbs[c]);
    } else {
      r.maxTranslationError = std::max(r.maxTranslationError, r.maxAbs[c]);
      r.finalTranslationError = std::max(r.finalTranslationError, r.finalAbs[c]);
    }
  }

  // Output frames: our kinematics at our states against Box2D's bodies, in the x–z plane.
  if (!frameIds.empty()) {
    Data data(m);
    r.frameMax.assign(frameIds.size(), 0.0);
    r.frameFinal.assign(frameIds.size(), 0.0);
    for (std::size_t k = 0; k <= T; ++k) {
      forwardKinematics(m, data, traj.xs[k].head(nq));
      for (std::size_t f = 0; f < frameIds.size(); ++f) {
        const Vector3 ours = updateFramePlacement(m, data, frameIds[f]).p;
        const Vector3& b = r.framePositions[f][k];
        const double e = std::hypot(ours.x() - b.x(), ours.z() - b.z());
        const double ef = std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
        r.frameMax[f] = std::max(r.frameMax[f], ef);
        if (k == T) r.frameFinal[f] = ef;
      }
    }
    for (double e : r.frameMax) r.maxFrameError = std::max(r.maxFrameError, e);
  }

  // Contact forces where both touch, over the knot.
  if (traj.forces.size() == T) {
    for (std::size_t k = 0; k < T; ++k)
      for (std::size_t c = 0; c < nc && c < traj.forces[k].size(); ++c) {
        const Vector3& f = traj.forces[k][c];
        if (!f.allFinite()) continue;
        if (!r.touching[k][c]) {
          r.notes.push_back("knot " + std::to_string(k) + ": contact '" +
                            mirror.options().contacts[c].frame + "' carries our force but does not touch in Box2D");
          const double e = f.norm();
          r.maxForceError = std::isnan(r.maxForceError) ? e : std::max(r.maxForceError, e);
          continue;
        }
        const double e = (f - r.forces[k][c]).norm();
        r.maxForceError = std::isnan(r.maxForceError) ? e : std::max(r.maxForceError, e);
      }
    // The total over the contacts (what the robot feels), where all of ours are active.
    for (std::size_t k = 0; k < T; ++k) {
      Vector3 ours = Vector3::Zero(), theirs = Vector3::Zero();
      bool any = false;
      for (std::size_t c = 0; c < nc && c < traj.forces[k].size(); ++c) {
        if (!traj.forces[k][c].allFinite()) continue;
        any = true;
        ours += traj.forces[k][c];
        if (r.touching[k][c]) theirs += r.forces[k][c];
      }
      if (!any) continue;
      const double e = (ours - theirs).norm();
      r.maxTotalForceError = std::isnan(r.maxTotalForceError) ? e : std::max(r.maxTotalForceError, e);
    }
  }
  // Impulses: each of ours against Box2D's impact of the same contact nearest in time.
  if (traj.impulses.size() == T) {
    double maxDt = 0.0;
    for (double d : traj.dts) maxDt = std::max(maxDt, d);
    const double window = std::max(0.02, 3.0 * maxDt);
    for (std::size_t k = 0; k < T; ++k)
      for (std::size_t c = 0; c < nc && c < traj.impulses[k].size(); ++c) {
        const Vector3& L = traj.impulses[k][c];
        if (!L.allFinite()) continue;
        const Impact* best = nullptr;
        for (const auto& im : r.impacts)
          if (im.contact == c && std::abs(im.t - r.t[k]) <= window &&
              (!best || std::abs(im.t - r.t[k]) < std::abs(best->t - r.t[k])))
            best = &im;
        double e = std::numeric_limits<double>::infinity();
        if (best) e = (L - best->impulse).norm();
        else
          r.notes.push_back("impulse knot " + std::to_string(k) + ": contact '" +
                            mirror.options().contacts[c].frame + "' does not touch in Box2D within " +
                            std::to_string(window) + " s");
        r.maxImpulseError = std::isnan(r.maxImpulseError) ? e : std::max(r.maxImpulseError, e);
      }
  }
  return r;
}

}  // namespace mcop::box2d
