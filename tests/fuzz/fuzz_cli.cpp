// The command-line parsers of `sandbox inspect`, `list`, `solve`, `run` and `serve` (the real
// runInspect … runServe; solve, run and serve with setParseOnly, so they stop once their arguments
// are checked: nothing is solved or served): the input is the argument list, NUL-separated, the
// first byte choosing the subcommand. Every
// outcome must be a result (exit 0) or a clear error (exit 2): exit 1, the subcommands' "unexpected
// error" — an exception that is not a UsageError or mcop::Error — is a finding, so the target aborts. The shared parse
// helpers (parseVector, parseNumber, parseInteger) get every argument too.
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <vector>

#include "cli.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kCommands[] = {"inspect", "list", "solve", "run", "serve"};
  const int command = data[0] % 5;
  sandbox::setParseOnly(true);
  std::vector<std::string> words{"sandbox", kCommands[command]};
  std::string cur;
  for (std::size_t i = 1; i < size && words.size() < 66; ++i) {
    if (data[i] == 0) {
      words.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(static_cast<char>(data[i]));
    }
  }
  if (!cur.empty()) words.push_back(cur);
  // (relative paths resolve in the source tree: ctest runs the fuzzers there)
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  for (std::size_t i = 2; i < words.size(); ++i) {
    try {
      (void)sandbox::parseVector(words[i], "fuzz");
    } catch (const sandbox::UsageError&) {
    }
    try {
      (void)sandbox::parseNumber(words[i], "fuzz", -1e6, 1e6);
    } catch (const sandbox::UsageError&) {
    }
    try {
      (void)sandbox::parseInteger(words[i], "fuzz", -1000, 1000);
    } catch (const sandbox::UsageError&) {
    }
  }
  std::ostringstream out, err;
  auto* oldOut = std::cout.rdbuf(out.rdbuf());
  auto* oldErr = std::cerr.rdbuf(err.rdbuf());
  const int argc = static_cast<int>(words.size());
  int (*const run[])(int, char**) = {sandbox::runInspect, sandbox::runList, sandbox::runSolve,
                                      sandbox::runLesson, sandbox::runServe};
  const int code = run[command](argc, argv.data());
  std::cout.rdbuf(oldOut);
  std::cerr.rdbuf(oldErr);
  // Exit 1 is the subcommands' "unexpected error" (an exception that is neither a UsageError nor an
  // mcop::Error); 0 and 2 are a result and a clear error (the message may echo the input, so it is
  // the code that is judged, not the text).
  if (code != 0 && code != 2) {
    std::cerr << "fuzz_cli: exit " << code << ", stderr:\n" << err.str();
    std::abort();
  }
  return 0;
}
