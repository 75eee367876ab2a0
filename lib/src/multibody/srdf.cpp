#include "mcop/multibody/srdf.hpp"
#include "mcop/file.hpp"
#include "mcop/multibody/urdf.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <sstream>

#include "mcop/error.hpp"
#include "mcop/multibody/configuration.hpp"

namespace mcop {

namespace {
std::vector<double> parseValues(const std::string& text, const std::string& where) {
  std::vector<double> out;
  std::istringstream ss(text);
  std::string tok;
  while (ss >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(x))
      throw Error(where + ": value '" + tok + "' is not a finite number");
    out.push_back(x);
  }
  return out;
}
}  // namespace

std::map<std::string, VectorX> loadSrdfPostures(const Model& model, const std::string& path,
                                               std::vector<std::string>* warnings) {
  const std::string xml = readRegularFile(path, kMaxRobotFileBytes, "SRDF file");
  checkXmlShape(xml, path);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error(path + ": cannot read the SRDF: " +
                std::string(doc.ErrorStr() ? doc.ErrorStr() : "unknown error"));
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw Error(path + ": not an SRDF (no <robot> element)");
  std::map<std::string, VectorX> out;
  for (const auto* gs = robot->FirstChildElement("group_state"); gs;
       gs = gs->NextSiblingElement("group_state")) {
    const char* name = gs->Attribute("name");
    if (!name) throw Error(path + ": <group_state> without a name (line " +
                           std::to_string(gs->GetLineNum()) + ")");
    VectorX q = neutral(model);
    for (const auto* je = gs->FirstChildElement("joint"); je;
         je = je->NextSiblingElement("joint")) {
      const char* jname = je->Attribute("name");
      const char* value = je->Attribute("value");
      const std::string where = path + ": group_state '" + name + "', line " +
                                std::to_string(je->GetLineNum());
      if (!jname || !value) throw Error(where + ": <joint> needs name and value");
      if (!model.existJoint(jname)) {
        if (warnings)
          warnings->push_back(where + ": joint '" + std::string(jname) +
                              "' is not in the model, skipped");
        continue;
      }
      const JointModel& jm = model.joints[model.getJointId(jname)];
      const std::vector<double> vals = parseValues(value, where);
      const auto n = static_cast<int>(vals.size());
      auto qj = q.segment(jm.idx_q, jm.nq);
      if (jm.type == JointType::RevoluteUnbounded && n == 1) {
        qj << std::cos(vals[0]), std::sin(vals[0]);
      } else if (jm.type == JointType::Planar && n == 3) {
        qj << vals[0], vals[1], std::cos(vals[2]), std::sin(vals[2]);
      } else if (n == jm.nq) {
        for (int k = 0; k < n; ++k) qj[k] = vals[static_cast<std::size_t>(k)];
      } else {
        throw Error(where + ": joint '" + std::string(jname) + "' (" + jointTypeName(jm.type) +
                    ", nq " + std::to_string(jm.nq) + ") given " + std::to_string(n) + " values");
      }
    }
    normalize(model, q);
    out[name] = q;
  }
  return out;
}

VectorX srdfPosture(const Model& model, const std::string& path, const std::string& name,
                    std::vector<std::string>* warnings) {
  const auto postures = loadSrdfPostures(model, path, warnings);
  const auto it = postures.find(name);
  if (it != postures.end()) return it->second;
  std::string known;
  for (const auto& [k, v] : postures) known += (known.empty() ? "" : ", ") + k;
  throw Error(path + ": no posture named '" + name + "' (postures: " + known + ")");
}

}  // namespace mcop
