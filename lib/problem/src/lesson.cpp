// Lessons (lesson.hpp): lesson.yaml → Lesson, parameters → problem YAML, checks registry.
#include "mcop/problem/lesson.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "checks_internal.hpp"
#include "mcop/file.hpp"
#include "mcop/solvers/box_fddp.hpp"
#include "mcop/solvers/callback.hpp"
#include "mcop/solvers/diagnostics.hpp"
#include "mcop/solvers/fddp.hpp"

namespace fs = std::filesystem;

namespace mcop::problem {

LessonError::LessonError(const std::string& file, const std::string& key, int line,
                         const std::string& message)
    : Error(file + ": " + (key.empty() ? std::string() : key + ": ") + message +
            (line > 0 ? " (line " + std::to_string(line) + ")" : std::string())),
      file_(file), key_(key), line_(line), message_(message) {}

double LessonCheck::number(const std::string& name, double fallback) const {
  const auto it = args.find(name);
  return it != args.end() && it->second.isNumber ? it->second.number : fallback;
}

bool StepResult::passed() const {
  return std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.passed; });
}

namespace {

int lineOf(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

struct Ctx {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const YAML::Node& n,
                         const std::string& msg) const {
    throw LessonError(file, key, n ? lineOf(n) : 0, msg);
  }
  [[noreturn]] void fail(const std::string& key, int line, const std::string& msg) const {
    throw LessonError(file, key, line, msg);
  }
  void keys(const YAML::Node& n, const std::string& key,
            const std::vector<std::string>& allowed) const {
    if (!n.IsMap()) fail(key, n, "expected a mapping");
    for (const auto& kv : n) {
      const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(key.empty() ? name : key + "." + name, kv.first,
             "unknown key (expected one of: " + list + ")");
      }
    }
  }
  std::string text(const YAML::Node& parent, const std::string& name, const std::string& key,
                   bool required) const {
    const YAML::Node n = parent[name];
    if (!n) {
      if (required) fail(key, parent, "missing key '" + name + "'");
      return "";
    }
    if (!n.IsScalar()) fail(key + "." + name, n, "expected text");
    return n.Scalar();
  }
  double number(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar()) fail(key, n, "expected a number");
    double v = 0.0;
    if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(key, n, "expected a finite number, got '" + n.Scalar() + "'");
    return v;
  }
};

/// "costs[0].target[2]" → {"costs", "[0]", "target", "[2]"}; empty on a syntax error.
std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      if (cur.empty() && (out.empty() || out.back()[0] != '[')) return {};
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c == '[') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
      const auto close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) return {};
      const std::string idx = path.substr(i + 1, close - i - 1);
      if (!std::all_of(idx.begin(), idx.end(), [](char d) { return d >= '0' && d <= '9'; }) ||
          idx.size() > 6)  // an index of a million or more names nothing in a problem
        return {};
      out.push_back("[" + idx + "]");
      i = close;
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

/// The node at `path` inside `root` (shared, so assigning to it edits root); null if absent.
YAML::Node nodeAt(YAML::Node root, const std::string& path) {
  const auto parts = splitPath(path);
  if (parts.empty()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node cur;
  cur.reset(root);
  for (const auto& p : parts) {
    YAML::Node next;
    if (p[0] == '[') {
      const std::size_t i = std::stoul(p.substr(1, p.size() - 2));
      if (!cur.IsSequence() || i >= cur.size()) return YAML::Node(YAML::NodeType::Undefined);
      next.reset(cur[i]);
    } else {
      if (!cur.IsMap() || !cur[p]) return YAML::Node(YAML::NodeType::Undefined);
      next.reset(cur[p]);
    }
    cur.reset(next);
  }
  return cur;
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << n;
  return out.c_str();
}

/// A parameter reference {param: NAME} naming a parameter of the step: the parameter (its
/// default stands in until the checks run).
const LessonParameter& readParamRef(const YAML::Node& n, const std::string& key, const Ctx& ctx,
                                    const std::vector<LessonParameter>& params) {
  if (n.size() != 1 || !n["param"] || !n["param"].IsScalar())
    ctx.fail(key, n, "expected a number or a parameter reference {param: NAME}");
  const std::string name = n["param"].Scalar();
  for (const auto& p : params)
    if (p.name == name) return p;
  std::string list;
  for (const auto& p : params) list += (list.empty() ? "" : ", ") + p.name;
  ctx.fail(key, n["param"], "no parameter '" + name + "' in this step (it has: " +
                                (list.empty() ? "none" : list) + ")");
}

CheckArg readArg(const YAML::Node& n, const std::string& key, const Ctx& ctx,
                 const std::vector<LessonParameter>& params) {
  CheckArg a;
  a.line = lineOf(n);
  if (n.IsScalar()) {
    a.text = n.Scalar();
    double v = 0.0;
    if (YAML::convert<double>::decode(n, v) && std::isfinite(v)) {
      a.isNumber = true;
      a.number = v;
    }
  } else if (n.IsMap()) {
    const LessonParameter& p = readParamRef(n, key, ctx, params);
    a.param = p.name;
    a.text = "{param: " + p.name + "}";
    a.isNumber = true;
    a.number = p.defaultValue;
  } else if (n.IsSequence()) {
    a.isList = true;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string ik = key + "[" + std::to_string(i) + "]";
      if (n[i].IsMap()) {
        const LessonParameter& p = readParamRef(n[i], ik, ctx, params);
        a.list.push_back(p.defaultValue);
        a.listParams.push_back(p.name);
      } else {
        a.list.push_back(ctx.number(n[i], ik));
        a.listParams.emplace_back();
      }
    }
    if (std::all_of(a.listParams.begin(), a.listParams.end(),
                    [](const std::string& q) { return q.empty(); }))
      a.listParams.clear();
  } else {
    ctx.fail(key, n, "expected a value or a list of numbers");
  }
  return a;
}

/// Half a unit of the last digit of a number as written: "21" → 0.5, "0.403" → 5e-4,
/// "1.0e-6" → 5e-8, "5e-5" → 5e-6.
double halfLastDigit(const std::string& t) {
  std::string mant = t;
  int exponent = 0;
  if (const auto e = t.find_first_of("eE"); e != std::string::npos) {
    mant = t.substr(0, e);
    exponent = std::atoi(t.c_str() + e + 1);
  }
  int decimals = 0;
  if (const auto dot = mant.find('.'); dot != std::string::npos)
    decimals = static_cast<int>(mant.size() - dot - 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

/// figures: {NAME: {measure, value, [text], [tolerance], [compare], [params], measure args…}}
/// `params: {name: value}` of a figure or a compare view: each a parameter of the step, a number
/// in its range or one of its choices by name (→ its index).
ParameterValues readParamValues(const YAML::Node& ps, const std::string& key, const Ctx& ctx,
                                const std::vector<LessonParameter>& params) {
  if (!ps.IsMap() || ps.size() == 0) ctx.fail(key, ps, "expected a mapping of parameter names to values");
  ParameterValues out;
  for (const auto& pv : ps) {
    const std::string pn = pv.first.Scalar();
    const auto p = std::find_if(params.begin(), params.end(), [&](const LessonParameter& q) { return q.name == pn; });
    if (p == params.end()) ctx.fail(key + "." + pn, pv.first, "no parameter '" + pn + "' in this step");
    if (!pv.second.IsScalar()) ctx.fail(key + "." + pn, pv.second, "expected a value");
    double v = 0.0;
    if (!p->choices.empty()) {
      const auto c = std::find(p->choices.begin(), p->choices.end(), pv.second.Scalar());
      if (c == p->choices.end()) ctx.fail(key + "." + pn, pv.second, "not one of the parameter's choices");
      v = static_cast<double>(c - p->choices.begin());
    } else {
      v = ctx.number(pv.second, key + "." + pn);
    }
    if (v < p->min || v > p->max) ctx.fail(key + "." + pn, pv.second, "outside the parameter's range");
    out[pn] = v;
  }
  return out;
}

std::vector<LessonFigure> readFigures(const YAML::Node& fs, const std::string& key, const Ctx& ctx,
                                      const std::vector<LessonParameter>& params) {
  if (!fs.IsMap()) ctx.fail(key, fs, "expected a mapping of figure names to {measure, value, …}");
  std::vector<LessonFigure> out;
  const auto& measures = figureMeasures();
  const auto& checks = checkRegistry();
  for (const auto& kv : fs) {
    LessonFigure f;
    f.name = kv.first.Scalar();
    const std::string fk = key + "." + f.name;
    const YAML::Node n = kv.second;
    f.where = Where{fk, lineOf(n)};
    if (f.name.empty() || !std::all_of(f.name.begin(), f.name.end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
        }))
      ctx.fail(fk, kv.first, "a figure name is letters, digits and _");
    if (!n.IsMap()) ctx.fail(fk, n, "expected a mapping with measure and value");
    f.measure = ctx.text(n, "measure", fk, true);
    std::vector<std::string> required, optional;
    if (const auto m = measures.find(f.measure); m != measures.end()) {
      required = m->second.required;
      optional = m->second.optional;
    } else if (const auto c = checks.find(f.measure); c != checks.end()) {
      required = c->second.required;
      optional = c->second.optional;
    } else {
      std::string list;
      for (const auto& [name, _] : measures) list += (list.empty() ? "" : ", ") + name;
      ctx.fail(fk + ".measure", n["measure"],
               "unknown measure '" + f.measure + "' (known: " + list + ", and every check kind)");
    }
    std::vector<std::string> allowed{"measure", "value", "text", "tolerance", "compare", "params"};
    allowed.insert(allowed.end(), required.begin(), required.end());
    allowed.insert(allowed.end(), optional.begin(), optional.end());
    ctx.keys(n, fk, allowed);
    for (const auto& r : required)
      if (!n[r]) ctx.fail(fk, n, "measure '" + f.measure + "' needs '" + r + "'");
    if (!n["value"]) ctx.fail(fk, n, "missing key 'value'");
    f.value = ctx.number(n["value"], fk + ".value");
    f.valueText = n["value"].Scalar();
    f.text = n["text"] ? ctx.text(n, "text", fk, false) : f.valueText;
    f.tolerance = n["tolerance"] ? ctx.number(n["tolerance"], fk + ".tolerance") : halfLastDigit(f.valueText);
    if (f.tolerance < 0) ctx.fail(fk + ".tolerance", n["tolerance"], "expected a tolerance ≥ 0");
    if (n["compare"]) {
      f.compare = ctx.text(n, "compare", fk, false);
      if (f.compare != "equal" && f.compare != "at_most" && f.compare != "at_least")
        ctx.fail(fk + ".compare", n["compare"], "expected equal, at_most or at_least");
    }
    if (const YAML::Node ps = n["params"]) {
      f.params = readParamValues(ps, fk + ".params", ctx, params);
    }
    for (const auto& a : n) {
      const std::string an = a.first.Scalar();
      if (std::find(allowed.begin(), allowed.begin() + 6, an) == allowed.begin() + 6)
        f.args[an] = readArg(a.second, fk + "." + an, ctx, params);
    }
    out.push_back(std::move(f));
  }
  return out;
}

/// The `## ` sections of a markdown file, each with the line it starts on.
std::vector<std::pair<std::string, int>> markdownSections(const std::string& path) {
  std::vector<std::pair<std::string, int>> out;
  std::istringstream in(readRegularFile(path, kMaxTextFileBytes, "lesson text"));
  std::string line;
  bool any = false;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("## ", 0) == 0) {
      out.emplace_back(std::string(), number);
      any = true;
    }
    if (any) out.back().first += line + "\n";
  }
  return out;
}

Lesson parseLesson(const YAML::Node& root, const std::string& dir, const std::string& file) {
  const Ctx ctx{file};
  if (!root || !root.IsMap()) ctx.fail("", root, "expected a mapping with id, title, summary, steps");
  ctx.keys(root, "", {"id", "title", "summary", "steps"});
  Lesson L;
  L.dir = dir;
  L.file = file;
  L.id = ctx.text(root, "id", "", true);
  if (L.id.empty() || L.id.find_first_of(" /\\") != std::string::npos)
    ctx.fail("id", root["id"], "expected a word without spaces or slashes");
  L.title = ctx.text(root, "title", "", true);
  L.summary = ctx.text(root, "summary", "", true);
  const YAML::Node steps = root["steps"];
  if (!steps) ctx.fail("steps", root, "missing key 'steps'");
  if (!steps.IsSequence() || steps.size() == 0) ctx.fail("steps", steps, "expected a non-empty list");
  const auto& registry = checkRegistry();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string sk = "steps[" + std::to_string(i) + "]";
    const YAML::Node s = steps[i];
    ctx.keys(s, sk, {"title", "problem", "parameters", "checks", "figures", "warm_start", "keep_matrices", "view"});
    LessonStep st;
    st.number = static_cast<int>(i) + 1;
    st.where = Where{sk, lineOf(s)};
    st.title = ctx.text(s, "title", sk, false);
    if (const YAML::Node w = s["warm_start"]) {
      if (!w.IsScalar() || (w.Scalar() != "true" && w.Scalar() != "false"))
        ctx.fail(sk + ".warm_start", w, "expected true or false");
      st.warmStart = w.Scalar() == "true";
    }
    if (const YAML::Node km = s["keep_matrices"]) {
      if (!km.IsSequence()) ctx.fail(sk + ".keep_matrices", km, "expected a list of iteration numbers");
      for (std::size_t j = 0; j < km.size(); ++j) {
        long long n = -1;
        try {
          n = km[j].as<long long>();
        } catch (const YAML::Exception&) {
        }
        if (!km[j].IsScalar() || n < 0 || n > 100000)
          ctx.fail(sk + ".keep_matrices[" + std::to_string(j) + "]", km[j],
                   "expected an iteration number from 0 to 100000");
        st.keepMatrices.push_back(static_cast<int>(n));
      }
    }
    if (const YAML::Node v = s["view"]) {
      // view: {panel: kkt | compare, knot: K}: what the viewer opens with the step.
      if (!v.IsMap()) ctx.fail(sk + ".view", v, "expected a mapping {panel, knot}");
      ctx.keys(v, sk + ".view", {"panel", "knot", "params"});
      st.viewPanel = ctx.text(v, "panel", sk + ".view", true);
      if (st.viewPanel != "kkt" && st.viewPanel != "compare")
        ctx.fail(sk + ".view.panel", v["panel"], "expected kkt or compare, got '" + st.viewPanel.substr(0, 40) + "'");
      if (const YAML::Node k = v["knot"]) {
        long long n = -1;
        try {
          n = k.as<long long>();
        } catch (const YAML::Exception&) {
        }
        if (!k.IsScalar() || n < 0 || n > 100000) ctx.fail(sk + ".view.knot", k, "expected a knot number from 0 to 100000");
        st.viewKnot = static_cast<int>(n);
      }
    }
    const YAML::Node p = s["problem"];
    if (!p) ctx.fail(sk + ".problem", s, "missing problem (a problem file or an inline mapping)");
    YAML::Node problem;
    if (p.IsScalar()) {
      const fs::path path = fs::path(dir) / p.Scalar();
      std::error_code ec;  // a name too long for the file system, a loop of links: no file either
      if (!fs::is_regular_file(path, ec))
        ctx.fail(sk + ".problem", p, "no problem file '" + path.string() + "'" +
                                         (ec ? " (" + ec.message() + ")" : std::string()));
      try {
        problem = loadYaml(readRegularFile(path.string(), kMaxTextFileBytes, "problem file"));
      } catch (const ProblemError& e) {
        ctx.fail(sk + ".problem", p, path.string() + ": " + e.what());
      } catch (const Error& e) {
        ctx.fail(sk + ".problem", p, e.what());
      }
      st.problemBaseDir = path.parent_path().string();
      st.problemSource = path.string();
    } else if (p.IsMap()) {
      problem = YAML::Clone(p);
      st.problemBaseDir = dir;
      st.problemSource = file;
    } else {
      ctx.fail(sk + ".problem", p, "expected a problem file path or an inline mapping");
    }
    st.problemYaml = emit(problem);
    // Parameters.
    if (const YAML::Node ps = s["parameters"]) {
      if (!ps.IsSequence()) ctx.fail(sk + ".parameters", ps, "expected a list");
      std::set<std::string> names;
      for (std::size_t j = 0; j < ps.size(); ++j) {
        const std::string pk = sk + ".parameters[" + std::to_string(j) + "]";
        const YAML::Node q = ps[j];
        ctx.keys(q, pk, {"name", "keys", "default", "min", "max", "unit", "meaning", "choices"});
        LessonParameter par;
        par.where = Where{pk, lineOf(q)};
        par.name = ctx.text(q, "name", pk, true);
        if (!names.insert(par.name).second) ctx.fail(pk + ".name", q["name"], "parameter given twice");
        const YAML::Node keys = q["keys"];
        if (!keys) ctx.fail(pk, q, "missing key 'keys'");
        if (!keys.IsSequence() || keys.size() == 0)
          ctx.fail(pk + ".keys", keys, "expected a non-empty list of problem keys");
        for (std::size_t m = 0; m < keys.size(); ++m) {
          const std::string kk = pk + ".keys[" + std::to_string(m) + "]";
          if (!keys[m].IsScalar()) ctx.fail(kk, keys[m], "expected a key path like costs[0].target[2]");
          const std::string path = keys[m].Scalar();
          const YAML::Node target = nodeAt(problem, path);
          if (!target) ctx.fail(kk, keys[m], "the problem has no key '" + path + "'");
          if (!target.IsScalar()) ctx.fail(kk, keys[m], "'" + path + "' is not a single value");
          par.keys.push_back(path);
        }
        if (const YAML::Node cs = q["choices"]) {
          // A choice: the value is the index, the keys receive the choice's text.
          if (!cs.IsSequence() || cs.size() < 2)
            ctx.fail(pk + ".choices", cs, "expected a list of at least two names");
          for (std::size_t m = 0; m < cs.size(); ++m) {
            if (!cs[m].IsScalar() || cs[m].Scalar().empty())
              ctx.fail(pk + ".choices[" + std::to_string(m) + "]", cs[m], "expected a name");
            if (std::find(par.choices.begin(), par.choices.end(), cs[m].Scalar()) != par.choices.end())
              ctx.fail(pk + ".choices[" + std::to_string(m) + "]", cs[m], "choice given twice");
            par.choices.push_back(cs[m].Scalar());
          }
          for (const char* no : {"min", "max"})
            if (q[no]) ctx.fail(pk + "." + no, q[no], "a choice has no min or max");
          if (!q["default"]) ctx.fail(pk, q, "missing key 'default'");
          const std::string d = q["default"].Scalar();
          const auto it = std::find(par.choices.begin(), par.choices.end(), d);
          if (it == par.choices.end())
            ctx.fail(pk + ".default", q["default"], "default '" + d + "' is not one of the choices");
          par.defaultValue = static_cast<double>(it - par.choices.begin());
          par.min = 0.0;
          par.max = static_cast<double>(par.choices.size() - 1);
        } else {
          for (const char* req : {"default", "min", "max"})
            if (!q[req]) ctx.fail(pk, q, std::string("missing key '") + req + "'");
          par.defaultValue = ctx.number(q["default"], pk + ".default");
          par.min = ctx.number(q["min"], pk + ".min");
          par.max = ctx.number(q["max"], pk + ".max");
          if (par.min > par.max) ctx.fail(pk + ".max", q["max"], "max is below min");
          if (par.defaultValue < par.min || par.defaultValue > par.max)
            ctx.fail(pk + ".default", q["default"],
                     "default " + q["default"].Scalar() + " is outside [" + q["min"].Scalar() +
                         ", " + q["max"].Scalar() + "]");
        }
        par.unit = ctx.text(q, "unit", pk, false);
        par.meaning = ctx.text(q, "meaning", pk, false);
        st.parameters.push_back(par);
      }
    }
    // Checks.
    if (const YAML::Node cs = s["checks"]) {
      if (!cs.IsSequence()) ctx.fail(sk + ".checks", cs, "expected a list");
      for (std::size_t j = 0; j < cs.size(); ++j) {
        const std::string ck = sk + ".checks[" + std::to_string(j) + "]";
        const YAML::Node c = cs[j];
        if (!c.IsMap()) ctx.fail(ck, c, "expected a mapping with a kind");
        LessonCheck chk;
        chk.where = Where{ck, lineOf(c)};
        chk.kind = ctx.text(c, "kind", ck, true);
        const auto it = registry.find(chk.kind);
        if (it == registry.end()) {
          std::string list;
          for (const auto& [name, _] : registry) list += (list.empty() ? "" : ", ") + name;
          ctx.fail(ck + ".kind", c["kind"], "unknown check kind '" + chk.kind + "' (known: " + list + ")");
        }
        std::vector<std::string> allowed{"kind"};
        allowed.insert(allowed.end(), it->second.required.begin(), it->second.required.end());
        allowed.insert(allowed.end(), it->second.optional.begin(), it->second.optional.end());
        ctx.keys(c, ck, allowed);
        for (const auto& r : it->second.required)
          if (!c[r]) ctx.fail(ck, c, "check '" + chk.kind + "' needs '" + r + "'");
        for (const auto& kv : c) {
          const std::string name = kv.first.Scalar();
          if (name != "kind") chk.args[name] = readArg(kv.second, ck + "." + name, ctx, st.parameters);
        }
        st.checks.push_back(chk);
      }
    }
    if (const YAML::Node fs = s["figures"]) st.figures = readFigures(fs, sk + ".figures", ctx, st.parameters);
    // view.params: the second session of a compare view (the step's defaults overridden), each a
    // parameter of the step, a number in its range or one of its choices by name.
    const YAML::Node view = s["view"];
    if (const YAML::Node vp = view && view.IsMap() ? view["params"] : view) {
      const std::string vk = sk + ".view.params";
      if (st.viewPanel != "compare") ctx.fail(vk, vp, "params belong to a compare view (panel: compare)");
      st.viewParams = readParamValues(vp, vk, ctx, st.parameters);
    } else if (st.viewPanel == "compare") {
      ctx.fail(sk + ".view", s["view"], "a compare view needs params: the values of the second session");
    }
    L.steps.push_back(std::move(st));
  }
  // Every step's problem must parse with the defaults (errors then point at the step).
  for (const auto& st : L.steps) {
    try {
      parseProblemString(stepProblemYaml(L, st), st.problemBaseDir, st.problemSource);
    } catch (const ProblemError& e) {
      throw LessonError(file, st.where.key + ".problem" + (e.key().empty() ? "" : "." + e.key()),
                        st.where.line, e.message());
    }
  }
  return L;
}

}  // namespace

Lesson loadLessonString(const std::string& yaml, const std::string& dir, const std::string& file) {
  YAML::Node root;
  try {
    root = loadYaml(yaml);
  } catch (const ProblemError& e) {
    throw LessonError(file, "", e.line(), e.message());
  }
  return parseLesson(root, dir, file);
}

Lesson loadLesson(const std::string& dir) {
  const fs::path file = fs::path(dir) / "lesson.yaml";
  std::string text;
  try {
    text = readRegularFile(file.string(), kMaxTextFileBytes, "lesson file");
  } catch (const Error& e) {
    throw LessonError(file.string(), "", 0, e.what());
  }
  Lesson L = loadLessonString(text, dir, file.string());
  const fs::path md = fs::path(dir) / "lesson.md";
  std::error_code mdError;
  if (fs::exists(md, mdError)) {
    const auto sections = markdownSections(md.string());
    if (sections.size() != L.steps.size())
      throw LessonError(md.string(), "", 0,
                        std::to_string(sections.size()) + " '## ' sections for " +
                            std::to_string(L.steps.size()) + " steps (one section per step)");
    for (std::size_t i = 0; i < sections.size(); ++i)
      L.steps[i].text = renderFigures(L.steps[i], sections[i].first, md.string(), sections[i].second, file.string());
  } else {
    for (const auto& st : L.steps)
      if (!st.figures.empty())
        throw LessonError(file.string(), st.figures.front().where.key, st.figures.front().where.line,
                          "figures need a lesson.md that quotes them");
  }
  return L;
}

LessonCatalog listLessons(const std::string& root) {
  LessonCatalog cat;
  std::vector<fs::path> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root, ec))
    if (std::error_code de; e.is_directory(de) && fs::exists(e.path() / "lesson.yaml", de)) dirs.push_back(e.path());
  if (ec) {
    cat.errors.emplace_back(root, "", 0, "cannot read the lessons folder: " + ec.message());
    return cat;
  }
  std::sort(dirs.begin(), dirs.end());
  std::map<std::string, std::string> ids;
  for (const auto& d : dirs) {
    try {
      Lesson L = loadLesson(d.string());
      if (ids.count(L.id)) {
        cat.errors.emplace_back(L.file, "id", 0, "id '" + L.id + "' already used by " + ids[L.id]);
        continue;
      }
      ids[L.id] = L.file;
      cat.lessons.push_back(std::move(L));
    } catch (const LessonError& e) {
      cat.errors.push_back(e);
    } catch (const std::exception& e) {
      // Whatever else goes wrong with one lesson (a file that cannot be read, an error of a
      // library underneath) is that lesson's error: the catalog still lists the others.
      cat.errors.emplace_back((d / "lesson.yaml").string(), "", 0, e.what());
    }
  }
  return cat;
}

std::string stepProblemYaml(const Lesson& lesson, const LessonStep& step,
                            const ParameterValues& values) {
  for (const auto& entry : values) {
    const std::string& name = entry.first;  // (clang 14 cannot capture a structured binding)
    const bool known = std::any_of(step.parameters.begin(), step.parameters.end(),
                                   [&](const LessonParameter& p) { return p.name == name; });
    if (!known) {
      std::string list;
      for (const auto& p : step.parameters) list += (list.empty() ? "" : ", ") + p.name;
      throw LessonError(lesson.file, "param " + name, 0,
                        "step " + std::to_string(step.number) + " has no parameter '" + name +
                            "' (it has: " + (list.empty() ? "none" : list) + ")");
    }
  }
  YAML::Node problem = loadYaml(step.problemYaml);  // an inline problem's text is a client's
  for (const auto& p : step.parameters) {
    const auto it = values.find(p.name);
    const double v = it == values.end() ? p.defaultValue : it->second;
    if (!p.choices.empty() && !(v >= 0 && v < static_cast<double>(p.choices.size()) && v == std::floor(v))) {
      std::string list;
      for (const auto& c : p.choices) list += (list.empty() ? "" : ", ") + c;
      throw LessonError(lesson.file, "param " + p.name, p.where.line,
                        "expected one of: " + list + " (or its index from 0)");
    }
    if (!std::isfinite(v) || v < p.min || v > p.max) {
      std::ostringstream os;
      os << "value " << v << " is outside [" << p.min << ", " << p.max << "]";
      throw LessonError(lesson.file, "param " + p.name, p.where.line, os.str());
    }
    for (const auto& key : p.keys) {
      YAML::Node n = nodeAt(problem, key);
      if (!n) throw LessonError(lesson.file, p.where.key, p.where.line, "no problem key " + key);
      if (p.choices.empty())
        n = v;
      else
        n = p.choices[static_cast<std::size_t>(v)];
    }
  }
  return emit(problem);
}

double parameterValue(const Lesson& lesson, const LessonStep& step, const std::string& name,
                      const std::string& text) {
  const auto p = std::find_if(step.parameters.begin(), step.parameters.end(),
                              [&](const LessonParameter& q) { return q.name == name; });
  if (p == step.parameters.end()) {
    std::string list;
    for (const auto& q : step.parameters) list += (list.empty() ? "" : ", ") + q.name;
    throw LessonError(lesson.file, "param " + name, 0,
                      "step " + std::to_string(step.number) + " has no parameter '" + name +
                          "' (it has: " + (list.empty() ? "none" : list) + ")");
  }
  if (!p->choices.empty()) {
    const auto c = std::find(p->choices.begin(), p->choices.end(), text);
    if (c != p->choices.end()) return static_cast<double>(c - p->choices.begin());
  }
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    std::string list;
    for (const auto& c : p->choices) list += (list.empty() ? "" : ", ") + c;
    throw LessonError(lesson.file, "param " + name, 0,
                      p->choices.empty() ? "expected a finite number, got '" + text + "'"
                                         : "expected one of: " + list + ", got '" + text + "'");
  }
  return v;
}

BuiltProblem buildStepProblem(const Lesson& lesson, const LessonStep& step,
                              const ParameterValues& values) {
  const std::string yaml = stepProblemYaml(lesson, step, values);
  try {
    return buildProblem(parseProblemString(yaml, step.problemBaseDir, step.problemSource));
  } catch (const ProblemError& e) {
    throw LessonError(lesson.file,
                      step.where.key + ".problem" + (e.key().empty() ? "" : "." + e.key()),
                      step.where.line, e.message());
  }
}

std::unique_ptr<solvers::SolverDDP> makeSolver(const BuiltProblem& b) {
  const auto& name = b.solver.name;
  std::unique_ptr<solvers::SolverDDP> s;
  if (name == "ddp") s = std::make_unique<solvers::SolverDDP>(b.problem);
  else if (name == "fddp") s = std::make_unique<solvers::SolverFDDP>(b.problem);
  else if (name == "box-fddp") s = std::make_unique<solvers::SolverBoxFDDP>(b.problem);
  else throw ProblemError("solver.name", 0, "unknown solver '" + name + "'");
  s->setOuterLoop(b.outer);
  // Each iterate's physical consistency (problem.hpp) when some knot holds a contact point.
  const auto held = heldPoints(b);
  if (std::any_of(held.begin(), held.end(), [](const auto& h) { return !h.empty(); })) {
    s->setIterateMeasure([model = b.model, held](const std::vector<VectorX>& xs, const std::vector<VectorX>&) {
      return physicalConsistency(*model, held, xs);
    });
  }
  return s;
}

namespace {

/// ‖x_{k+1} ⊖ f(x_k, u_k)‖∞ over the trajectory (and x_0 ⊖ x0).
double gapNorm(ocp::ShootingProblem& problem, const std::vector<VectorX>& xs,
               const std::vector<VectorX>& us) {
  problem.calc(xs, us);
  const auto& models = problem.runningModels();
  const int T = problem.T();
  double g = 0.0;
  VectorX d(models.empty() ? problem.terminalModel()->state().ndx() : models[0]->state().ndx());
  problem.terminalModel()->state().diff(problem.x0(), xs[0], d);
  g = d.lpNorm<Eigen::Infinity>();
  for (int k = 0; k < T; ++k) {
    const ocp::State& s = k + 1 < T ? models[k + 1]->state() : problem.terminalModel()->state();
    VectorX dk(s.ndx());
    s.diff(problem.runningDatas()[k]->xnext, xs[k + 1], dk);
    g = std::max(g, dk.lpNorm<Eigen::Infinity>());
  }
  return g;
}

CheckResult checkConverged(const CheckContext& ctx, const LessonCheck& c) {
  const double within = c.number("within", ctx.built.solver.maxIterations);
  const bool pass = ctx.result.converged && ctx.result.iterations <= within;
  return make(c, pass, ctx.result.iterations,
              std::string(ctx.result.converged ? "converged" : "did not converge") + " in " +
                  std::to_string(ctx.result.iterations) + " iterations (allowed " + fmt(within) + ")");
}

CheckResult checkIterations(const CheckContext& ctx, const LessonCheck& c) {
  const double n = c.number("value", 0);
  return make(c, ctx.result.iterations <= n, ctx.result.iterations,
              std::to_string(ctx.result.iterations) + " iterations ≤ " + fmt(n));
}

CheckResult checkFrame(const CheckContext& ctx, const LessonCheck& c) {
  const auto& frameArg = c.args.at("frame");
  const auto& target = c.args.at("target");
  const double tol = c.number("tolerance", 0);
  if (!target.isList || target.list.size() != 3)
    return make(c, false, NAN, "target must be a list of 3 numbers");
  std::vector<Vector3> ps;
  try {
    ps = framePositions(*ctx.built.model, frameArg.text, ctx.result.xs);
  } catch (const std::exception& e) {
    return make(c, false, NAN, std::string("frame '") + frameArg.text + "': " + e.what());
  }
  const Vector3 t(target.list[0], target.list[1], target.list[2]);
  const double dist = (ps.back() - t).norm();
  std::ostringstream os;
  os.precision(6);
  os << frameArg.text << " at [" << ps.back().transpose() << "], " << dist << " from target (tolerance "
     << tol << ")";
  return make(c, dist <= tol, dist, os.str());
}

CheckResult checkCost(const CheckContext& ctx, const LessonCheck& c) {
  const double v = c.number("value", 0);
  return make(c, ctx.result.cost < v, ctx.result.cost, "cost " + fmt(ctx.result.cost) + " < " + fmt(v));
}

CheckResult checkControl(const CheckContext& ctx, const LessonCheck& c) {
  const double v = c.number("value", 0);
  double m = 0.0;
  const Eigen::Index nu = ctx.built.actuation.nu();  // the torques (the single formulation's forces follow)
  for (const auto& u : ctx.result.us)
    if (u.size() > 0) m = std::max(m, u.head(std::min(nu, u.size())).lpNorm<Eigen::Infinity>());
  // at_least: a limit the solution must reach (a bound that is active), to within 1e-6 relative.
  const double least = c.number("at_least", -HUGE_VAL);
  const bool reached = m >= least * (1.0 - 1e-6);
  const bool below = m <= v * (1.0 + 1e-12);
  std::string d = "max |u| " + fmt(m) + (below ? " ≤ " : " > ") + fmt(v);
  if (least > -HUGE_VAL) d += std::string(reached ? ", reaches " : ", does not reach ") + fmt(least);
  return make(c, below && reached, m, d);
}

CheckResult checkGaps(const CheckContext& ctx, const LessonCheck& c) {
  const double v = c.number("value", 0);
  return make(c, ctx.result.gaps < v, ctx.result.gaps, "max gap " + fmt(ctx.result.gaps) + " < " + fmt(v));
}

/// The discrete Riccati recursion of the LQ approximation at the solution, computed here from
/// the problem's own derivatives (Fx, Fu, Lxx, Luu, Lxu, Lx, Lu), without regularisation, and
/// compared with the solver's last gains K, k (its backward pass at the same trajectory).
CheckResult checkRiccati(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 1e-8);
  auto& problem = *ctx.built.problem;
  const auto& xs = ctx.result.xs;
  const auto& us = ctx.result.us;
  problem.calc(xs, us);
  problem.calcDiff(xs, us);
  const int T = problem.T();
  const auto& datas = problem.runningDatas();
  const auto& dT = *problem.terminalData();
  MatrixX Vxx = dT.Lxx;
  VectorX Vx = dT.Lx;
  double err = 0.0;
  for (int k = T - 1; k >= 0; --k) {
    const auto& d = *datas[k];
    if (d.Fu.cols() == 0) {
      Vx = d.Lx + d.Fx.transpose() * Vx;
      Vxx = d.Lxx + d.Fx.transpose() * Vxx * d.Fx;
      continue;
    }
    const VectorX Qx = d.Lx + d.Fx.transpose() * Vx;
    const VectorX Qu = d.Lu + d.Fu.transpose() * Vx;
    const MatrixX Qxx = d.Lxx + d.Fx.transpose() * Vxx * d.Fx;
    const MatrixX Quu = d.Luu + d.Fu.transpose() * Vxx * d.Fu;
    const MatrixX Qux = d.Lxu.transpose() + d.Fu.transpose() * Vxx * d.Fx;
    const Eigen::LDLT<MatrixX> llt(Quu);
    const MatrixX K = -llt.solve(Qux);
    const VectorX j = -llt.solve(Qu);
    Vx = Qx + Qux.transpose() * j;
    Vxx = Qxx + Qux.transpose() * K;
    Vxx = 0.5 * (Vxx + Vxx.transpose()).eval();
    if (k < static_cast<int>(ctx.solver.K().size())) {
      const double scale = std::max(1.0, K.lpNorm<Eigen::Infinity>());
      err = std::max(err, (ctx.solver.K()[k] - K).lpNorm<Eigen::Infinity>() / scale);
      err = std::max(err, (ctx.solver.k()[k] - j).lpNorm<Eigen::Infinity>() /
                              std::max(1.0, j.lpNorm<Eigen::Infinity>()));
    }
  }
  return make(c, err <= tol, err,
              "max relative difference of K, k from the Riccati recursion " + fmt(err) +
                  " (tolerance " + fmt(tol) + ")");
}

/// "a → b → c" of at most `maxShown` values (then "… (N in all)"); runs of equal values are
/// written once with their count, "1e-06 ×15".
std::string sequence(const std::vector<double>& v, std::size_t maxShown = 14) {
  std::string out;
  std::size_t shown = 0, i = 0;
  while (i < v.size()) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[i]) ++j;
    if (shown == maxShown) {
      out += " → … (" + std::to_string(v.size()) + " in all)";
      break;
    }
    out += (out.empty() ? "" : " → ") + fmt(v[i]) + (j > i ? " ×" + std::to_string(j - i + 1) : "");
    ++shown;
    i = j + 1;
  }
  return out;
}

/// Backward passes rejected in the closing computeDirection (the one that confirmed convergence or
/// met the iteration limit): the solver's trace when it belongs to an iteration not recorded.
int closingBackwardFailures(const CheckContext& ctx) {
  const auto& t = ctx.solver.trace();
  return t.iter == static_cast<int>(ctx.result.traces.size()) ? t.backwardFailures : 0;
}

/// The regularisation rose above the value the solve started from (built.solver.regularization)
/// — a backward pass rejected for a Quu that is not positive definite, or a line search with no
/// accepted step, each multiply it by the solver's factor — and came down again: the final value
/// is below the peak. `min_backward_failures` asks that the rise came (at least partly) from
/// rejected backward passes.
CheckResult checkRegularizationRose(const CheckContext& ctx, const LessonCheck& c) {
  const auto& traces = ctx.result.traces;
  if (traces.empty()) return make(c, false, NAN, "no iteration recorded: nothing rose");
  const double initial = ctx.built.solver.regularization;
  const double minFailures = c.number("min_backward_failures", 0);
  double peak = initial;
  int failures = closingBackwardFailures(ctx), noStep = 0;
  std::string peakAt;
  std::vector<double> regs;
  for (const auto& t : traces) {
    regs.push_back(t.reg);
    if (t.reg > peak) {
      peak = t.reg;
      peakAt = " (in iteration " + std::to_string(t.iter) + ")";
    }
    if (t.regAfter > peak) {
      peak = t.regAfter;
      peakAt = " (set at the end of iteration " + std::to_string(t.iter) + ")";
    }
    failures += t.backwardFailures;
    noStep += t.accepted ? 0 : 1;
  }
  const double last = ctx.solver.reg();
  const bool rose = peak > initial, fell = last < peak, enough = failures >= minFailures;
  std::ostringstream os;
  os << "regularisation " << fmt(initial) << " → peak " << fmt(peak) << peakAt << " → final "
     << fmt(last) << "; backward passes rejected (Quu not positive definite): " << failures
     << ", line searches without an accepted step: " << noStep
     << "; reg per iteration: " << sequence(regs);
  if (!rose) os << " — it never rose above its initial value";
  else if (!fell) os << " — it did not come down again";
  if (!enough) os << " — fewer rejected backward passes than " << fmt(minFailures);
  return make(c, rose && fell && enough, peak, os.str());
}

/// The iteration (from 0) after which the gaps ‖fs‖∞ first fell below `tolerance` is `iteration`.
/// Fails when the initial guess had no gaps (nothing to close) or they never closed.
CheckResult checkGapsClosedAt(const CheckContext& ctx, const LessonCheck& c) {
  const auto& traces = ctx.result.traces;
  const double want = c.number("iteration", -1);
  const double tol = c.number("tolerance", 1e-9);
  if (traces.empty()) return make(c, false, NAN, "no iteration recorded");
  if (traces.front().gapNorm < tol)
    return make(c, false, NAN,
                "the initial guess has no gaps (‖fs‖∞ = " + fmt(traces.front().gapNorm) +
                    " < " + fmt(tol) + "): nothing to close");
  int closed = -1;
  std::vector<double> gaps{traces.front().gapNorm};
  for (const auto& t : traces) {
    gaps.push_back(t.gapNormAfter);
    if (t.gapNormAfter < tol) {
      closed = t.iter;
      break;
    }
  }
  const std::string history = "gaps ‖fs‖∞ " + sequence(gaps);
  if (closed < 0)
    return make(c, false, NAN,
                history + ": still open after " + std::to_string(traces.size()) +
                    " iterations (expected closed after iteration " + fmt(want) + ")");
  return make(c, closed == want, closed,
              history + ": closed after iteration " + std::to_string(closed) + " (expected " +
                  fmt(want) + ")");
}

/// Every iteration that starts with gaps g = ‖fs‖∞ > 0 ends with (1 − α) g (α = 0 when no step
/// was accepted): the largest relative deviation |g⁺ − (1 − α) g| / g is at most `tolerance`.
CheckResult checkGapsShrinkByStep(const CheckContext& ctx, const LessonCheck& c) {
  const double tol = c.number("tolerance", 1e-6);
  double worst = 0.0;
  int n = 0;
  std::string where;
  for (const auto& t : ctx.result.traces) {
    if (!(t.gapNorm > 0.0)) continue;
    ++n;
    const double expected = (1.0 - t.alpha) * t.gapNorm;
    const double dev = std::abs(t.gapNormAfter - expected) / t.gapNorm;
    if (dev > worst || where.empty()) {
      worst = std::max(worst, dev);
      where = "iteration " + std::to_string(t.iter) + ": α = " + fmt(t.alpha) + ", gaps " +
              fmt(t.gapNorm) + " → " + fmt(t.gapNormAfter) + " (1 − α times: " + fmt(expected) + ")";
    }
  }
  if (n == 0) return make(c, false, NAN, "no iteration started with gaps: nothing to shrink");
  return make(c, worst <= tol, worst,
              std::to_string(n) + " iterations started with gaps; largest relative deviation from "
                                  "(1 − α) × gap " + fmt(worst) + " (tolerance " + fmt(tol) +
                  "), at " + where);
}

std::map<std::string, CheckKind>& registryMut() {
  static std::map<std::string, CheckKind> r = {
      {"converged", {{}, {"within"}, checkConverged}},
      {"iterations_at_most", {{"value"}, {}, checkIterations}},
      {"final_frame_near", {{"frame", "target", "tolerance"}, {}, checkFrame}},
      {"cost_below", {{"value"}, {}, checkCost}},
      {"max_abs_control", {{"value"}, {"at_least"}, checkControl}},
      {"gaps_below", {{"value"}, {}, checkGaps}},
      {"matches_riccati", {{}, {"tolerance"}, checkRiccati}},
      {"regularization_rose", {{}, {"min_backward_failures"}, checkRegularizationRose}},
      {"gaps_closed_at", {{"iteration"}, {"tolerance"}, checkGapsClosedAt}},
      {"gaps_shrink_by_step", {{}, {"tolerance"}, checkGapsShrinkByStep}},
  };
  static const bool physics = (addPhysicsChecks(r), addContactChecks(r), addFormulationChecks(r),
                                addFloatingChecks(r), true);
  (void)physics;
  return r;
}

}  // namespace

void registerCheck(const std::string& name, CheckKind kind) { registryMut()[name] = std::move(kind); }
const std::map<std::string, CheckKind>& checkRegistry() { return registryMut(); }

LessonCheck resolveCheck(const Lesson& lesson, const LessonStep& step, const LessonCheck& check,
                         const ParameterValues& values) {
  const auto value = [&](const std::string& name, const std::string& key, int line) {
    for (const auto& p : step.parameters)
      if (p.name == name) {
        const auto it = values.find(name);
        return it == values.end() ? p.defaultValue : it->second;
      }
    throw LessonError(lesson.file, key, line,
                      "no parameter '" + name + "' in step " + std::to_string(step.number));
  };
  LessonCheck out = check;
  for (auto& [name, a] : out.args) {
    const std::string key = check.where.key + "." + name;
    if (!a.param.empty()) a.number = value(a.param, key, a.line);
    for (std::size_t i = 0; i < a.listParams.size() && i < a.list.size(); ++i)
      if (!a.listParams[i].empty())
        a.list[i] = value(a.listParams[i], key + "[" + std::to_string(i) + "]", a.line);
  }
  return out;
}

std::vector<CheckResult> runChecks(const Lesson& lesson, const LessonStep& step,
                                   const ParameterValues& values, const CheckContext& ctx) {
  const auto& registry = checkRegistry();
  std::vector<CheckResult> out;
  for (const auto& c : step.checks) {
    const auto it = registry.find(c.kind);
    if (it == registry.end()) {
      out.push_back({c.kind, false, NAN, "unknown check kind"});
      continue;
    }
    const LessonCheck resolved = resolveCheck(lesson, step, c, values);
    try {
      out.push_back(it->second.run(ctx, resolved));
    } catch (const Error& e) {  // a check that cannot be measured here fails, saying why
      out.push_back({c.kind, false, NAN, e.what()});
    }
  }
  return out;
}

StepResult evaluateStep(const Lesson& lesson, const LessonStep& step, const ParameterValues& values,
                        BuiltProblem& built, solvers::SolverDDP& solver, bool converged,
                        std::vector<solvers::IterationTrace> traces) {
  StepResult r;
  r.step = step.number;
  r.solver = built.solver.name;
  r.converged = converged;
  r.iterations = solver.iter();
  r.stop = solver.stop();
  r.xs = solver.xs();
  r.us = solver.us();
  r.cost = built.problem->calc(r.xs, r.us);
  r.gaps = gapNorm(*built.problem, r.xs, r.us);
  r.traces = std::move(traces);
  if (!converged) {
    r.failure = solvers::whyNotConverged(solver, built.solver.maxIterations);
    r.finite = !solvers::findNonFinite(solver).has_value();
  }
  const CheckContext ctx{built, solver, r, &lesson, &step, &values};
  r.checks = runChecks(lesson, step, values, ctx);
  r.figures = measureFigures(lesson, step, values, ctx);
  return r;
}

StepResult runStep(const Lesson& lesson, const LessonStep& step, const ParameterValues& values,
                   std::ostream* table, const AfterSolve* after) {
  BuiltProblem b = buildStepProblem(lesson, step, values);
  auto solver = makeSolver(b);
  solver->setThStop(b.solver.stop);
  std::vector<solvers::IterationTrace> traces;
  std::vector<std::shared_ptr<solvers::Callback>> callbacks{std::make_shared<TraceRecorder>(traces)};
  if (table) callbacks.push_back(std::make_shared<solvers::CallbackVerbose>(*table));
  solver->setCallbacks(std::move(callbacks));
  const bool feasible = b.solver.initialGuess == "rollout";
  const bool converged =
      solver->solve(b.xs0, b.us0, b.solver.maxIterations, feasible, b.solver.regularization);
  StepResult r = evaluateStep(lesson, step, values, b, *solver, converged, std::move(traces));
  if (after) (*after)(b, *solver);
  return r;
}

}  // namespace mcop::problem
