// JSON codecs of the sandbox: see encode.hpp and sandbox/API.md.
#include "encode.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "mcop/algorithms/com.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/ocp/diff_action.hpp"
#include "mcop/ocp/integrator.hpp"
#include "mcop/ocp/rk4.hpp"

namespace sandbox {

namespace {

using mcop::MatrixX;
using mcop::VectorX;

json vec3(const mcop::Vector3& v) { return json::array({round7(v[0]), round7(v[1]), round7(v[2])}); }

// [x y z qx qy qz qw] of a placement (Eigen's quaternion from the rotation matrix).
json placementJson(const mcop::SE3& M) {
  Eigen::Quaterniond q(M.R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;  // one of the two antipodal quaternions, w ≥ 0
  return json::array({round7(M.p[0]), round7(M.p[1]), round7(M.p[2]), round7(q.x()), round7(q.y()),
                      round7(q.z()), round7(q.w())});
}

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
    : built_(built), data_(*built.model) {
  for (const auto& f : built.outputFrames) frameIds_.push_back(built.model->getFrameId(f));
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
  json phases = json::array();
  std::vector<std::string> contactNames;
  for (const auto& p : built_.spec.phases) {
    json cs = json::array();
    for (const auto& c : p.contacts) {
      cs.push_back(c.frame);
      if (std::find(contactNames.begin(), contactNames.end(), c.frame) == contactNames.end())
        contactNames.push_back(c.frame);
    }
    phases.push_back({{"knots", p.knots}, {"dynamics", p.dynamics}, {"contacts", cs}});
  }
  int nu = 0;
  for (const auto& r : built_.problem->runningModels()) nu = std::max(nu, r->nu());
  return {{"robot", m.name},
          {"root", rootName(built_)},
          {"planar", built_.spec.robot.root == "planar"},
          {"nq", m.nq},
          {"nv", m.nv},
          {"nu", nu},
          {"T", built_.problem->T()},
          {"dt", built_.spec.horizon.dt},
          {"solver", built_.solver.name},
          {"maxIterations", built_.solver.maxIterations},
          {"visuals", visuals},
          {"frames", built_.outputFrames},
          {"contacts", contactNames},
          {"phases", phases}};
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

json TrajectoryEncoder::trajectory(const std::vector<VectorX>& xs, const std::vector<VectorX>& us,
                                   const mcop::ocp::ShootingProblem* problem) {
  const mcop::Model& m = *built_.model;
  const int nq = m.nq, nv = m.nv;
  json t = json::array(), q = json::array(), v = json::array(), u = json::array();
  json placements = json::array(), com = json::array(), contacts = json::array();
  json frames = json::object();
  std::vector<json> trails(frameIds_.size(), json::array());
  double time = 0.0;
  const auto& running = built_.problem->runningModels();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const VectorX& x = xs[i];
    t.push_back(round7(time));
    if (i < running.size()) time += running[i]->dt();
    q.push_back(vectorJson(x.head(nq), true));
    v.push_back(vectorJson(x.tail(nv), true));
    json knotPlacements = json::array(), knotContacts = json::array();
    if (x.allFinite()) {
      mcop::forwardKinematics(m, data_, x.head(nq));
      mcop::updateFramePlacements(m, data_);
      for (const auto& g : m.visuals)
        knotPlacements.push_back(
            placementJson(data_.oMi[static_cast<std::size_t>(g.parentJoint)] * g.placement));
      com.push_back(vec3(mcop::centerOfMass(m, data_, x.head(nq))));
      for (std::size_t f = 0; f < frameIds_.size(); ++f)
        trails[f].push_back(vec3(data_.oMf[static_cast<std::size_t>(frameIds_[f])].p));
      // Contact forces of the knot, in the world frame at the contact frame's origin.
      if (problem && i < running.size()) {
        const DiffView dv = diffView(*problem->runningModels()[i], *problem->runningDatas()[i]);
        const auto* cm = dynamic_cast<const mcop::ocp::DiffActionContactFwd*>(dv.model);
        if (cm && dv.data && dv.data->contact) {
          const VectorX& lambda = dv.data->contact->lambda;
          Eigen::Index row = 0;
          for (const auto& c : cm->contacts()) {
            const mcop::SE3& oMf = data_.oMf[static_cast<std::size_t>(c.frame)];
            mcop::Vector3 f = mcop::Vector3::Zero();
            switch (c.type) {
              case mcop::ContactType::Planar: f << lambda[row], 0.0, lambda[row + 1]; break;
              case mcop::ContactType::Point3D: f = lambda.segment<3>(row); break;
              case mcop::ContactType::Flat6D: f = oMf.R * lambda.segment<3>(row); break;
            }
            row += c.dim();
            knotContacts.push_back(
                {{"frame", c.frameName}, {"position", vec3(oMf.p)}, {"force", vec3(f)}});
          }
        }
      }
    } else {
      com.push_back(nullptr);
      for (auto& tr : trails) tr.push_back(nullptr);
    }
    placements.push_back(std::move(knotPlacements));
    contacts.push_back(std::move(knotContacts));
  }
  for (const auto& c : us) u.push_back(vectorJson(c, true));
  for (std::size_t f = 0; f < frameIds_.size(); ++f) frames[built_.outputFrames[f]] = std::move(trails[f]);
  return {{"knots", xs.size()}, {"dt", built_.spec.horizon.dt}, {"t", t}, {"q", q}, {"v", v},
          {"u", u}, {"placements", placements}, {"com", com}, {"frames", frames},
          {"contacts", contacts}};
}

json backwardJson(const mcop::solvers::SolverDDP& s, const mcop::solvers::IterationTrace& t) {
  json knots = json::array();
  for (std::size_t k = 0; k < t.knots.size(); ++k) {
    const auto& n = t.knots[k];
    double minEig = 0.0;
    const MatrixX& Quu = s.Quu()[k];
    if (Quu.rows() > 0) {
      Eigen::SelfAdjointEigenSolver<MatrixX> es(Quu, Eigen::EigenvaluesOnly);
      minEig = es.eigenvalues().minCoeff();
    }
    knots.push_back({{"k", k}, {"kNorm", n.kNorm}, {"KNorm", n.KNorm}, {"QuNorm", n.QuNorm},
                     {"QuuMinEig", minEig}, {"VxNorm", n.VxNorm}, {"gap", n.gapNorm}});
  }
  return {{"iteration", t.iter}, {"cost", t.cost}, {"stop", t.stop}, {"d1", t.d1}, {"d2", t.d2},
          {"reg", t.reg}, {"backwardFailures", t.backwardFailures}, {"gaps", t.gapNorm},
          {"knots", knots}};
}

json trialJson(const mcop::solvers::IterationTrace& t, std::size_t index) {
  const auto& tr = t.trials[index];
  return {{"iteration", t.iter}, {"index", index},       {"alpha", tr.alpha},
          {"cost", tr.cost},     {"expected", tr.expected}, {"actual", tr.actual},
          {"accepted", tr.accepted}};
}

json iterationJson(const mcop::solvers::SolverDDP& s, const mcop::solvers::IterationTrace& t) {
  json j = backwardJson(s, t);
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
  return j;
}

BackwardMatrices BackwardMatrices::copy(const mcop::solvers::SolverDDP& s, int iteration) {
  BackwardMatrices b;
  b.iteration = iteration;
  b.reg = s.reg();
  b.Qx = s.Qx();
  b.Qu = s.Qu();
  b.k = s.k();
  b.Vx = s.Vx();
  b.Qxx = s.Qxx();
  b.Qux = s.Qux();
  b.Quu = s.Quu();
  b.K = s.K();
  b.Vxx = s.Vxx();
  std::size_t n = 0;
  for (const auto& q : b.Quu) {
    VectorX ev;
    if (q.rows() > 0) ev = Eigen::SelfAdjointEigenSolver<MatrixX>(q, Eigen::EigenvaluesOnly).eigenvalues();
    b.QuuEig.push_back(ev);
  }
  auto add = [&n](const auto& vs) {
    for (const auto& v : vs) n += static_cast<std::size_t>(v.size()) * sizeof(double);
  };
  add(b.Qx), add(b.Qu), add(b.k), add(b.Vx), add(b.QuuEig), add(b.Qxx), add(b.Qux), add(b.Quu),
      add(b.K), add(b.Vxx);
  b.bytes = n;
  return b;
}

json BackwardMatrices::toJson() const {
  json knots = json::array();
  for (std::size_t i = 0; i < Qu.size(); ++i)
    knots.push_back({{"k", i}, {"Qx", vectorJson(Qx[i])}, {"Qu", vectorJson(Qu[i])},
                     {"Qxx", matrixJson(Qxx[i])}, {"Qux", matrixJson(Qux[i])},
                     {"Quu", matrixJson(Quu[i])}, {"kff", vectorJson(k[i])}, {"K", matrixJson(K[i])},
                     {"Vx", vectorJson(Vx[i])}, {"Vxx", matrixJson(Vxx[i])},
                     {"QuuEigenvalues", vectorJson(QuuEig[i])}});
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

}  // namespace sandbox
