// `sandbox inspect`: the dynamics of any URDF at a state, as a table or as JSON.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "mcop/algorithms/aba.hpp"
#include "mcop/algorithms/com.hpp"
#include "mcop/algorithms/crba.hpp"
#include "mcop/algorithms/energy.hpp"
#include "mcop/algorithms/rnea.hpp"
#include "mcop/contact/contact_dynamics.hpp"
#include "mcop/error.hpp"
#include "mcop/multibody/configuration.hpp"
#include "mcop/multibody/srdf.hpp"
#include "mcop/multibody/urdf.hpp"

namespace sandbox {

namespace {

using nlohmann::json;

json toJson(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) a.push_back(v[k]);
  return a;
}
json toJson(const Eigen::MatrixXd& M) {
  json a = json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) a.push_back(toJson(Eigen::VectorXd(M.row(r))));
  return a;
}

void printVector(std::ostream& os, const std::string& name, const Eigen::VectorXd& v) {
  os << std::left << std::setw(18) << name << std::right;
  for (Eigen::Index k = 0; k < v.size(); ++k) os << ' ' << std::setw(11) << std::setprecision(5) << v[k];
  os << '\n';
}

// A posture name is a word that does not read as a number ("nan", "Inf", "1e3" are numbers).
bool isPostureName(const std::string& text) {
  if (text.empty() || text.find(',') != std::string::npos) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  if (end != text.c_str() && *end == '\0') return false;
  return std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_';
}

struct State {
  Eigen::VectorXd q, v, tau;
};

State readState(const mcop::Model& model, const Args& args, const std::string& urdf,
                std::vector<std::string>& warnings) {
  State s;
  const auto qArg = args.value("--q");
  if (!qArg) {
    s.q = mcop::neutral(model);
  } else if (isPostureName(*qArg)) {
    auto srdf = args.value("--srdf");
    if (!srdf) {
      // A same-named SRDF beside the URDF is used when --srdf is omitted.
      std::filesystem::path guess = std::filesystem::path(urdf).replace_extension(".srdf");
      std::error_code ec;
      if (!std::filesystem::exists(guess, ec))
        throw UsageError("--q " + *qArg + " names a posture: give the SRDF with --srdf FILE");
      srdf = guess.string();
    }
    s.q = mcop::srdfPosture(model, *srdf, *qArg, &warnings);
  } else {
    s.q = parseVector(*qArg, "--q");
  }
  try {
    mcop::checkConfiguration(model, s.q, 1e-6);
  } catch (const mcop::Error& e) {
    throw UsageError(std::string("--q: ") + e.what());
  }
  const auto vArg = args.value("--v");
  s.v = vArg ? parseVector(*vArg, "--v") : Eigen::VectorXd::Zero(model.nv);
  const auto tArg = args.value("--tau");
  s.tau = tArg ? parseVector(*tArg, "--tau") : Eigen::VectorXd::Zero(model.nv);
  try {
    mcop::checkTangent(model, s.v, "--v");
    mcop::checkTangent(model, s.tau, "--tau");
  } catch (const mcop::Error& e) {
    throw UsageError(e.what());
  }
  return s;
}

int inspect(const Args& args) {
  const auto urdf = args.value("--urdf");
  if (!urdf) throw UsageError("inspect needs --urdf FILE");
  mcop::UrdfOptions opt;
  opt.root = mcop::parseRootJoint(args.value("--root").value_or("fixed"));

  for (const std::string& p : args.values("--package"))
    for (const auto& [k, v] : mcop::parsePackageDirs(p)) opt.packages[k] = v;
  std::vector<std::string> warnings;
  const mcop::Model model = mcop::buildModelFromUrdf(*urdf, opt, &warnings);
  const State s = readState(model, args, *urdf, warnings);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << '\n';

  // --contacts FRAME[:3d|6d|planar],… (default 3d; planar for a planar root).
  std::vector<mcop::RigidContact> contacts;
  if (const auto cArg = args.value("--contacts")) {
    std::stringstream ss(*cArg);
    std::string item;
    while (std::getline(ss, item, ',')) {
      if (item.empty()) throw UsageError("--contacts: empty contact name");
      const auto colon = item.find(':');
      const std::string frame = item.substr(0, colon);
      const mcop::ContactType type =
          colon != std::string::npos ? mcop::parseContactType(item.substr(colon + 1))
          : opt.root == mcop::RootJoint::Planar ? mcop::ContactType::Planar
                                                : mcop::ContactType::Point3D;
      contacts.push_back(mcop::makeContact(model, frame, type));
    }
  }

  mcop::Data data(model);
  const Eigen::MatrixXd M = mcop::crba(model, data, s.q);
  const Eigen::VectorXd nle = mcop::nonLinearEffects(model, data, s.q, s.v);
  const Eigen::VectorXd g = mcop::computeGeneralizedGravity(model, data, s.q);
  const Eigen::VectorXd ddq = mcop::aba(model, data, s.q, s.v, s.tau);
  const Eigen::Vector3d com = mcop::centerOfMass(model, data, s.q);
  const double T = mcop::computeKineticEnergy(model, data, s.q, s.v);
  const double V = mcop::computePotentialEnergy(model, data, s.q);
  mcop::ContactData cdata(model, contacts);
  if (!contacts.empty()) {
    if (mcop::contactDynamics(model, data, contacts, cdata, s.q, s.v, s.tau) !=
        mcop::ContactStatus::Ok)
      throw UsageError("--contacts: the contact Jacobian is rank deficient at this state "
                       "(contacts constrain the same motion twice); remove a contact");
  }

  // which root was used, and why, on stderr (stdout stays the table or the JSON alone); once the
  // input is known good, so that an error message stays the first line
  if (args.value("--root"))
    std::cerr << "root: " << mcop::rootJointName(opt.root) << " (--root)\n";
  else
    std::cerr << "root: fixed (the default: the URDF's first link is welded to the world; "
                 "--root planar or --root free gives it a floating base)\n";
  if (args.has("--json")) {
    json out;
    out["nq"] = model.nq;
    out["nv"] = model.nv;
    out["mass"] = data.mass;
    out["root"] = mcop::rootJointName(opt.root);
    out["joints"] = model.dofJointNames();
    out["q"] = toJson(s.q);
    out["v"] = toJson(s.v);
    out["tau"] = toJson(s.tau);
    out["M"] = toJson(M);
    out["nle"] = toJson(nle);
    out["gravity"] = toJson(g);
    out["aba"] = toJson(ddq);
    out["com"] = toJson(Eigen::VectorXd(com));
    out["kinetic_energy"] = T;
    out["potential_energy"] = V;
    if (!contacts.empty()) {
      out["contact_aba"] = toJson(cdata.ddq);
      json forces = json::object();
      for (std::size_t c = 0; c < contacts.size(); ++c)
        forces[contacts[c].frameName] =
            toJson(Eigen::VectorXd(cdata.lambda.segment(cdata.rowOffset[c], contacts[c].dim())));
      out["forces"] = forces;
    }
    std::cout << out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    return 0;
  }
  std::ostream& os = std::cout;
  os << "model " << model.name << " (" << *urdf << "), root " << mcop::rootJointName(opt.root)
     << ": nq " << model.nq << ", nv " << model.nv << ", mass " << data.mass << " kg\n\n";
  os << std::left << std::setw(22) << "joint" << std::setw(12) << "type" << std::setw(8) << "idx_q"
     << std::setw(8) << "idx_v" << "q\n";
  for (int i = 1; i < model.njoints; ++i) {
    const mcop::JointModel& jm = model.joints[i];
    os << std::left << std::setw(22) << model.names[i] << std::setw(12)
       << mcop::jointTypeName(jm.type) << std::setw(8) << jm.idx_q << std::setw(8) << jm.idx_v;
    for (int k = 0; k < jm.nq; ++k) os << std::setprecision(6) << s.q[jm.idx_q + k] << ' ';
    os << '\n';
  }
  os << std::right << '\n';
  printVector(os, "v", s.v);
  printVector(os, "tau", s.tau);
  printVector(os, "h(q,v)", nle);
  printVector(os, "g(q)", g);
  printVector(os, "aba (dv)", ddq);
  os << "\nM(q) (" << model.nv << " x " << model.nv << ")\n";
  for (Eigen::Index r = 0; r < M.rows(); ++r) printVector(os, "", M.row(r).transpose());
  os << "\ncentre of mass   " << com.transpose() << "\nkinetic energy   " << T
     << " J\npotential energy " << V << " J\n";
  if (!contacts.empty()) {
    os << '\n';
    printVector(os, "contact v̇", cdata.ddq);
    for (std::size_t c = 0; c < contacts.size(); ++c)
      printVector(os, "λ " + contacts[c].frameName + " (" + mcop::contactTypeName(contacts[c].type) + ")",
                  cdata.lambda.segment(cdata.rowOffset[c], contacts[c].dim()));
  }
  return 0;
}

}  // namespace

int runInspect(int argc, char** argv) {
  try {
    const Args args(argc, argv, 2, {"--urdf", "--root", "--srdf", "--q", "--v", "--tau", "--package", "--contacts"},
                    {"--json"});
    return inspect(args);
  } catch (const UsageError& e) {
    std::cerr << "sandbox inspect: " << e.what() << '\n';
    return 2;
  } catch (const mcop::Error& e) {
    std::cerr << "sandbox inspect: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sandbox inspect: unexpected error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace sandbox
