#include "cli.hpp"

#include <atomic>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sandbox {

Args::Args(int argc, char** argv, int first, const std::vector<std::string>& valueFlags,
           const std::vector<std::string>& boolFlags) {
  auto in = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    std::string val;
    bool inlineValue = false;
    if (const auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      val = a.substr(eq + 1);
      a = a.substr(0, eq);
      inlineValue = true;
    }
    if (in(boolFlags, a)) {
      if (inlineValue) throw UsageError("option " + a + " takes no value");
      values_.emplace(a, "");
    } else if (in(valueFlags, a)) {
      if (!inlineValue) {
        if (i + 1 >= argc) throw UsageError("option " + a + " needs a value");
        val = argv[++i];
      }
      values_.emplace(a, val);
    } else {
      throw UsageError("unknown argument '" + a + "'");
    }
  }
}

std::optional<std::string> Args::value(const std::string& flag) const {
  if (values_.count(flag) > 1) throw UsageError("option " + flag + " given more than once");
  const auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

bool Args::has(const std::string& flag) const { return values_.count(flag) > 0; }

std::vector<std::string> Args::values(const std::string& flag) const {
  std::vector<std::string> out;
  for (auto [it, end] = values_.equal_range(flag); it != end; ++it) out.push_back(it->second);
  return out;
}

Eigen::VectorXd parseVector(const std::string& text, const std::string& what) {
  std::vector<double> vals;
  std::stringstream ss(text);
  std::string item;
  int index = 0;
  if (text.empty()) return Eigen::VectorXd();
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    const std::string tok = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (tok.empty()) throw UsageError(what + ": value " + std::to_string(index) + " is empty");
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0')
      throw UsageError(what + ": value " + std::to_string(index) + " ('" + tok +
                       "') is not a number");
    // Overflow gives ±inf (refused); underflow to a subnormal or zero is a valid tiny number.
    if (!std::isfinite(x))
      throw UsageError(what + ": value " + std::to_string(index) + " ('" + tok +
                       "') is not finite");
    vals.push_back(x);
    ++index;
  }
  if (!text.empty() && text.back() == ',')
    throw UsageError(what + ": trailing comma");
  return Eigen::Map<Eigen::VectorXd>(vals.data(), static_cast<Eigen::Index>(vals.size()));
}

double parseNumber(const std::string& text, const std::string& what, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw UsageError(what + ": expected a number, got '" + text + "'");
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << what << ": expected a number in [" << lo << ", " << hi << "], got '" << text << "'";
    throw UsageError(os.str());
  }
  return v;
}

int parseInteger(const std::string& text, const std::string& what, int lo, int hi) {
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < lo || n > hi)
    throw UsageError(what + ": expected a whole number from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", got '" + text + "'");
  return static_cast<int>(n);
}

namespace {
std::atomic<bool> gParseOnly{false};
}
void setParseOnly(bool on) { gParseOnly = on; }
bool parseOnly() { return gParseOnly; }

}  // namespace sandbox
