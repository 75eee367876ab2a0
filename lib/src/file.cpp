#include "mcop/file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mcop/error.hpp"

namespace mcop {

std::string readRegularFile(const std::string& path, std::size_t maxBytes, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw Error(path + ": cannot read the " + what + " (no such file)");
  if (!fs::is_regular_file(status)) throw Error(path + ": the " + what + " is not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw Error(path + ": cannot read the " + what);
  if (size > maxBytes)
    throw Error(path + ": " + std::to_string(size) + " bytes, more than the " + std::to_string(maxBytes) +
                " a " + what + " may have");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the " + what);
  std::string out;
  out.resize(static_cast<std::size_t>(size));
  in.read(out.data(), static_cast<std::streamsize>(size));
  out.resize(static_cast<std::size_t>(in.gcount()));
  return out;
}

}  // namespace mcop
