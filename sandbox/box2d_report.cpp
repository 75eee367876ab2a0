// The Box2D replays as JSON and text (box2d_report.hpp).
#include "box2d_report.hpp"

#include "encode.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace sandbox {

using nlohmann::json;

namespace {
json num(double x) { return std::isfinite(x) ? json(x) : json(); }
/// 7 significant digits (encode.hpp's round7); null when not finite.
json num7(double x) { return num(round7(x)); }
}  // namespace

json replayJson(const mcop::box2d::ReplayResult& r, bool curves) {
  json per = json::object();
  for (std::size_t c = 0; c < r.coordinates.size(); ++c)
    per[r.coordinates[c]] = {{"max", num(r.maxAbs[static_cast<Eigen::Index>(c)])},
                             {"final", num(r.finalAbs[static_cast<Eigen::Index>(c)])},
                             {"unit", r.angular[c] ? "rad" : "m"}};
  json frames = json::object();
  for (std::size_t f = 0; f < r.frames.size(); ++f)
    frames[r.frames[f]] = {{"max", num(r.frameMax[f])}, {"final", num(r.frameFinal[f])}};
  json out{{"finite", r.finite},
           {"steps", r.steps},
           {"max_joint_error", num(r.maxJointError)},
           {"final_joint_error", num(r.finalJointError)},
           {"max_translation_error", num(r.maxTranslationError)},
           {"final_translation_error", num(r.finalTranslationError)},
           {"max_frame_error", num(r.maxFrameError)},
           {"max_force_error", num(r.maxForceError)},
           {"max_total_force_error", num(r.maxTotalForceError)},
           {"max_impulse_error", num(r.maxImpulseError)},
           {"coordinates", per},
           {"frames", frames},
           {"impacts", json::array()},
           {"notes", r.notes}};
  for (const auto& im : r.impacts)
    out["impacts"].push_back({{"t", im.t},
                              {"contact", im.contact},
                              {"impulse", {im.impulse.x(), im.impulse.z()}}});
  if (curves) {
    json values = json::array();
    for (const auto& d : r.deviation) {
      json row = json::array();
      for (Eigen::Index c = 0; c < d.size(); ++c) row.push_back(num7(d[c]));
      values.push_back(row);
    }
    json units = json::array();
    for (char a : r.angular) units.push_back(a ? "rad" : "m");
    json t = json::array();
    for (double x : r.t) t.push_back(num7(x));
    out["deviation"] = {{"coordinates", r.coordinates}, {"units", units}, {"t", t}, {"values", values}};
  }
  return out;
}

json box2dJson(const mcop::box2d::ProblemReplay& r, bool curves) {
  return {{"dt", r.options.dt},
          {"open_loop", replayJson(r.openLoop, curves)},
          {"closed_loop", replayJson(r.closedLoop, curves)},
          {"warnings", r.warnings}};
}

void printBox2D(std::ostream& os, const mcop::box2d::ProblemReplay& r) {
  os << "Box2D replay (dt " << r.options.dt * 1e3 << " ms, " << r.options.velocityIterations
     << " velocity / " << r.options.positionIterations
     << " position iterations; deviation = ours - Box2D)\n";
  for (const auto& w : r.warnings) os << "  warning: " << w << '\n';
  const auto fmt = [](double x) {
    std::ostringstream s;
    if (std::isnan(x)) s << "-";
    else s << std::setprecision(3) << std::scientific << x;
    return s.str();
  };
  for (const auto* rr : {&r.openLoop, &r.closedLoop}) {
    os << "  " << mcop::box2d::replayModeName(rr->mode) << ": max joint error " << fmt(rr->maxJointError)
       << " rad (final " << fmt(rr->finalJointError) << "), max translation error "
       << fmt(rr->maxTranslationError) << " m";
    if (!rr->frames.empty()) os << ", max frame error " << fmt(rr->maxFrameError) << " m";
    if (!std::isnan(rr->maxForceError)) os << ", max force error " << fmt(rr->maxForceError) << " N";
    if (!std::isnan(rr->maxTotalForceError))
      os << ", max total force error " << fmt(rr->maxTotalForceError) << " N";
    if (!std::isnan(rr->maxImpulseError)) os << ", max impulse error " << fmt(rr->maxImpulseError) << " N·s";
    if (!rr->finite) os << " (Box2D's state became non-finite)";
    os << '\n';
    os << "    per coordinate (max / final):";
    for (std::size_t c = 0; c < rr->coordinates.size(); ++c)
      os << ' ' << rr->coordinates[c] << ' ' << fmt(rr->maxAbs[static_cast<Eigen::Index>(c)]) << " / "
         << fmt(rr->finalAbs[static_cast<Eigen::Index>(c)]) << (rr->angular[c] ? " rad" : " m")
         << (c + 1 < rr->coordinates.size() ? "," : "");
    os << '\n';
    for (std::size_t f = 0; f < rr->frames.size(); ++f)
      os << "    frame " << rr->frames[f] << ": max " << fmt(rr->frameMax[f]) << " m, final "
         << fmt(rr->frameFinal[f]) << " m\n";
    for (std::size_t i = 0; i < rr->notes.size() && i < 3; ++i) os << "    note: " << rr->notes[i] << '\n';
  }
}

}  // namespace sandbox
