#include "mcop/multibody/urdf.hpp"
#include "mcop/file.hpp"

#include <console_bridge/console.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "mcop/error.hpp"

namespace mcop {

RootJoint parseRootJoint(const std::string& name) {
  if (name == "fixed") return RootJoint::Fixed;
  if (name == "planar") return RootJoint::Planar;
  if (name == "free" || name == "freeflyer" || name == "floating") return RootJoint::Free;
  throw Error("unknown root joint '" + name + "' (expected fixed, planar or free)");
}

const char* rootJointName(RootJoint r) {
  switch (r) {
    case RootJoint::Fixed: return "fixed";
    case RootJoint::Planar: return "planar";
    case RootJoint::Free: return "free";
  }
  return "?";
}

std::map<std::string, std::string> parsePackageDirs(const std::string& spec) {
  std::map<std::string, std::string> out;
  std::string item;
  std::stringstream ss(spec);
  while (std::getline(ss, item, ':')) {
    std::stringstream s2(item);
    std::string entry;
    while (std::getline(s2, entry, ';')) {
      if (entry.empty()) continue;
      const auto eq = entry.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == entry.size())
        throw Error("malformed package mapping '" + entry + "' (expected NAME=DIR)");
      out[entry.substr(0, eq)] = entry.substr(eq + 1);
    }
  }
  return out;
}

namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Collects urdfdom's console messages so that errors can be reported with the file name.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};
std::mutex g_urdf_mutex;  // console_bridge's handler is global

SE3 toSE3(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                pose.rotation.z);
  return SE3(quat.normalized().toRotationMatrix(),
             Vector3(pose.position.x, pose.position.y, pose.position.z));
}

struct Builder {
  Model model;
  UrdfOptions options;
  std::string source;
  fs::path baseDir;
  std::vector<std::string>* warnings;
  RootJoint root;
  std::set<std::string> unmappedPackages;

  void warn(const std::string& w) {
    if (warnings) warnings->push_back(w);
  }
  [[noreturn]] void fail(const std::string& element, const std::string& reason) const {
    throw Error(source + ": " + element + ": " + reason);
  }

  Inertia linkInertia(const urdf::Link& link) {
    if (!link.inertial) return Inertia();
    const urdf::Inertial& in = *link.inertial;
    if (!std::isfinite(in.mass) || in.mass < 0.0)
      fail("link '" + link.name + "'", "mass must be finite and non-negative");
    Matrix3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite()) fail("link '" + link.name + "'", "inertia is not finite");
    // A rigid body's rotational inertia is positive semi-definite and its principal moments obey
    // the triangle inequality (I1 + I2 ≥ I3): no mass distribution gives anything else.
    {
      const Eigen::SelfAdjointEigenSolver<Matrix3> es(I, Eigen::EigenvaluesOnly);
      const Vector3 l = es.eigenvalues();  // ascending
      const double tol = 1e-6 * std::max(1e-9, l.cwiseAbs().maxCoeff());
      const auto moments = [&] {
        std::ostringstream os;
        os << l[0] << ", " << l[1] << ", " << l[2];
        return os.str();
      };
      if (l[0] < -tol)
        fail("link '" + link.name + "'", "the inertia is not positive semi-definite (principal moments " + moments() + ")");
      // Published robots carry small violations (rounded CAD values, dummy links with a token
      // inertia): those are warned about; a violation of more than 10 % on a body whose largest
      // moment is at least 1e-4 kg·m² is refused.
      const double excess = l[2] - (l[0] + l[1]);
      if (excess > tol) {
        const std::string msg = "the principal moments " + moments() +
                                " violate the triangle inequality I1 + I2 ≥ I3 (no rigid body has them)";
        if (excess > 0.1 * l[2] && l[2] >= 1e-4) fail("link '" + link.name + "'", msg);
        warn(source + ": link '" + link.name + "': " + msg);
      }
    }
    const SE3 origin = toSE3(in.origin);
    return Inertia(in.mass, origin.p, origin.R * I * origin.R.transpose());
  }

  std::string resolveMesh(const std::string& uri, const std::string& where) {
    fs::path p;
    const std::string pkg = "package://", file = "file://";
    if (uri.rfind(pkg, 0) == 0) {
      const std::string rest = uri.substr(pkg.size());
      const auto slash = rest.find('/');
      const std::string name = rest.substr(0, slash);
      const auto it = options.packages.find(name);
      if (it == options.packages.end()) {
        // One warning per package, not per mesh.
        if (unmappedPackages.insert(name).second)
          warn(where + ": mesh '" + uri + "': no directory given for package '" + name +
               "' (map it with " + name + "=DIR); its meshes show as placeholders");
        return "";
      }
      p = fs::path(it->second) / (slash == std::string::npos ? "" : rest.substr(slash + 1));
    } else if (uri.rfind(file, 0) == 0) {
      p = uri.substr(file.size());
    } else {
      p = fs::path(uri);
      if (p.is_relative()) p = baseDir / p;
    }
    std::error_code ec;
    if (!fs::exists(p, ec)) {
      warn(where + ": mesh '" + uri + "' not found at '" + p.string() +
           "'; the viewer shows a placeholder");
      return "";
    }
    return fs::absolute(p, ec).lexically_normal().string();
  }

  void addGeometry(std::vector<GeometryObject>& out, const urdf::Geometry* geom,
                   const urdf::Pose& origin, const urdf::Material* material,
                   const std::string& link, int parentJoint, int parentFrame,
                   const SE3& linkPlacement, std::size_t index, const char* kind) {
    if (!geom) return;
    GeometryObject g;
    g.name = link + "_" + kind + "_" + std::to_string(index);
    g.link = link;
    g.parentJoint = parentJoint;
    g.parentFrame = parentFrame;
    g.placement = linkPlacement * toSE3(origin);
    switch (geom->type) {
      case urdf::Geometry::BOX: {
        const auto* b = static_cast<const urdf::Box*>(geom);
        g.shape = GeometryObject::Shape::Box;
        g.size = Vector3(b->dim.x, b->dim.y, b->dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto* c = static_cast<const urdf::Cylinder*>(geom);
        g.shape = GeometryObject::Shape::Cylinder;
        g.size = Vector3(c->radius, c->length, 0.0);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto* s = static_cast<const urdf::Sphere*>(geom);
        g.shape = GeometryObject::Shape::Sphere;
        g.size = Vector3(s->radius, 0.0, 0.0);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto* m = static_cast<const urdf::Mesh*>(geom);
        g.shape = GeometryObject::Shape::Mesh;
        g.size = Vector3(m->scale.x, m->scale.y, m->scale.z);
        g.meshUri = m->filename;
        g.meshPath = resolveMesh(m->filename, "link '" + link + "'");
        break;
      }
    }
    if (material)
      g.rgba = Vector4(material->color.r, material->color.g, material->color.b, material->color.a);
    out.push_back(g);
  }

  // Link `link` is carried by joint `parent` at `placement` (in that joint's frame).
  void addLink(const urdf::Link& link, int parent, const SE3& placement, int parentFrame) {
    Frame bf;
    bf.name = link.name;
    bf.type = FrameType::Body;
    bf.parentJoint = parent;
    bf.parentFrame = parentFrame;
    bf.placement = placement;
    const int frameId = model.addFrame(bf);
    const Inertia I = linkInertia(link);
    // Links welded to the world (fixed root) count in no mass, as in Pinocchio.
    if (parent > 0 && I.mass > 0.0) model.appendBodyToJoint(parent, I, placement);
    for (std::size_t k = 0; k < link.visual_array.size(); ++k) {
      const auto& vis = link.visual_array[k];
      if (vis)
        addGeometry(model.visuals, vis->geometry.get(), vis->origin, vis->material.get(), link.name,
                    parent, frameId, placement, k, "visual");
    }
    for (std::size_t k = 0; k < link.collision_array.size(); ++k) {
      const auto& col = link.collision_array[k];
      if (col)
        addGeometry(model.collisions, col->geometry.get(), col->origin, nullptr, link.name, parent,
                    frameId, placement, k, "collision");
    }
    for (const auto& joint : link.child_joints) {
      const auto child = std::find_if(link.child_links.begin(), link.child_links.end(),
                                      [&](const auto& l) { return l->name == joint->child_link_name; });
      if (child == link.child_links.end())
        fail("joint '" + joint->name + "'", "child link '" + joint->child_link_name + "' missing");
      addJoint(*joint, **child, parent, placement, frameId);
    }
  }

  void addJoint(const urdf::Joint& j, const urdf::Link& child, int parent, const SE3& linkPlacement,
                int parentFrame) {
    const std::string where = "joint '" + j.name + "'";
    const SE3 placement = linkPlacement * toSE3(j.parent_to_joint_origin_transform);
    const Vector3 axis(j.axis.x, j.axis.y, j.axis.z);
    if (j.type == urdf::Joint::FIXED) {
      Frame ff;
      ff.name = j.name;
      ff.type = FrameType::FixedJoint;
      ff.parentJoint = parent;
      ff.parentFrame = parentFrame;
      ff.placement = placement;
      const int fid = model.addFrame(ff);
      addLink(child, parent, placement, fid);
      return;
    }
    JointType type;
    switch (j.type) {
      case urdf::Joint::REVOLUTE: type = JointType::Revolute; break;
      case urdf::Joint::CONTINUOUS: type = JointType::RevoluteUnbounded; break;
      case urdf::Joint::PRISMATIC: type = JointType::Prismatic; break;
      case urdf::Joint::FLOATING:
        fail(where, "unsupported joint type 'floating' inside the tree (a free root is chosen "
                    "with the root option)");
      case urdf::Joint::PLANAR:
        fail(where, "unsupported joint type 'planar' inside the tree (a planar root is chosen "
                    "with the root option)");
      default: fail(where, "unknown joint type");
    }
    if (!axis.allFinite() || axis.norm() < 1e-12) fail(where, "joint axis is zero or not finite");
    if (j.mimic) warn(source + ": " + where + ": mimic ignored, the joint is independent");
    const JointModel jm = JointModel::make(type, axis);
    VectorX lo(jm.nq), hi(jm.nq), vel(jm.nv), eff(jm.nv);
    if (type == JointType::RevoluteUnbounded) {
      lo.setConstant(-1.0);
      hi.setConstant(1.0);
    } else {
      lo.setConstant(-kInf);
      hi.setConstant(kInf);
    }
    vel.setConstant(kInf);
    eff.setConstant(kInf);
    if (j.limits) {
      if (type != JointType::RevoluteUnbounded) {
        if (j.limits->lower > j.limits->upper)
          fail(where, "lower limit " + std::to_string(j.limits->lower) + " above upper limit " +
                          std::to_string(j.limits->upper));
        if (!(j.limits->lower == 0.0 && j.limits->upper == 0.0)) {
          lo[0] = j.limits->lower;
          hi[0] = j.limits->upper;
        }
      }
      if (j.limits->velocity > 0.0) vel[0] = j.limits->velocity;
      if (j.limits->effort > 0.0) eff[0] = j.limits->effort;
    }
    const int id = model.addJoint(parent, jm, placement, j.name, lo, hi, vel, eff);
    Frame jf;
    jf.name = j.name;
    jf.type = FrameType::Joint;
    jf.parentJoint = id;
    jf.parentFrame = parentFrame;
    const int fid = model.addFrame(jf);
    addLink(child, id, SE3(), fid);
  }
};

}  // namespace

// Before any XML parser sees the text: a linear scan that bounds what would make parsing slow or
// deep (tinyxml2 checks each attribute against the element's others, so one element with 50 000
// attributes took 12 s; elements nested thousands deep recurse). Counts tags and, inside each
// tag, the attributes (an '=' outside quotes), and the nesting of elements.
void checkXmlShape(const std::string& xml, const std::string& source) {
  std::size_t elements = 0, depth = 0, maxDepth = 0;
  for (std::size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] != '<') continue;
    if (xml.compare(i, 4, "<!--") == 0) {  // a comment
      const auto end = xml.find("-->", i + 4);
      if (end == std::string::npos) break;
      i = end + 2;
      continue;
    }
    if (i + 1 < xml.size() && (xml[i + 1] == '?' || xml[i + 1] == '!')) continue;
    const bool closing = i + 1 < xml.size() && xml[i + 1] == '/';
    std::size_t attributes = 0;
    char quote = 0;
    std::size_t j = i + 1;
    for (; j < xml.size(); ++j) {
      const char c = xml[j];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '=') {
        ++attributes;
      } else if (c == '>') {
        break;
      }
    }
    if (attributes > kMaxXmlAttributes)
      throw Error(source + ": an element has " + std::to_string(attributes) + " attributes; at most " +
                  std::to_string(kMaxXmlAttributes) + " are read");
    const bool selfClosing = j < xml.size() && j > 0 && xml[j - 1] == '/';
    if (closing) {
      if (depth > 0) --depth;
    } else {
      if (++elements > kMaxXmlElements)
        throw Error(source + ": more than " + std::to_string(kMaxXmlElements) + " XML elements");
      if (!selfClosing && ++depth > kMaxXmlDepth)
        throw Error(source + ": elements nested more than " + std::to_string(kMaxXmlDepth) + " deep");
      maxDepth = std::max(maxDepth, depth);
    }
    i = j;
  }
}

namespace {

// The kinematic tree the <link>s and <joint>s of <robot> describe, checked before urdfdom builds
// it: urdfdom refuses a link with two parents, a joint naming a missing link, two roots or a
// cycle too, but leaks the half-built tree (its links and joints hold each other by shared_ptr)
// when it does — the fuzzer found it (tests/fuzz). Linear in the number of elements.
void checkTree(const tinyxml2::XMLElement* robot, const std::string& source) {
  std::map<std::string, int> links;  // name → line
  std::map<std::string, std::string> parentOf;  // child link → parent link
  std::map<std::string, std::string> jointOf;   // child link → its joint
  std::set<std::string> joints;
  const auto at = [&](const tinyxml2::XMLElement* e) { return source + ": line " + std::to_string(e->GetLineNum()) + ": "; };
  for (const auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (!name) throw Error(at(e) + "invalid URDF: a <link> without a name");
    if (!links.emplace(name, e->GetLineNum()).second)
      throw Error(at(e) + "invalid URDF: two links named '" + name + "'");
  }
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (!name) throw Error(at(e) + "invalid URDF: a <joint> without a name");
    const std::string j = name;
    if (!joints.insert(j).second) throw Error(at(e) + "invalid URDF: two joints named '" + j + "'");
    const auto* pe = e->FirstChildElement("parent");
    const auto* ce = e->FirstChildElement("child");
    const char* parent = pe ? pe->Attribute("link") : nullptr;
    const char* child = ce ? ce->Attribute("link") : nullptr;
    if (!parent || !child)
      throw Error(at(e) + "invalid URDF: joint '" + j + "' needs <parent link=…/> and <child link=…/>");
    for (const char* l : {parent, child})
      if (!links.count(l)) throw Error(at(e) + "invalid URDF: joint '" + j + "' names no link '" + l + "'");
    if (std::string(parent) == child)
      throw Error(at(e) + "invalid URDF: joint '" + j + "' joins link '" + child + "' to itself");
    if (!jointOf.emplace(child, j).second)
      throw Error(at(e) + "invalid URDF: link '" + std::string(child) + "' is the child of two joints, '" +
                  jointOf[child] + "' and '" + j + "' (a URDF is a tree; close loops with robot.loops)");
    parentOf[child] = parent;
  }
  // Every link climbs to the root without meeting itself: one root, no cycle.
  std::map<std::string, int> state;  // 1: on the current climb, 2: known to reach the root
  std::string root;
  for (const auto& entry : links) {
    std::vector<std::string> climb;
    std::string l = entry.first;
    while (state[l] == 0) {
      state[l] = 1;
      climb.push_back(l);
      const auto it = parentOf.find(l);
      if (it == parentOf.end()) {  // a root
        if (!root.empty() && root != l)
          throw Error(source + ": invalid URDF: two root links, '" + root + "' and '" + l +
                      "' (every link but one must be the child of a joint)");
        root = l;
        state[l] = 2;
        break;
      }
      l = it->second;
    }
    if (state[l] == 1) throw Error(source + ": invalid URDF: the joints form a cycle through link '" + l + "'");
    for (const auto& c : climb) state[c] = 2;
  }
}

// urdfdom silently reads some malformed numbers (e.g. "nan" masses become 0): check every
// numeric attribute ourselves first, naming the element, its line and the enclosing link/joint.
void validateNumbers(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error(source + ": invalid URDF: not well-formed XML: " +
                std::string(doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
  static const std::vector<std::pair<std::string, std::vector<std::string>>> numeric = {
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"origin", {"xyz", "rpy"}},
      {"axis", {"xyz"}},
      {"limit", {"lower", "upper", "effort", "velocity"}},
      {"box", {"size"}},
      {"cylinder", {"radius", "length"}},
      {"sphere", {"radius"}},
      {"mesh", {"scale"}}};
  std::vector<std::pair<const tinyxml2::XMLElement*, std::string>> stack;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw Error(source + ": invalid URDF: no <robot> element");
  checkTree(robot, source);
  stack.push_back({robot, ""});
  std::size_t counted = 0;
  while (!stack.empty()) {
    auto [el, owner] = stack.back();
    stack.pop_back();
    const std::string tag = el->Name();
    if ((tag == "link" || tag == "joint") && ++counted > 2 * kMaxBodies + 2)
      throw Error(source + ": more than " + std::to_string(kMaxBodies) +
                  " links or joints; a model has at most " + std::to_string(kMaxBodies) + " bodies");
    if ((tag == "link" || tag == "joint") && el->Attribute("name"))
      owner = tag + " '" + el->Attribute("name") + "'";
    for (const auto& [name, attrs] : numeric) {
      if (tag != name) continue;
      for (const std::string& a : attrs) {
        const char* text = el->Attribute(a.c_str());
        if (!text) continue;
        std::istringstream ss(text);
        std::string tok;
        while (ss >> tok) {
          char* end = nullptr;
          const double x = std::strtod(tok.c_str(), &end);
          if (end == tok.c_str() || *end != '\0' || !std::isfinite(x))
            throw Error(source + ": line " + std::to_string(el->GetLineNum()) + ": " +
                        (owner.empty() ? "" : owner + ": ") + "<" + tag + " " + a + "=\"" +
                        text + "\">: '" + tok + "' is not a finite number");
        }
      }
    }
    for (const auto* c = el->FirstChildElement(); c; c = c->NextSiblingElement())
      stack.push_back({c, owner});
  }
}

}  // namespace

Model buildModelFromUrdfString(const std::string& xml, const UrdfOptions& options,
                               std::vector<std::string>* warnings, const std::string& sourceName,
                               const std::string& baseDir) {
  checkXmlShape(xml, sourceName);
  validateNumbers(xml, sourceName);
  urdf::ModelInterfaceSharedPtr urdf;
  std::vector<std::string> messages;
  {
    std::lock_guard<std::mutex> lock(g_urdf_mutex);
    CollectingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      urdf = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.messages.push_back(e.what());
      urdf.reset();
    }
    console_bridge::restorePreviousOutputHandler();
    messages = handler.messages;
  }
  if (!urdf) {
    std::string reason = messages.empty() ? "urdfdom could not parse it" : messages.front();
    for (std::size_t k = 1; k < messages.size(); ++k) reason += "; " + messages[k];
    throw Error(sourceName + ": invalid URDF: " + reason);
  }
  const urdf::LinkConstSharedPtr rootLink = urdf->getRoot();
  if (!rootLink) throw Error(sourceName + ": invalid URDF: no root link");

  Builder b;
  b.options = options;
  if (options.packagesFromEnvironment) {
    if (const char* env = std::getenv("MCOP_PACKAGE_DIRS")) {
      for (const auto& [k, v] : parsePackageDirs(env)) b.options.packages.emplace(k, v);
    }
  }
  b.source = sourceName;
  b.baseDir = baseDir;
  b.warnings = warnings;
  b.root = options.root;
  b.model.name = urdf->getName();

  int parent = 0;
  int parentFrame = 0;
  if (options.root != RootJoint::Fixed) {
    const bool planar = options.root == RootJoint::Planar;
    const JointModel jm = JointModel::make(planar ? JointType::Planar : JointType::FreeFlyer);
    VectorX lo(jm.nq), hi(jm.nq), vel(jm.nv), eff(jm.nv);
    lo.setConstant(-kInf);
    hi.setConstant(kInf);
    lo.tail(planar ? 2 : 4).setConstant(-1.0);
    hi.tail(planar ? 2 : 4).setConstant(1.0);
    vel.setConstant(kInf);
    eff.setConstant(kInf);
    parent = b.model.addJoint(0, jm, SE3(), "root_joint", lo, hi, vel, eff);
    Frame jf;
    jf.name = "root_joint";
    jf.type = FrameType::Joint;
    jf.parentJoint = parent;
    parentFrame = b.model.addFrame(jf);
  }
  b.addLink(*rootLink, parent, SE3(), parentFrame);
  // A joint that moves nothing with mass has no dynamics (ABA would divide by a zero inertia).
  const Model& m = b.model;
  std::vector<double> subtree(static_cast<std::size_t>(m.njoints), 0.0);
  for (int j = m.njoints - 1; j >= 1; --j) {
    subtree[static_cast<std::size_t>(j)] += m.inertias[static_cast<std::size_t>(j)].mass;
    subtree[static_cast<std::size_t>(m.parents[static_cast<std::size_t>(j)])] += subtree[static_cast<std::size_t>(j)];
  }
  for (int j = 1; j < m.njoints; ++j)
    if (!(subtree[static_cast<std::size_t>(j)] > 0.0)) {
      std::string link;
      for (const auto& f : m.frames)
        if (f.type == FrameType::Body && f.parentJoint == j && link.empty()) link = f.name;
      throw Error(sourceName + ": joint '" + m.names[static_cast<std::size_t>(j)] + "' moves link '" + link +
                  "', but neither it nor anything it carries has mass: give it an <inertial> with a "
                  "positive mass");
    }
  return b.model;
}

Model buildModelFromUrdf(const std::string& path, const UrdfOptions& options,
                         std::vector<std::string>* warnings) {
  const std::string xml = readRegularFile(path, kMaxRobotFileBytes, "URDF file");
  const fs::path p(path);
  return buildModelFromUrdfString(xml, options, warnings, path,
                                  p.has_parent_path() ? p.parent_path().string() : ".");
}

}  // namespace mcop
