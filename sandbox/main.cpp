// sandbox — the mcop teaching sandbox: headless commands and the HTTP server.
#include <cstring>
#include <iostream>
#include <string>

#include "cli.hpp"
#include "mcop/box2d/problem_replay.hpp"

namespace {
void usage(std::ostream& os) {
  os << "usage: sandbox <command> [options]\n\n"
        "commands:\n"
        "  inspect   dynamics of a URDF at a state (M, h, g, ABA, centre of mass, energies)\n"
        "            sandbox inspect --urdf FILE [--root fixed|planar|free] [--srdf FILE]\n"
        "                    [--q a,b,…|NAME] [--v a,b,…] [--tau a,b,…] [--package NAME=DIR]\n"
        "                    [--contacts FRAME[:3d|6d|planar],…] [--json]\n"
        "  solve     solve a problem file (YAML, assets/problems/) and print the iteration table\n"
        "            sandbox solve FILE.yaml [--json] [--max-iter N] [--threads N] [--box2d] [--expand]\n"
        "  list      the lessons (lessons/NN-slug/lesson.yaml)\n"
        "            sandbox list [--lessons DIR] [--json]\n"
        "  run       run a lesson's steps headless and print each check's pass/fail\n"
        "            sandbox run ID [--step N] [--param NAME=VALUE]... [--json] [--box2d] [--lessons DIR]\n"
        "  serve     the HTTP server of the browser viewer (API: sandbox/API.md)\n"
        "            sandbox serve [--host 127.0.0.1] [--port 8080|0] [--web DIR] [--lessons DIR]\n"
        "                          [--problem FILE] …  (sandbox serve --help)\n"
        "  help      this text\n";
}
// `sandbox COMMAND --help`: the command's usage and what it does (serve prints its own).
const char* commandHelp(const std::string& cmd) {
  if (cmd == "inspect")
    return "usage: sandbox inspect --urdf FILE [--root fixed|planar|free] [--srdf FILE]\n"
           "                       [--q a,b,…|NAME] [--v a,b,…] [--tau a,b,…] [--package NAME=DIR]\n"
           "                       [--contacts FRAME[:3d|6d|planar],…] [--json]\n\n"
           "The dynamics of a URDF at a state: M, h = nle, g, ABA, centre of mass, energies (and with\n"
           "--contacts the KKT contact dynamics and forces). q defaults to the neutral configuration\n"
           "(or a posture NAME of the SRDF), v and tau to zero. Exit 2 on bad input.\n";
  if (cmd == "solve")
    return "usage: sandbox solve FILE.yaml [--json] [--max-iter N] [--threads N] [--box2d] [--expand]\n\n"
           "Solves a problem file (the schema in README.md, e.g. assets/problems/arm_reach.yaml) and\n"
           "prints the solver's iteration table and the result (--json: one JSON value on stdout).\n"
           "--box2d replays the solution in Box2D (planar models), open and closed loop, and prints\n"
           "the deviations on stderr (with --json also under \"box2d\"). Exit 0 when solved (converged\n"
           "or not: see the output), 2 on bad input or a model Box2D cannot mirror. --expand prints\n"
           "the problem with its gait written out as phases (a problem file; no solve). --threads N\n"
           "evaluates the knots on N threads (a build with OpenMP; the result is bit-identical).\n";
  if (cmd == "list")
    return "usage: sandbox list [--lessons DIR] [--json]\n\n"
           "The lessons (lessons/NN-slug/lesson.yaml): id, title, number of steps, summary. A broken\n"
           "lesson is reported on stderr with file, key and line; the others are still listed.\n";
  if (cmd == "run")
    return "usage: sandbox run ID [--step N] [--param NAME=VALUE]... [--json] [--box2d] [--lessons DIR]\n\n"
           "Runs a lesson's steps headless (or step N only), prints each solver table and each check\n"
           "with pass/fail and the measured value (--box2d: and each step's Box2D replays on stderr).\n"
           "Every figure the lesson text quotes is measured too (without --param: at each parameter\n"
           "set the figures name). Exit 0 only if all checks and figures pass, 2 on bad input.\n";
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  mcop::box2d::registerChecks();  // the check kind box2d_agrees, before any lesson is read
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "help" || cmd == "--help" || cmd == "-h") {
    usage(std::cout);
    return 0;
  }
  if (cmd != "serve")
    for (int i = 2; i < argc; ++i)
      if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0)
        if (const char* help = commandHelp(cmd)) {
          std::cout << help;
          return 0;
        }
  if (cmd == "inspect") return sandbox::runInspect(argc, argv);
  if (cmd == "solve") return sandbox::runSolve(argc, argv);
  if (cmd == "list") return sandbox::runList(argc, argv);
  if (cmd == "run") return sandbox::runLesson(argc, argv);
  if (cmd == "serve") return sandbox::runServe(argc, argv);
  std::cerr << "sandbox: unknown command '" << cmd << "'\n\n";
  usage(std::cerr);
  return 2;
}
