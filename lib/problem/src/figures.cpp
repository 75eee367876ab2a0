// Figures a lesson text quotes (lesson.hpp, LessonFigure): the measures, their comparison with
// the stored values, and the text's {{NAME}} placeholders.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "checks_internal.hpp"
#include "mcop/algorithms/kinematics.hpp"
#include "mcop/problem/lesson.hpp"

namespace mcop::problem {

namespace {

using Args = std::map<std::string, CheckArg>;

double num(const Args& a, const std::string& name, double fallback) {
  const auto it = a.find(name);
  return it != a.end() && it->second.isNumber ? it->second.number : fallback;
}
std::string str(const Args& a, const std::string& name) {
  const auto it = a.find(name);
  return it != a.end() ? it->second.text : std::string();
}

/// The trace of iteration `iteration` (NaN-signalling: throws when it does not exist).
const solvers::IterationTrace& traceAt(const CheckContext& ctx, const Args& a) {
  const double i = num(a, "iteration", -1);
  if (i < 0 || i >= static_cast<double>(ctx.result.traces.size()))
    throw Error("iteration " + std::to_string(static_cast<long long>(i)) + " did not run (" +
                std::to_string(ctx.result.traces.size()) + " iterations)");
  return ctx.result.traces[static_cast<std::size_t>(i)];
}

std::size_t knotAt(const Args& a, std::size_t count) {
  double k = num(a, "knot", -1);
  if (k < 0) k += static_cast<double>(count) + 1;  // −1: the last knot
  if (k < 0 || k >= static_cast<double>(count))
    throw Error("knot " + std::to_string(static_cast<long long>(num(a, "knot", -1))) +
                " does not exist (" + std::to_string(count) + " knots)");
  return static_cast<std::size_t>(k);
}

/// The trial of a trace with step `alpha` (default: the first one tried).
const solvers::LineSearchTrial& trialAt(const solvers::IterationTrace& t, const Args& a) {
  if (t.trials.empty()) throw Error("iteration " + std::to_string(t.iter) + " tried no step");
  const double alpha = num(a, "alpha", NAN);
  if (std::isnan(alpha)) return t.trials.front();
  for (const auto& trial : t.trials)
    if (std::abs(trial.alpha - alpha) <= 1e-12 * alpha) return trial;
  throw Error("iteration " + std::to_string(t.iter) + " did not try α = " + std::to_string(alpha));
}

double eigenExtreme(const MatrixX& m, bool largest) {
  if (m.size() == 0) throw Error("the matrix is empty (a knot without controls?)");
  const Eigen::SelfAdjointEigenSolver<MatrixX> es(0.5 * (m + m.transpose()), Eigen::EigenvaluesOnly);
  return largest ? es.eigenvalues().maxCoeff() : es.eigenvalues().minCoeff();
}

std::map<std::string, FigureMeasure> makeMeasures() {
  std::map<std::string, FigureMeasure> m;
  const auto add = [&m](const std::string& name, std::vector<std::string> req, std::vector<std::string> opt,
                        std::function<double(const CheckContext&, const Args&)> f) {
    m[name] = FigureMeasure{std::move(req), std::move(opt), std::move(f)};
  };
  // The run as a whole.
  add("iterations", {}, {}, [](const CheckContext& c, const Args&) { return double(c.result.iterations); });
  add("converged", {}, {}, [](const CheckContext& c, const Args&) { return c.result.converged ? 1.0 : 0.0; });
  add("cost", {}, {}, [](const CheckContext& c, const Args&) { return c.result.cost; });
  add("gaps", {}, {}, [](const CheckContext& c, const Args&) { return c.result.gaps; });
  // Sizes: the velocity (tangent) dimension and the controls of the first knot.
  add("nv", {}, {}, [](const CheckContext& c, const Args&) { return double(c.built.model->nv); });
  add("nu", {}, {}, [](const CheckContext& c, const Args&) { return double(c.built.actuation.nu()); });
  add("max_abs_control", {}, {}, [](const CheckContext& c, const Args&) {
    double m = 0.0;
    const Eigen::Index nu = c.built.actuation.nu();  // torques only (single formulation: forces follow)
    for (const auto& u : c.result.us)
      if (u.size()) m = std::max(m, u.head(std::min(nu, u.size())).lpNorm<Eigen::Infinity>());
    return m;
  });
  // The initial iterate (the guess), as the table's `init` row shows it.
  add("initial_cost", {}, {}, [](const CheckContext& c, const Args&) {
    if (c.result.traces.empty()) throw Error("no iteration ran");
    return c.result.traces.front().cost;
  });
  add("initial_gaps", {}, {}, [](const CheckContext& c, const Args&) {
    if (c.result.traces.empty()) throw Error("no iteration ran");
    return c.result.traces.front().gapNorm;
  });
  // One iteration (0-based), in the table's definitions (callback.hpp): after its step.
  add("cost_after", {"iteration"}, {}, [](const CheckContext& c, const Args& a) { return traceAt(c, a).costAfter; });
  add("gaps_after", {"iteration"}, {}, [](const CheckContext& c, const Args& a) { return traceAt(c, a).gapNormAfter; });
  add("alpha", {"iteration"}, {}, [](const CheckContext& c, const Args& a) {
    const auto& t = traceAt(c, a);
    return t.accepted ? t.alpha : 0.0;
  });
  add("stop", {"iteration"}, {}, [](const CheckContext& c, const Args& a) { return traceAt(c, a).stop; });
  add("reg", {"iteration"}, {}, [](const CheckContext& c, const Args& a) { return traceAt(c, a).reg; });
  add("expected_reduction", {"iteration"}, {"alpha"},
      [](const CheckContext& c, const Args& a) { return trialAt(traceAt(c, a), a).expected; });
  add("actual_reduction", {"iteration"}, {"alpha"},
      [](const CheckContext& c, const Args& a) { return trialAt(traceAt(c, a), a).actual; });
  // A knot's summary of an iteration's backward pass (the inspector's rows).
  add("knot", {"iteration", "knot", "field"}, {}, [](const CheckContext& c, const Args& a) {
    const auto& t = traceAt(c, a);
    const auto& k = t.knots[knotAt(a, t.knots.size())];
    const std::string f = str(a, "field");
    if (f == "kNorm") return k.kNorm;
    if (f == "KNorm") return k.KNorm;
    if (f == "QuNorm") return k.QuNorm;
    if (f == "QuuMinDiag") return k.QuuMinDiag;
    if (f == "VxNorm") return k.VxNorm;
    if (f == "gap") return k.gapNorm;
    throw Error("unknown field '" + f + "' (kNorm, KNorm, QuNorm, QuuMinDiag, VxNorm, gap)");
  });
  // The regularisation over the run.
  add("reg_peak", {}, {}, [](const CheckContext& c, const Args&) {
    double p = c.built.solver.regularization;
    for (const auto& t : c.result.traces) p = std::max({p, t.reg, t.regAfter});
    return p;
  });
  add("reg_final", {}, {}, [](const CheckContext& c, const Args&) {
    return c.result.traces.empty() ? c.built.solver.regularization : c.result.traces.back().regAfter;
  });
  add("backward_failures", {}, {}, [](const CheckContext& c, const Args&) {
    int n = 0;
    for (const auto& t : c.result.traces) n += t.backwardFailures;
    const auto& last = c.solver.trace();  // the closing backward pass, not among the traces
    if (last.iter == static_cast<int>(c.result.traces.size())) n += last.backwardFailures;
    return double(n);
  });
  add("failed_line_searches", {}, {}, [](const CheckContext& c, const Args&) {
    return double(std::count_if(c.result.traces.begin(), c.result.traces.end(),
                                [](const solvers::IterationTrace& t) { return !t.accepted; }));
  });
  add("gaps_closed_after", {}, {"tolerance"}, [](const CheckContext& c, const Args& a) {
    const double tol = num(a, "tolerance", 1e-9);
    for (const auto& t : c.result.traces)
      if (t.gapNormAfter < tol) return double(t.iter);
    return -1.0;
  });
  // The last backward pass's matrices (the one that confirmed convergence or met the limit).
  add("vxx_max_eig", {"knot"}, {}, [](const CheckContext& c, const Args& a) {
    return eigenExtreme(c.solver.Vxx()[knotAt(a, c.solver.Vxx().size())], true);
  });
  add("quu_min_eig", {"knot"}, {}, [](const CheckContext& c, const Args& a) {
    return eigenExtreme(c.solver.Quu()[knotAt(a, c.solver.Quu().size())], false);
  });
  add("K_norm", {"knot"}, {}, [](const CheckContext& c, const Args& a) {
    return c.solver.K()[knotAt(a, c.solver.K().size())].norm();
  });
  add("k_norm", {"knot"}, {}, [](const CheckContext& c, const Args& a) {
    return c.solver.k()[knotAt(a, c.solver.k().size())].norm();
  });
  add("K_norm_argmax", {}, {}, [](const CheckContext& c, const Args&) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < c.solver.K().size(); ++k)
      if (c.solver.K()[k].norm() > c.solver.K()[best].norm()) best = k;
    return double(best);
  });
  add("K_norm_max", {}, {}, [](const CheckContext& c, const Args&) {
    double m = 0.0;
    for (const auto& K : c.solver.K()) m = std::max(m, K.norm());
    return m;
  });
  // Where a frame ends (world frame, the last knot), and its distance to a target.
  add("final_frame_distance", {"frame", "target"}, {}, [](const CheckContext& c, const Args& a) {
    const Model& model = *c.built.model;
    const auto it = a.find("target");
    if (it == a.end() || !it->second.isList || it->second.list.size() != 3)
      throw Error("target must be [x, y, z]");
    Data d(model);
    const auto id = static_cast<std::size_t>(model.getFrameId(str(a, "frame")));
    forwardKinematics(model, d, c.result.xs.back().head(model.nq));
    updateFramePlacements(model, d);
    return (d.oMf[id].p - Vector3(it->second.list[0], it->second.list[1], it->second.list[2])).norm();
  });
  // Where a frame ends (world frame, the last knot).
  add("final_frame", {"frame", "axis"}, {}, [](const CheckContext& c, const Args& a) {
    const Model& model = *c.built.model;
    const std::string axis = str(a, "axis");
    const int i = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
    if (i < 0) throw Error("axis must be x, y or z, got '" + axis + "'");
    Data d(model);
    const auto id = static_cast<std::size_t>(model.getFrameId(str(a, "frame")));
    forwardKinematics(model, d, c.result.xs.back().head(model.nq));
    updateFramePlacements(model, d);
    return d.oMf[id].p[i];
  });
  addContactMeasures(m);
  addFormulationMeasures(m);
  addFloatingMeasures(m);
  return m;
}

}  // namespace

const std::map<std::string, FigureMeasure>& figureMeasures() {
  static const std::map<std::string, FigureMeasure> measures = makeMeasures();
  return measures;
}

ParameterValues figureValues(const LessonStep& step, const LessonFigure& figure) {
  ParameterValues v;
  for (const auto& p : step.parameters) v[p.name] = p.defaultValue;
  for (const auto& [n, x] : figure.params) v[n] = x;
  return v;
}

bool figureApplies(const LessonStep& step, const LessonFigure& figure, const ParameterValues& values) {
  for (const auto& [name, want] : figureValues(step, figure)) {
    const auto it = values.find(name);
    double have = 0.0;
    if (it != values.end()) {
      have = it->second;
    } else {
      for (const auto& p : step.parameters)
        if (p.name == name) have = p.defaultValue;
    }
    if (!(std::abs(have - want) <= 1e-12 * std::max(1.0, std::abs(want)))) return false;
  }
  return true;
}

std::vector<FigureResult> measureFigures(const Lesson& lesson, const LessonStep& step,
                                         const ParameterValues& values, const CheckContext& ctx) {
  std::vector<FigureResult> out;
  for (const auto& f : step.figures) {
    FigureResult r;
    r.name = f.name;
    r.expected = f.value;
    r.tolerance = f.tolerance;
    r.compare = f.compare;
    r.params = f.params;
    r.measured = NAN;
    r.applies = figureApplies(step, f, values);
    if (!r.applies) {
      std::string at;
      for (const auto& [n, v] : f.params) at += (at.empty() ? "" : ", ") + n + " = " + fmt(v);
      r.detail = "measured at " + at;
      out.push_back(std::move(r));
      continue;
    }
    try {
      if (const auto m = figureMeasures().find(f.measure); m != figureMeasures().end()) {
        r.measured = m->second.run(ctx, f.args);
      } else {
        LessonCheck check;
        check.kind = f.measure;
        check.args = f.args;
        check.where = f.where;
        check = resolveCheck(lesson, step, check, values);
        r.measured = checkRegistry().at(f.measure).run(ctx, check).measured;
      }
      const double d = r.measured - f.value;
      r.passed = f.compare == "at_most"    ? d <= f.tolerance
                 : f.compare == "at_least" ? d >= -f.tolerance
                                           : std::abs(d) <= f.tolerance;
      const char* rel = f.compare == "at_most" ? " ≤ " : f.compare == "at_least" ? " ≥ " : " = ";
      r.detail = f.measure + " " + fmt(r.measured) + (r.passed ? "" : " ≠") + "; the text says" + rel +
                 f.valueText + " ± " + fmt(f.tolerance);
    } catch (const std::exception& e) {
      r.passed = false;
      r.detail = f.measure + ": " + e.what();
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::string renderFigures(const LessonStep& step, const std::string& text, const std::string& file,
                          int firstLine, const std::string& yamlFile) {
  std::string out;
  out.reserve(text.size());
  std::vector<bool> quoted(step.figures.size(), false);
  int line = firstLine;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "{{") == 0) {
      const auto end = text.find("}}", i + 2);
      if (end == std::string::npos) throw LessonError(file, "{{", line, "a '{{' without its '}}'");
      const std::string name = text.substr(i + 2, end - i - 2);
      const auto f = std::find_if(step.figures.begin(), step.figures.end(),
                                  [&](const LessonFigure& g) { return g.name == name; });
      if (f == step.figures.end())
        throw LessonError(file, "{{" + name + "}}", line,
                          "no figure '" + name + "' in step " + std::to_string(step.number) +
                              "'s figures (lesson.yaml)");
      quoted[static_cast<std::size_t>(f - step.figures.begin())] = true;
      out += f->text;
      i = end + 2;
      continue;
    }
    if (text[i] == '\n') ++line;
    out += text[i++];
  }
  for (std::size_t k = 0; k < quoted.size(); ++k)
    if (!quoted[k])
      throw LessonError(yamlFile, step.figures[k].where.key, step.figures[k].where.line,
                        "figure '" + step.figures[k].name + "' is not quoted in step " +
                            std::to_string(step.number) + "'s text (write {{" + step.figures[k].name + "}})");
  return out;
}

}  // namespace mcop::problem
