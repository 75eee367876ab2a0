#pragma once
/// \file urdf.hpp
/// Build a Model from a URDF file (parsed with urdfdom).
#include <map>
#include <string>
#include <vector>

#include "mcop/multibody/model.hpp"

namespace mcop {

/// The root joint that attaches the URDF's root link to the world.
enum class RootJoint { Fixed, Planar, Free };
/// "fixed" | "planar" | "free"; throws mcop::Error otherwise.
RootJoint parseRootJoint(const std::string& name);
const char* rootJointName(RootJoint r);

struct UrdfOptions {
  RootJoint root = RootJoint::Fixed;
  /// package://NAME/rest resolves to packages[NAME]/rest.
  std::map<std::string, std::string> packages;
  /// Also read NAME=DIR mappings from the environment variable MCOP_PACKAGE_DIRS
  /// (entries separated by ':' or ';'); explicit `packages` win.
  bool packagesFromEnvironment = true;
};

/// Parse "NAME=DIR[:NAME=DIR…]" (':' or ';' separated). Throws mcop::Error on a malformed entry.
std::map<std::string, std::string> parsePackageDirs(const std::string& spec);

/// Limits of what is read (README, "Limits of what is read"): bodies (links with their joints),
/// XML elements, attributes on one element, element nesting. Checked by a linear scan before any
/// XML parser runs, so the time to refuse grows with the file's length only.
inline constexpr std::size_t kMaxBodies = 1000;
inline constexpr std::size_t kMaxXmlElements = 200000;
inline constexpr std::size_t kMaxXmlAttributes = 256;
inline constexpr std::size_t kMaxXmlDepth = 64;
/// Throws mcop::Error (naming `source` and the limit) when the XML text exceeds one of them.
void checkXmlShape(const std::string& xml, const std::string& source);

/// Load a URDF. Joint order: depth-first through the tree, children in urdfdom's order
/// (alphabetical by joint name). The free / planar root joint is named "root_joint". Fixed
/// joints merge their child's inertia into the parent body and keep the link as a frame. A
/// fixed root's link is welded to the world (no mass). Throws mcop::Error naming the file, the
/// element and the reason for malformed files or unsupported joint types. Unresolvable meshes
/// are warnings (appended to `warnings` when given).
Model buildModelFromUrdf(const std::string& path, const UrdfOptions& options = {},
                         std::vector<std::string>* warnings = nullptr);
/// Same from an XML string; `baseDir` resolves relative mesh paths, `sourceName` names the
/// source in error messages.
Model buildModelFromUrdfString(const std::string& xml, const UrdfOptions& options = {},
                               std::vector<std::string>* warnings = nullptr,
                               const std::string& sourceName = "<urdf string>",
                               const std::string& baseDir = ".");

}  // namespace mcop
