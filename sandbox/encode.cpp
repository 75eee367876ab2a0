// JSON codecs of the sandbox: see encode.hpp and sandbox/API.md.
#include "encode.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <sstream>

#include "mcop/algorithms/com.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/multibody/srdf.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/impulse.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"

namespace sandbox {

namespace {

using mcop::MatrixX;
using mcop::VectorX;

json vec3(const mcop::Vector3& v) { return json::array({round7(v[0]), round7(v[1]), round7(v[2])}); }

const char* rootName(const mcop::problem::BuiltProblem& b) { return b.spec.robot.root.c_str(); }

// The differential model and the first stage data of a running knot, when it has them.
struct DiffView {
  const mcop::ocp::DiffActionModel* model = nullptr;
  const mcop::ocp::DiffActionData* data = nullptr;
};
DiffView diffView(const mcop::ocp::ActionModel& m, const mcop::ocp::ActionData& d) {
  if (auto* e = dynamic_cast<const mcop::ocp::IntegratedActionEuler*>(&m)) {
    auto* ed = dynamic_cast<const mcop::ocp::IntegratedActionData*>(&d);
    if (ed) return {&e->differential(), ed->diff.get()};
  }
  if (auto* r = dynamic_cast<const mcop::ocp::IntegratedActionRK4*>(&m)) {
    auto* rd = dynamic_cast<const mcop::ocp::ActionDataRK4*>(&d);
    if (rd) return {&r->differential(), rd->diff[0].get()};
  }
  return {};
}

}  // namespace

std::int64_t stampMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double round7(double x) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  const double e = std::floor(std::log10(std::abs(x)));
  const double scale = std::pow(10.0, 6.0 - e);
  const double r = std::round(x * scale) / scale;
  return std::isfinite(r) ? r : x;
}

json vectorJson(const VectorX& v, bool rounded) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(rounded ? round7(v[i]) : v[i]);
  return a;
}

json figureJson(const mcop::problem::FigureResult& f) {
  json params = json::object();
  for (const auto& [n, v] : f.params) params[n] = v;
  return {{"name", f.name}, {"applies", f.applies}, {"passed", f.passed}, {"expected", f.expected},
          {"tolerance", f.tolerance}, {"compare", f.compare},
          {"measured", std::isfinite(f.measured) ? json(f.measured) : json()}, {"params", params},
          {"detail", f.detail}};
}

json matrixJson(const MatrixX& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json r = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) r.push_back(m(i, j));
    rows.push_back(std::move(r));
  }
  return rows;
}

TrajectoryEncoder::TrajectoryEncoder(const mcop::problem::BuiltProblem& built)
    : built_(built), data_(*built.model), centroidal_(*built.model) {
  // The output frames, then the frames of point and placement goals (so the viewer can draw the
  // residual from where the frame is to its target), each once.
  frameNames_ = built.outputFrames;
  const auto addFrame = [&](const mcop::problem::CostSpec& c) {
    if ((c.type == "frame_translation" || c.type == "frame_placement") && !c.frame.empty() &&
        std::find(frameNames_.begin(), frameNames_.end(), c.frame) == frameNames_.end() &&
        built.model->existFrame(c.frame))
      frameNames_.push_back(c.frame);
  };
  for (const auto& c : built.spec.costs) addFrame(c);
  for (const auto& p : built.spec.phases)
    for (const auto& c : p.costs) addFrame(c);
  for (const auto& f : frameNames_) frameIds_.push_back(built.model->getFrameId(f));
}

namespace {

// Names of the tangent dofs (nv) of the model, for the configuration part (`velocity` false)
// or the velocity part of the tangent state: a joint's name, or ROOT.x/z/pitch and ROOT.vx/vz/w
// for a planar root (v = [vx, vz, ω]), ROOT.x … ROOT.rz and ROOT.vx … ROOT.wz for a free flyer
// (local-frame twist).
std::vector<std::string> dofNames(const mcop::Model& m, bool velocity) {
  std::vector<std::string> out(static_cast<std::size_t>(m.nv));
  static const char* planarQ[] = {".x", ".z", ".pitch"};
  static const char* planarV[] = {".vx", ".vz", ".w"};
  static const char* freeQ[] = {".x", ".y", ".z", ".rx", ".ry", ".rz"};
  static const char* freeV[] = {".vx", ".vy", ".vz", ".wx", ".wy", ".wz"};
  for (int j = 1; j < m.njoints; ++j) {
    const auto& jm = m.joints[static_cast<std::size_t>(j)];
    const std::string& n = m.names[static_cast<std::size_t>(j)];
    for (int k = 0; k < jm.nv; ++k) {
      std::string name = n;
      if (jm.type == mcop::JointType::Planar && k < 3) name += (velocity ? planarV : planarQ)[k];
      else if (jm.type == mcop::JointType::FreeFlyer && k < 6) name += (velocity ? freeV : freeQ)[k];
      else if (jm.nv > 1) name.append(1, '[').append(std::to_string(k)).append(1, ']');
      out[static_cast<std::size_t>(jm.idx_v + k)] = name;
    }
  }
  return out;
}

}  // namespace

json TrajectoryEncoder::goals() {
  const mcop::Model& m = *built_.model;
  json out = json::array();
  const auto pose = [](const mcop::SE3& M) {
    Eigen::Quaterniond q(M.R);
    q.normalize();
    if (q.w() < 0) q.coeffs() *= -1.0;
    return json::array({round7(M.p[0]), round7(M.p[1]), round7(M.p[2]), round7(q.x()), round7(q.y()),
                        round7(q.z()), round7(q.w())});
  };
  const auto add = [&](const mcop::problem::CostSpec& c, int index, json phase) {
    json g = {{"cost", index}, {"name", c.type + (c.frame.empty() ? "" : " " + c.frame)},
              {"stage", c.stage}, {"phase", phase}, {"weight", c.weight},
              {"frame", c.frame.empty() ? json(nullptr) : json(c.frame)}};
    if (c.type == "frame_translation" && c.target.size() == 3) {
      g["kind"] = "point";
      g["position"] = {c.target[0], c.target[1], c.target[2]};
    } else if (c.type == "com_position" && c.target.size() == 3) {
      g["kind"] = "com";
      g["position"] = {c.target[0], c.target[1], c.target[2]};
    } else if (c.type == "frame_placement" && c.translation.size() == 3 && c.rpy.size() == 3) {
      g["kind"] = "placement";
      const mcop::SE3 M(mcop::problem::rotationFromRpy(c.rpy),
                        mcop::Vector3(c.translation[0], c.translation[1], c.translation[2]));
      const json p = pose(M);
      g["position"] = {p[0], p[1], p[2]};
      g["quaternion"] = {p[3], p[4], p[5], p[6]};
    } else if (c.type == "state" && (!c.reference.empty() || !c.referenceName.empty())) {
      // A posture only when some configuration entry is weighted (a velocity-only reference has
      // no place in space).
      bool weighted = c.weights.empty();
      for (std::size_t i = 0; i < c.weights.size() && i < static_cast<std::size_t>(m.nv); ++i)
        weighted = weighted || c.weights[i] != 0.0;
      if (!weighted) return;
      VectorX q;
      if (!c.reference.empty()) {
        if (c.reference.size() < static_cast<std::size_t>(m.nq)) return;
        q = Eigen::Map<const VectorX>(c.reference.data(), m.nq);
      } else {
        try {
          const auto postures = mcop::loadSrdfPostures(m, built_.spec.robot.srdf);
          const auto it = postures.find(c.referenceName);
          if (it == postures.end()) return;
          q = it->second;
        } catch (const std::exception&) {
          return;
        }
      }
      if (!q.allFinite()) return;
      mcop::forwardKinematics(m, data_, q);
      json placements = json::array();
      for (const auto& geom : m.visuals)
        placements.push_back(pose(data_.oMi[static_cast<std::size_t>(geom.parentJoint)] * geom.placement));
      g["kind"] = "posture";
      g["placements"] = placements;
    } else {
      return;
    }
    out.push_back(std::move(g));
  };
  int index = 0;
  for (const auto& c : built_.spec.costs) add(c, index++, nullptr);
  for (std::size_t p = 0; p < built_.spec.phases.size(); ++p)
    for (const auto& c : built_.spec.phases[p].costs) add(c, index++, static_cast<int>(p));
  return out;
}

json TrajectoryEncoder::model() const {
  const mcop::Model& m = *built_.model;
  json visuals = json::array();
  for (const auto& g : m.visuals) {
    visuals.push_back({{"name", g.name},
                       {"link", g.link},
                       {"shape", mcop::shapeName(g.shape)},
                       {"size", {g.size[0], g.size[1], g.size[2]}},
                       {"rgba", {g.rgba[0], g.rgba[1], g.rgba[2], g.rgba[3]}},
                       {"meshUrl", nullptr}});
  }
  std::vector<std::string> contactNames;
  for (const auto& p : built_.spec.phases)
    for (const auto& c : p.contacts)
      if (std::find(contactNames.begin(), contactNames.end(), c.frame) == contactNames.end())
        contactNames.push_back(c.frame);
  const json phaseList = phases();
  int nu = 0;
  for (const auto& r : built_.problem->runningModels()) nu = std::max(nu, r->nu());
  // Row and column names of the matrices: the tangent state [q-part; v-part] (ndx = 2 nv) and the
  // controls (the actuated dofs).
  const std::vector<std::string> dofsQ = dofNames(m, false), dofsV = dofNames(m, true);
  json stateNames = json::array(), controlNames = json::array();
  for (const auto& d : dofsQ) stateNames.push_back("q:" + d);
  for (const auto& d : dofsV) stateNames.push_back("v:" + d);
  for (int d : built_.actuation.dofs()) controlNames.push_back("u:" + dofsQ[static_cast<std::size_t>(d)]);
  // The single formulation's contact knots carry their forces after the torques (u = [u_τ; λ]):
  // named after the widest such knot, e.g. λ:foot_contact.x, λ:foot_contact.z.
  for (const auto& r : built_.problem->runningModels()) {
    if (r->nu() != nu || nu == built_.actuation.nu()) continue;
    const mcop::ocp::DiffActionModel* dm = nullptr;
    if (auto* e = dynamic_cast<const mcop::ocp::IntegratedActionEuler*>(r.get())) dm = &e->differential();
    if (auto* k = dynamic_cast<const mcop::ocp::IntegratedActionRK4*>(r.get())) dm = &k->differential();
    if (auto* f = dynamic_cast<const mcop::ocp::DiffActionForcesFwd*>(dm)) {
      for (const auto& c : f->contacts()) {
        const char* axes[6] = {"x", "y", "z", "wx", "wy", "wz"};
        const char* planar[2] = {"x", "z"};
        for (int i = 0; i < c.dim(); ++i)
          controlNames.push_back(std::string("λ:") + c.frameName + "." +
                                 (c.type == mcop::ContactType::Planar ? planar[i] : axes[i]));
      }
      break;
    }
  }
  return {{"robot", m.name},
          {"root", rootName(built_)},
          {"planar", built_.spec.robot.root == "planar"},
          {"nq", m.nq},
          {"nv", m.nv},
          {"nu", nu},
          {"stateNames", stateNames},
          {"controlNames", controlNames},
          {"T", built_.problem->T()},
          {"dt", built_.spec.horizon.dt},
          {"solver", built_.solver.name},
          {"maxIterations", built_.solver.maxIterations},
          {"visuals", visuals},
          {"frames", frameNames_},
          {"contacts", contactNames},
          {"phases", phaseList}};
}

json TrajectoryEncoder::phases() const {
  json out = json::array();
  for (const auto& p : built_.spec.phases) {
    json cs = json::array();
    for (const auto& c : p.contacts) cs.push_back(c.frame);
    // Friction coefficients of the phase's contacts, from its friction_cone and wrench_cone costs
    // (the phase's own and the problem's running ones), for the viewer's cones.
    json friction = json::object();
    for (const auto* list : {&p.costs, &built_.spec.costs})
      for (const auto& c : *list)
        if ((c.type == "friction_cone" || c.type == "wrench_cone") && c.stage == "running")
          for (const auto& k : p.contacts)
            if (k.frame == c.frame) friction[c.frame] = c.mu;
    out.push_back({{"knots", p.knots}, {"dynamics", p.dynamics}, {"contacts", cs}, {"friction", friction}});
  }
  return out;
}

json TrajectoryEncoder::bounds(const std::vector<VectorX>& xs) {
  const mcop::Model& m = *built_.model;
  mcop::Vector3 lo = mcop::Vector3::Constant(1e300), hi = -lo;
  for (const auto& x : xs) {
    if (!x.allFinite()) continue;
    mcop::forwardKinematics(m, data_, x.head(m.nq));
    for (std::size_t j = 0; j < data_.oMi.size(); ++j) {
      lo = lo.cwiseMin(data_.oMi[j].p);
      hi = hi.cwiseMax(data_.oMi[j].p);
    }
    for (const auto& g : m.visuals) {
      const mcop::SE3 oMg = data_.oMi[static_cast<std::size_t>(g.parentJoint)] * g.placement;
      const double r = std::max({g.size[0], g.size[1], g.size[2], 0.0});
      lo = lo.cwiseMin(oMg.p - mcop::Vector3::Constant(r));
      hi = hi.cwiseMax(oMg.p + mcop::Vector3::Constant(r));
    }
  }
  if (lo[0] > hi[0]) lo = hi = mcop::Vector3::Zero();
  return {{"min", vec3(lo)}, {"max", vec3(hi)}};
}

namespace {

// A minimal JSON text writer for the large, regular trajectory objects: numbers with 7
// significant digits (std::to_chars, no allocation per number), non-finite numbers as null.
struct Writer {
  std::string& out;
  void raw(const char* s) { out += s; }
  void raw(char c) { out += c; }
  void num(double x) {
    if (!std::isfinite(x)) {
      out += "null";
      return;
    }
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 7);
    out.append(buf, r.ptr);
  }
  void integer(long long v) { out += std::to_string(v); }
  // invalid UTF-8 (a name from a foreign file) is replaced, never thrown
  void str(const std::string& s) { out += json(s).dump(-1, ' ', false, json::error_handler_t::replace); }
  template <class V>
  void array(const V& v, Eigen::Index n) {
    out += '[';
    for (Eigen::Index i = 0; i < n; ++i) {
      if (i) out += ',';
      num(v[i]);
    }
    out += ']';
  }
  void vec(const VectorX& v) { array(v, v.size()); }
  void vec3(const mcop::Vector3& v) { array(v, 3); }
};

/// Where a sole's wrench [f; τ] (its frame) acts: the centre of pressure p = (−τ_y/f_z, τ_x/f_z, 0)
/// in the sole's frame, in world coordinates (the sole's origin when f_z ≤ 1e-9: no pressure).
mcop::Vector3 centreOfPressure(const mcop::SE3& oMf, const Eigen::Ref<const VectorX>& w) {
  if (!(w[2] > 1e-9)) return oMf.p;
  return oMf.p + oMf.R * mcop::Vector3(-w[4] / w[2], w[3] / w[2], 0.0);
}

}  // namespace

std::string TrajectoryEncoder::trajectory(const std::vector<VectorX>& xs,
                                          const std::vector<VectorX>& us,
                                          const mcop::ocp::ShootingProblem* problem) {
  const mcop::Model& m = *built_.model;
  const int nq = m.nq, nv = m.nv;
  const auto& running = built_.problem->runningModels();
  const std::size_t N = xs.size();
  // Pass 1: kinematics of every knot into flat buffers (placements, com, frames, contacts).
  const std::size_t nvis = m.visuals.size(), nf = frameIds_.size();
  pose_.assign(N * nvis * 7, NAN);
  com_.assign(N * 3, NAN);
  momentum_.assign(N * 6, NAN);
  trail_.assign(N * nf * 3, NAN);
  contacts_.clear();
  contactStart_.assign(N + 1, 0);
  for (std::size_t i = 0; i < N; ++i) {
    contactStart_[i] = contacts_.size();
    const VectorX& x = xs[i];
    if (!x.allFinite()) continue;
    // h_G = [m ċ; L_G] (world axes, about the CoM), before the placements: it runs its own kinematics
    const mcop::Vector6& h = mcop::computeCentroidalMomentum(m, data_, centroidal_, x.head(nq), x.tail(nv));
    for (int a = 0; a < 6; ++a) momentum_[i * 6 + static_cast<std::size_t>(a)] = h[a];
    mcop::forwardKinematics(m, data_, x.head(nq));
    mcop::updateFramePlacements(m, data_);
    for (std::size_t g = 0; g < nvis; ++g) {
      const auto& geom = m.visuals[g];
      const mcop::SE3 M = data_.oMi[static_cast<std::size_t>(geom.parentJoint)] * geom.placement;
      Eigen::Quaterniond q(M.R);
      q.normalize();
      if (q.w() < 0) q.coeffs() *= -1.0;  // of the two antipodal quaternions, the one with w ≥ 0
      double* P = &pose_[(i * nvis + g) * 7];
      P[0] = M.p[0], P[1] = M.p[1], P[2] = M.p[2];
      P[3] = q.x(), P[4] = q.y(), P[5] = q.z(), P[6] = q.w();
    }
    const mcop::Vector3& c = mcop::centerOfMass(m, data_, x.head(nq));
    for (int a = 0; a < 3; ++a) com_[i * 3 + static_cast<std::size_t>(a)] = c[a];
    for (std::size_t f = 0; f < nf; ++f)
      for (int a = 0; a < 3; ++a)
        trail_[(i * nf + f) * 3 + static_cast<std::size_t>(a)] =
            data_.oMf[static_cast<std::size_t>(frameIds_[f])].p[a];
    // Contact forces of the knot, in the world frame at the contact frame's origin; at an
    // impulse knot its impulses (N·s) instead.
    if (!problem || i >= running.size()) continue;
    if (const auto* im = dynamic_cast<const mcop::ocp::ActionModelImpulse*>(running[i].get())) {
      const auto* id = dynamic_cast<const mcop::ocp::ActionDataImpulse*>(problem->runningDatas()[i].get());
      if (!id) continue;
      const VectorX& L = id->contact.impulse;
      Eigen::Index row = 0;
      for (const auto& k : im->contacts()) {
        if (k.isLoop()) {  // a loop closure's impulse is internal to the mechanism: not drawn
          row += k.dim();
          continue;
        }
        const mcop::SE3& oMf = data_.oMf[static_cast<std::size_t>(k.frame)];
        mcop::Vector3 p = mcop::Vector3::Zero();
        if (row + k.dim() <= L.size()) switch (k.type) {
            case mcop::ContactType::Planar: p << L[row], 0.0, L[row + 1]; break;
            case mcop::ContactType::Point3D: p = L.segment<3>(row); break;
            case mcop::ContactType::Flat6D: p = oMf.R * L.segment<3>(row); break;
          }
        const mcop::Vector3 at = k.type == mcop::ContactType::Flat6D && row + 6 <= L.size()
                                     ? centreOfPressure(oMf, L.segment<6>(row))
                                     : oMf.p;
        row += k.dim();
        contacts_.push_back({&k.frameName, at, p, true});
      }
      continue;
    }
    const DiffView dv = diffView(*problem->runningModels()[i], *problem->runningDatas()[i]);
    const auto* cm = dynamic_cast<const mcop::ocp::DiffActionContactFwd*>(dv.model);
    if (!cm || !dv.data || !dv.data->contact) continue;
    const VectorX& lambda = dv.data->contact->lambda;
    Eigen::Index row = 0;
    for (const auto& k : cm->contacts()) {
      if (k.isLoop()) {  // internal force of a loop closure (action on A, reaction on B)
        row += k.dim();
        continue;
      }
      const mcop::SE3& oMf = data_.oMf[static_cast<std::size_t>(k.frame)];
      mcop::Vector3 f = mcop::Vector3::Zero();
      switch (k.type) {
        case mcop::ContactType::Planar: f << lambda[row], 0.0, lambda[row + 1]; break;
        case mcop::ContactType::Point3D: f = lambda.segment<3>(row); break;
        case mcop::ContactType::Flat6D: f = oMf.R * lambda.segment<3>(row); break;
      }
      const mcop::Vector3 at =
          k.type == mcop::ContactType::Flat6D ? centreOfPressure(oMf, lambda.segment<6>(row)) : oMf.p;
      row += k.dim();
      contacts_.push_back({&k.frameName, at, f, false});
    }
  }
  contactStart_[N] = contacts_.size();

  // Pass 2: the text.
  std::string out;
  out.reserve(N * (nvis * 7 + 16 + static_cast<std::size_t>(nq + nv) + nf * 3) * 11 + 256);
  Writer w{out};
  w.raw("{\"knots\":");
  w.integer(static_cast<long long>(N));
  w.raw(",\"dt\":");
  w.num(built_.spec.horizon.dt);
  w.raw(",\"t\":[");
  double time = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    if (i) w.raw(',');
    w.num(time);
    if (i < running.size()) time += running[i]->dt();
  }
  w.raw("],\"q\":[");
  for (std::size_t i = 0; i < N; ++i) {
    if (i) w.raw(',');
    w.array(xs[i].head(nq), nq);
  }
  w.raw("],\"v\":[");
  for (std::size_t i = 0; i < N; ++i) {
    if (i) w.raw(',');
    w.array(xs[i].tail(nv), nv);
  }
  w.raw("],\"u\":[");
  for (std::size_t i = 0; i < us.size(); ++i) {
    if (i) w.raw(',');
    w.vec(us[i]);
  }
  w.raw("],\"placements\":[");
  for (std::size_t i = 0; i < N; ++i) {
    if (i) w.raw(',');
    w.raw('[');
    for (std::size_t g = 0; g < nvis; ++g) {
      if (g) w.raw(',');
      w.array(&pose_[(i * nvis + g) * 7], 7);
    }
    w.raw(']');
  }
  w.raw("],\"com\":[");
  for (std::size_t i = 0; i < N; ++i) {
    if (i) w.raw(',');
    if (std::isfinite(com_[i * 3])) w.array(&com_[i * 3], 3); else w.raw("null");
  }
  w.raw("],\"momentum\":[");
  for (std::size_t i = 0; i < N; ++i) {
    if (i) w.raw(',');
    if (std::isfinite(momentum_[i * 6])) w.array(&momentum_[i * 6], 6); else w.raw("null");
  }
  w.raw("],\"frames\":{");
  for (std::size_t f = 0; f < nf; ++f) {
    if (f) w.raw(',');
    w.str(frameNames_[f]);
    w.raw(":[");
    for (std::size_t i = 0; i < N; ++i) {
      if (i) w.raw(',');
      const double* P = &trail_[(i * nf + f) * 3];
      if (std::isfinite(P[0])) w.array(P, 3); else w.raw("null");
    }
    w.raw(']');
  }
  w.raw("},\"contacts\":[");
  for (std::size_t i = 0; i < N; ++i) {
    if (i) w.raw(',');
    w.raw('[');
    for (std::size_t c = contactStart_[i]; c < contactStart_[i + 1]; ++c) {
      if (c > contactStart_[i]) w.raw(',');
      w.raw("{\"frame\":");
      w.str(*contacts_[c].frame);
      w.raw(",\"position\":");
      w.vec3(contacts_[c].position);
      w.raw(contacts_[c].impulse ? ",\"impulse\":" : ",\"force\":");
      w.vec3(contacts_[c].force);
      w.raw('}');
    }
    w.raw(']');
  }
  w.raw("]}");
  return out;
}

json backwardJson(const mcop::solvers::IterationTrace& t) {
  // consistency: null (NaN) when no knot holds a contact point.
  return {{"iteration", t.iter}, {"cost", t.cost}, {"stop", t.stop}, {"d1", t.d1}, {"d2", t.d2},
          {"reg", t.reg}, {"backwardFailures", t.backwardFailures}, {"gaps", t.gapNorm},
          {"consistency", std::isfinite(t.consistency) ? json(t.consistency) : json(nullptr)},
          {"outerRounds", t.outerRounds}};
}

std::string knotsText(const mcop::solvers::IterationTrace& t, const std::vector<VectorX>& quuEig) {
  std::string out;
  out.reserve(t.knots.size() * 96 + 2);
  Writer w{out};
  w.raw('[');
  for (std::size_t k = 0; k < t.knots.size(); ++k) {
    const auto& n = t.knots[k];
    if (k) w.raw(',');
    w.raw("{\"k\":");
    w.integer(static_cast<long long>(k));
    w.raw(",\"kNorm\":");
    w.num(n.kNorm);
    w.raw(",\"KNorm\":");
    w.num(n.KNorm);
    w.raw(",\"QuNorm\":");
    w.num(n.QuNorm);
    w.raw(",\"QuuMinEig\":");
    w.num(k < quuEig.size() && quuEig[k].size() > 0 ? quuEig[k].minCoeff() : 0.0);
    w.raw(",\"VxNorm\":");
    w.num(n.VxNorm);
    w.raw(",\"gap\":");
    w.num(n.gapNorm);
    w.raw('}');
  }
  w.raw(']');
  return out;
}

json trialJson(const mcop::solvers::IterationTrace& t, std::size_t index) {
  const auto& tr = t.trials[index];
  return {{"iteration", t.iter}, {"index", index},       {"alpha", tr.alpha},
          {"cost", tr.cost},     {"expected", tr.expected}, {"actual", tr.actual},
          {"accepted", tr.accepted}};
}

json iterationJson(const mcop::solvers::IterationTrace& t) {
  json j = backwardJson(t);
  json trials = json::array();
  for (std::size_t i = 0; i < t.trials.size(); ++i) {
    json tr = trialJson(t, i);
    tr.erase("iteration");
    trials.push_back(std::move(tr));
  }
  j["trials"] = trials;
  j["accepted"] = t.accepted;
  j["alpha"] = t.alpha;
  j["costAfter"] = t.costAfter;
  j["gapsAfter"] = t.gapNormAfter;
  j["regAfter"] = t.regAfter;
  j["consistencyAfter"] = std::isfinite(t.consistencyAfter) ? json(t.consistencyAfter) : json(nullptr);
  return j;
}

void BackwardMatrices::assign(const mcop::solvers::SolverDDP& s, int iter,
                              Eigen::SelfAdjointEigenSolver<MatrixX>& es) {
  iteration = iter;
  reg = s.reg();
  // Element-wise copies: same-sized matrices are overwritten in place (a reused entry of the
  // session's ring allocates nothing).
  Qx = s.Qx(), Qu = s.Qu(), k = s.k(), Vx = s.Vx();
  Qxx = s.Qxx(), Qux = s.Qux(), Quu = s.Quu(), K = s.K(), Vxx = s.Vxx();
  QuuEig.resize(Quu.size());
  for (std::size_t i = 0; i < Quu.size(); ++i) {
    if (Quu[i].rows() == 0) {
      QuuEig[i].resize(0);
    } else if (Quu[i].rows() == 1) {
      QuuEig[i].setConstant(1, Quu[i](0, 0));
    } else {
      es.compute(Quu[i], Eigen::EigenvaluesOnly);
      QuuEig[i] = es.eigenvalues();
    }
  }
  std::size_t n = 0;
  auto add = [&n](const auto& vs) {
    for (const auto& v : vs) n += static_cast<std::size_t>(v.size()) * sizeof(double);
  };
  add(Qx), add(Qu), add(k), add(Vx), add(QuuEig), add(Qxx), add(Qux), add(Quu), add(K), add(Vxx);
  bytes = n;
}

json BackwardMatrices::toJson(std::optional<std::size_t> only) const {
  json knots = json::array();
  for (std::size_t i = 0; i < Qu.size(); ++i) {
    if (only && *only != i) continue;
    knots.push_back({{"k", i}, {"Qx", vectorJson(Qx[i])}, {"Qu", vectorJson(Qu[i])},
                     {"Qxx", matrixJson(Qxx[i])}, {"Qux", matrixJson(Qux[i])},
                     {"Quu", matrixJson(Quu[i])}, {"kff", vectorJson(k[i])}, {"K", matrixJson(K[i])},
                     {"Vx", vectorJson(Vx[i])}, {"Vxx", matrixJson(Vxx[i])},
                     {"QuuEigenvalues", vectorJson(QuuEig[i])}});
  }
  json terminal = {{"Vx", vectorJson(Vx.back())}, {"Vxx", matrixJson(Vxx.back())}};
  return {{"iteration", iteration}, {"reg", reg}, {"knots", knots}, {"terminal", terminal}};
}

std::string trajectoryCsv(const mcop::Model& model, double dt, const std::vector<VectorX>& xs,
                          const std::vector<VectorX>& us) {
  std::ostringstream os;
  os.precision(10);
  os << "t";
  for (int i = 0; i < model.nq; ++i) os << ",q" << i;
  for (int i = 0; i < model.nv; ++i) os << ",v" << i;
  const Eigen::Index nu = us.empty() ? 0 : us.front().size();
  for (Eigen::Index i = 0; i < nu; ++i) os << ",u" << i;
  os << '\n';
  for (std::size_t k = 0; k < xs.size(); ++k) {
    os << static_cast<double>(k) * dt;
    for (Eigen::Index i = 0; i < xs[k].size(); ++i) os << ',' << xs[k][i];
    for (Eigen::Index i = 0; i < nu; ++i) {
      os << ',';
      if (k < us.size() && i < us[k].size()) os << us[k][i];
    }
    os << '\n';
  }
  return os.str();
}

json kktJson(const mcop::problem::KktSystem& k, const mcop::Model& model) {
  const std::vector<std::string> v = dofNames(model, true);
  json velocity = json::array(), unknownNames = json::array(), rhsNames = json::array(), contacts = json::array();
  const bool impulse = k.kind == "impulse";
  for (const auto& n : v) {
    velocity.push_back(n);
    unknownNames.push_back((impulse ? "v⁺:" : "v̇:") + n);
    rhsNames.push_back((impulse ? "(M v⁻):" : "(τ − h):") + n);
  }
  for (const auto& n : k.rowNames) {
    unknownNames.push_back((impulse ? "−Λ:" : "−λ:") + n);
    rhsNames.push_back((impulse ? "(−e J v⁻):" : "(−γ):") + n);
  }
  for (const auto& c : k.contacts)
    contacts.push_back({{"name", c.name}, {"type", c.type}, {"loop", c.loop}, {"row", c.row}, {"dim", c.dim}});
  return {{"knot", k.knot},
          {"kind", k.kind},
          {"nv", k.nv},
          {"nc", k.nc},
          {"velocityNames", velocity},
          {"rowNames", k.rowNames},
          {"contacts", contacts},
          {"K", matrixJson(k.K)},
          {"rhs", vectorJson(k.rhs)},
          {"unknown", vectorJson(k.unknown)},
          {"unknownNames", unknownNames},
          {"rhsNames", rhsNames},
          {"free", vectorJson(k.free)},
          {"forces", vectorJson(k.forces)},
          {"delassus", matrixJson(k.S)},
          {"delassusEigenvalues", vectorJson(k.eigS)},
          {"rank", k.rank},
          {"damping", k.damping},
          {"restitution", k.restitution},
          {"ok", k.ok},
          {"residual", k.residual}};
}

}  // namespace sandbox
