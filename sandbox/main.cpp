// sandbox — the mcop teaching sandbox: headless commands and the HTTP server.
#include <cstring>
#include <iostream>
#include <string>

#include "cli.hpp"

namespace {
void usage(std::ostream& os) {
  os << "usage: sandbox <command> [options]\n\n"
        "commands:\n"
        "  inspect   dynamics of a URDF at a state (M, h, g, ABA, centre of mass, energies)\n"
        "            sandbox inspect --urdf FILE [--root fixed|planar|free] [--srdf FILE]\n"
        "                    [--q a,b,…|NAME] [--v a,b,…] [--tau a,b,…] [--package NAME=DIR]\n"
        "                    [--contacts FRAME[:3d|6d|planar],…] [--json]\n"
        "  solve     solve a problem file (YAML, assets/problems/) and print the iteration table\n"
        "            sandbox solve FILE.yaml [--json] [--max-iter N]\n"
        "  list      the lessons (lessons/NN-slug/lesson.yaml)\n"
        "            sandbox list [--lessons DIR] [--json]\n"
        "  run       run a lesson's steps headless and print each check's pass/fail\n"
        "            sandbox run ID [--step N] [--param NAME=VALUE]... [--json] [--lessons DIR]\n"
        "  serve     the HTTP server of the browser viewer (API: sandbox/API.md)\n"
        "            sandbox serve [--host 127.0.0.1] [--port 8080|0] [--web DIR] [--lessons DIR]\n"
        "                          [--problem FILE] …  (sandbox serve --help)\n"
        "  help      this text\n";
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "help" || cmd == "--help" || cmd == "-h") {
    usage(std::cout);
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
