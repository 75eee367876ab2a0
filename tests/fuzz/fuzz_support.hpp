#pragma once
// What the fuzz targets share: the source tree's folders, and the rule that a loader fed anything
// either succeeds or throws mcop::Error (a clear message) — any other exception escapes the target,
// and libFuzzer reports it as a crash, as it does sanitizer findings.
#include <cstddef>
#include <cstdint>
#include <string>

namespace fuzz {

inline std::string sourceDir() { return MCOP_SOURCE_DIR; }
inline std::string text(const uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace fuzz
