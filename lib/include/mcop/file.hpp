#pragma once
/// \file file.hpp
/// Reading the files mcop loads (URDF, SRDF, problem, lesson, mesh) with two guards: only a
/// regular file (not a device, a FIFO or a folder: /dev/zero would otherwise be read for ever)
/// and at most a stated size. The limits are documented in the README ("Limits of what is read").
#include <cstddef>
#include <string>

namespace mcop {

/// Largest files read: URDF and SRDF 16 MiB, problem and lesson files 4 MiB, meshes 64 MiB.
inline constexpr std::size_t kMaxRobotFileBytes = std::size_t(16) << 20;
inline constexpr std::size_t kMaxTextFileBytes = std::size_t(4) << 20;
inline constexpr std::size_t kMaxMeshFileBytes = std::size_t(64) << 20;

/// The whole file; throws mcop::Error "PATH: not a regular file" / "PATH: N bytes, more than the
/// M a WHAT may have" / "PATH: cannot read".
std::string readRegularFile(const std::string& path, std::size_t maxBytes, const std::string& what);

}  // namespace mcop
