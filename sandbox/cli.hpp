#pragma once
// Command-line helpers shared by the sandbox subcommands.
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sandbox {

/// Bad command-line input: reported on stderr, exit code 2.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

/// Parsed `--flag value` / `--flag` arguments. Flags given twice are refused.
class Args {
 public:
  Args(int argc, char** argv, int first, const std::vector<std::string>& valueFlags,
       const std::vector<std::string>& boolFlags);
  std::optional<std::string> value(const std::string& flag) const;
  bool has(const std::string& flag) const;
  std::vector<std::string> values(const std::string& flag) const;

 private:
  std::multimap<std::string, std::string> values_;
};

/// "a,b,c" → numbers; refuses empty items, non-numbers, NaN and infinities, naming `what`.
Eigen::VectorXd parseVector(const std::string& text, const std::string& what);
/// A finite number in [lo, hi]; refuses anything else, naming `what`.
double parseNumber(const std::string& text, const std::string& what, double lo = -HUGE_VAL,
                   double hi = HUGE_VAL);
/// A whole number in [lo, hi], naming `what`.
int parseInteger(const std::string& text, const std::string& what, int lo, int hi);

/// For the fuzzer of the argument parsers (tests/fuzz/fuzz_cli.cpp): `solve`, `run` and `serve`
/// stop, exit 0, once their arguments are read and checked (the problem loaded, the lesson, step
/// and parameters resolved, the server's options and folders checked): nothing is solved or served.
void setParseOnly(bool on);
bool parseOnly();

int runInspect(int argc, char** argv);
int runSolve(int argc, char** argv);
int runList(int argc, char** argv);    // sandbox list (lesson_cli.cpp)
int runLesson(int argc, char** argv);  // sandbox run (lesson_cli.cpp)
int runServe(int argc, char** argv);   // sandbox serve (server.cpp)

}  // namespace sandbox
