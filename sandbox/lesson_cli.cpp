// `sandbox list [--lessons DIR] [--json]` and
// `sandbox run ID [--step N] [--param NAME=VALUE]… [--json] [--lessons DIR]` (issue 5): lessons
// from lib/problem/lesson.hpp, run headless through the same code path as the server
// (mcop::problem::runStep). With --json the solver tables go to stderr and stdout holds one JSON
// value. Every figure the lesson text quotes (lesson.yaml `figures`) is measured too: without
// --param, at each parameter set the figures name. Exit codes: 0 all checks and figures pass,
// 1 one fails, 2 bad input.
#include <algorithm>
#include <cstdlib>
#include <new>
#include <sstream>
#include <iostream>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "box2d_report.hpp"
#include "cli.hpp"
#include "encode.hpp"
#include "mcop/problem/lesson.hpp"

#ifndef MCOP_SOURCE_DIR
#define MCOP_SOURCE_DIR "."
#endif

namespace sandbox {

namespace {

using nlohmann::json;
namespace mp = mcop::problem;

std::string lessonsDir(const Args& args) {
  if (auto d = args.value("--lessons")) return *d;
  return std::string(MCOP_SOURCE_DIR) + "/lessons";
}

int list(int argc, char** argv) {
  const Args args(argc, argv, 2, {"--lessons"}, {"--json"});
  const std::string dir = lessonsDir(args);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw UsageError("--lessons: no folder '" + dir + "'");
  const auto cat = mp::listLessons(dir);
  for (const auto& e : cat.errors) std::cerr << "sandbox list: " << e.what() << '\n';
  if (args.has("--json")) {
    json out = json::array();
    for (const auto& L : cat.lessons)
      out.push_back({{"id", L.id}, {"title", L.title}, {"summary", L.summary},
                     {"steps", L.steps.size()}});
    std::cout << out.dump(-1, ' ', false, json::error_handler_t::replace) << '\n';
  } else {
    for (const auto& L : cat.lessons)
      std::cout << L.id << "  " << L.title << " (" << L.steps.size() << " steps)\n    "
                << L.summary << '\n';
  }
  return 0;
}

int run(int argc, char** argv) {
  if (argc < 3 || argv[2][0] == '-')
    throw UsageError(
        "usage: sandbox run ID [--step N] [--param NAME=VALUE]... [--json] [--box2d] [--lessons DIR]");
  const std::string id = argv[2];
  const Args args(argc, argv, 3, {"--step", "--param", "--lessons"}, {"--json", "--box2d"});
  const bool asJson = args.has("--json");
  const bool box2d = args.has("--box2d");
  const auto cat = mp::listLessons(lessonsDir(args));
  const mp::Lesson* lesson = nullptr;
  for (const auto& L : cat.lessons)
    if (L.id == id) lesson = &L;
  if (!lesson) {
    for (const auto& e : cat.errors) std::cerr << "sandbox run: " << e.what() << '\n';
    std::string ids;
    for (const auto& L : cat.lessons) ids += (ids.empty() ? "" : ", ") + L.id;
    throw UsageError("no lesson '" + id + "' (lessons: " + (ids.empty() ? "none" : ids) + ")");
  }
  int only = 0;
  if (auto s = args.value("--step")) {
    const double n = parseNumber(*s, "--step");
    if (n != std::floor(n) || n < 1 || n > static_cast<double>(lesson->steps.size()))
      throw UsageError("--step: expected 1 to " + std::to_string(lesson->steps.size()) +
                       ", got '" + *s + "'");
    only = static_cast<int>(n);
  }
  // NAME=VALUE as written (a choice parameter takes its choice's name); each step converts the
  // ones it has.
  std::map<std::string, std::string> values;
  for (const auto& p : args.values("--param")) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--param: expected NAME=VALUE, got '" + p + "'");
    values[p.substr(0, eq)] = p.substr(eq + 1);
  }
  // A --param names a parameter of the step(s) run; each step receives the ones it has.
  for (const auto& [name, v] : values) {
    bool found = false;
    for (const auto& st : lesson->steps)
      if (only == 0 || st.number == only)
        for (const auto& par : st.parameters) found = found || par.name == name;
    if (!found) throw UsageError("--param: no parameter '" + name + "' in the step(s) run");
  }

  std::ostream& table = asJson ? std::cerr : std::cout;
  bool allPass = true;
  json steps = json::array();
  for (const auto& st : lesson->steps) {
    if (only != 0 && st.number != only) continue;
    mp::ParameterValues mine;
    for (const auto& par : st.parameters)
      if (auto it = values.find(par.name); it != values.end()) {
        try {
          mine[par.name] = mp::parameterValue(*lesson, st, par.name, it->second);
        } catch (const mp::LessonError& e) {
          throw UsageError("--param " + par.name + ": " + e.message());
        }
      }
    if (parseOnly()) continue;
    table << "== " << lesson->id << " step " << st.number
          << (st.title.empty() ? "" : ": " + st.title) << '\n';
    mp::StepResult r;
    std::optional<mcop::box2d::ProblemReplay> replays;
    std::string box2dError;
    const mp::AfterSolve replayIt = [&](const mp::BuiltProblem& b, const mcop::solvers::SolverDDP& s) {
      try {
        replays = mcop::box2d::replayProblem(b, s);
      } catch (const mcop::Error& e) {
        box2dError = e.what();
      }
    };
    try {
      r = mp::runStep(*lesson, st, mine, &table, box2d ? &replayIt : nullptr);
    } catch (const mp::LessonError& e) {
      throw UsageError(e.what());
    }
    if (!box2dError.empty()) throw UsageError("--box2d: step " + std::to_string(st.number) + ": " + box2dError);
    if (replays) printBox2D(std::cerr, *replays);
    json checks = json::array();
    std::ostream& os = asJson ? std::cerr : std::cout;
    os << "solver " << r.solver << ": " << (r.converged ? "converged" : "not converged") << " in "
       << r.iterations << " iterations, cost " << r.cost << ", max gap " << r.gaps << '\n';
    if (!r.converged) os << "  not converged: " << r.failure << '\n';
    for (const auto& c : r.checks) {
      os << "  [" << (c.passed ? "pass" : "FAIL") << "] " << c.kind << ": " << c.detail << '\n';
      checks.push_back({{"kind", c.kind}, {"passed", c.passed},
                        {"measured", std::isfinite(c.measured) ? json(c.measured) : json()},
                        {"detail", c.detail}});
    }
    // The figures the step's text quotes: those of this run, then (without --param) each other
    // parameter set the figures name, solved once per set.
    std::vector<mp::FigureResult> figures = r.figures;
    if (values.empty()) {
      std::vector<mp::ParameterValues> sets;
      for (const auto& f : st.figures)
        if (!mp::figureApplies(st, f, mine)) {
          const auto v = mp::figureValues(st, f);
          if (std::find(sets.begin(), sets.end(), v) == sets.end()) sets.push_back(v);
        }
      for (const auto& v : sets) {
        mp::StepResult other;
        try {
          other = mp::runStep(*lesson, st, v);
        } catch (const mp::LessonError& e) {
          throw UsageError(e.what());
        }
        for (std::size_t i = 0; i < figures.size(); ++i)
          if (!figures[i].applies && other.figures[i].applies) figures[i] = other.figures[i];
      }
    }
    bool figuresPass = true;
    json figs = json::array();
    for (const auto& f : figures) {
      std::string at;
      for (const auto& entry : f.params) {
        const std::string& n = entry.first;  // (clang 14 cannot capture a structured binding)
        const double v = entry.second;
        std::ostringstream o;
        o << n << "=";
        const auto par = std::find_if(st.parameters.begin(), st.parameters.end(),
                                      [&](const mp::LessonParameter& q) { return q.name == n; });
        if (par != st.parameters.end() && !par->choices.empty())
          o << par->choices[static_cast<std::size_t>(v)];  // a choice by its name
        else
          o << v;
        at += (at.empty() ? "" : ", ") + o.str();
      }
      if (f.applies) {
        os << "  [" << (f.passed ? "pass" : "FAIL") << "] figure " << f.name << (at.empty() ? "" : " (" + at + ")")
           << ": " << f.detail << '\n';
        figuresPass = figuresPass && f.passed;
      } else {
        os << "  [skip] figure " << f.name << ": " << f.detail << " (not these --param values)\n";
      }
      figs.push_back(figureJson(f));
    }
    allPass = allPass && r.passed() && figuresPass && r.finite;
    steps.push_back({{"step", st.number}, {"solver", r.solver}, {"converged", r.converged},
                     {"iterations", r.iterations}, {"cost", r.cost}, {"stop", r.stop},
                     {"gaps", r.gaps}, {"passed", r.passed() && figuresPass}, {"checks", checks},
                     {"figures", figs},
                     {"status", {{"converged", r.converged}, {"finite", r.finite}, {"reason", r.failure}}}});
    if (replays) steps.back()["box2d"] = box2dJson(*replays);
  }
  if (asJson) {
    std::cout << json{{"id", lesson->id}, {"passed", allPass}, {"steps", steps}}.dump(-1, ' ', false, json::error_handler_t::replace)
              << '\n';
  } else {
    std::cout << lesson->id << ": " << (allPass ? "all checks and figures pass" : "some checks or figures FAIL") << '\n';
  }
  return allPass ? 0 : 1;
}

template <class F>
int guarded(const char* name, F f) {
  try {
    return f();
  } catch (const UsageError& e) {
    std::cerr << "sandbox " << name << ": " << e.what() << '\n';
    return 2;
  } catch (const mcop::Error& e) {
    std::cerr << "sandbox " << name << ": " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "sandbox " << name << ": out of memory: the problem is too large for this machine\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sandbox " << name << ": unexpected error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace

int runList(int argc, char** argv) { return guarded("list", [&] { return list(argc, argv); }); }
int runLesson(int argc, char** argv) { return guarded("run", [&] { return run(argc, argv); }); }

}  // namespace sandbox
