// Problem files (lib/problem): parseProblemString + buildProblem on any text, relative paths
// resolved in assets/problems (so `../robots/…` finds the project's robots), then the expanded
// gait written back (problemYaml) and read again. No solve: a problem that builds is done. Either
// it builds or it throws mcop::Error (ProblemError names the key and line). The initial guess is
// built as `zero`: a rollout or a quasi-static guess is numerics over every knot (44 % of the
// target's time on the seeds), not the parser's or the builder's work.
#include "fuzz_support.hpp"
#include "mcop/error.hpp"
#include "mcop/problem/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string dir = fuzz::sourceDir() + "/assets/problems";
  try {
    const mcop::problem::ProblemSpec spec = mcop::problem::parseProblemString(fuzz::text(data, size), dir, "<fuzz>");
    mcop::problem::ProblemSpec build = spec;
    build.solver.initialGuess = "zero";
    const mcop::problem::BuiltProblem b = mcop::problem::buildProblem(build);
    (void)mcop::problem::parseProblemString(mcop::problem::problemYaml(mcop::problem::expandGait(spec)), dir, "<emitted>");
    (void)b;
  } catch (const mcop::Error&) {
  }
  return 0;
}
