// Lessons (mcop/problem/lesson.hpp): every check kind has a fixture that makes it FAIL (so none
// passes vacuously), and malformed lessons give file, key and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mcop/box2d/problem_replay.hpp"

#include "mcop/problem/lesson.hpp"

namespace {

using namespace mcop::problem;

const std::string kDir = std::string(MCOP_SOURCE_DIR) + "/lessons/01-bellman";

/// A one-step point-mass lesson (LQ, DDP) with `checks` (YAML flow list items, one per line)
/// and solver options `solver`.
std::string pointMass(const std::string& checks,
                      const std::string& solver = "{name: ddp, max_iterations: 10, regularization: 0}") {
  return "id: t\ntitle: T\nsummary: S\nsteps:\n"
         "  - problem:\n"
         "      robot: {urdf: ../../assets/robots/point_mass.urdf}\n"
         "      horizon: {knots: 20, dt: 0.05}\n"
         "      initial_state: {q: [0.0], v: [0.0]}\n"
         "      costs:\n"
         "        - {type: state, reference: [1.0, 0.0], weight: 1.0}\n"
         "        - {type: control, weight: 0.1}\n"
         "        - {type: state, reference: [1.0, 0.0], weight: 100.0, stage: terminal}\n"
         "      solver: " + solver + "\n"
         "    parameters:\n"
         "      - {name: target, keys: [\"costs[0].reference[0]\", \"costs[2].reference[0]\"],"
         " default: 1.0, min: -2.0, max: 2.0, unit: m, meaning: goal}\n"
         "    checks:\n" + checks;
}

CheckResult runOne(const std::string& check, const std::string& solver =
                                                 "{name: ddp, max_iterations: 10, regularization: 0}") {
  const Lesson L = loadLessonString(pointMass("      - " + check + "\n", solver), kDir, "t.yaml");
  const StepResult r = runStep(L, L.steps.at(0));
  EXPECT_EQ(r.checks.size(), 1u);
  return r.checks.at(0);
}

TEST(Lesson, PointMassChecksPass) {
  const Lesson L = loadLessonString(
      pointMass("      - {kind: converged, within: 1}\n"
                "      - {kind: iterations_at_most, value: 1}\n"
                "      - {kind: matches_riccati, tolerance: 1.0e-8}\n"
                "      - {kind: gaps_below, value: 1.0e-9}\n"
                "      - {kind: cost_below, value: 100}\n"
                "      - {kind: max_abs_control, value: 100}\n"
                "      - {kind: final_frame_near, frame: mass, target: [1, 0, 0], tolerance: 0.2}\n"),
      kDir, "t.yaml");
  const StepResult r = runStep(L, L.steps.at(0));
  for (const auto& c : r.checks) EXPECT_TRUE(c.passed) << c.kind << ": " << c.detail;
  EXPECT_TRUE(r.passed());
}

TEST(Lesson, ParameterMovesTheTarget) {
  const Lesson L = loadLessonString(
      pointMass("      - {kind: final_frame_near, frame: mass, target: [-1, 0, 0], tolerance: 0.2}\n"),
      kDir, "t.yaml");
  EXPECT_FALSE(runStep(L, L.steps[0]).passed());
  EXPECT_TRUE(runStep(L, L.steps[0], {{"target", -1.0}}).passed());
  EXPECT_THROW(runStep(L, L.steps[0], {{"target", 5.0}}), LessonError);   // outside [min, max]
  EXPECT_THROW(runStep(L, L.steps[0], {{"nope", 0.0}}), LessonError);     // unknown parameter
}

TEST(LessonChecksFail, Converged) {
  // Nonzero initial regularisation: the LQ problem needs more than one iteration.
  const auto c = runOne("{kind: converged, within: 1}", "{name: ddp, max_iterations: 10, regularization: 10}");
  EXPECT_FALSE(c.passed) << c.detail;
  const auto d = runOne("{kind: converged}", "{name: ddp, max_iterations: 0, regularization: 0}");
  EXPECT_FALSE(d.passed) << d.detail;  // no iterations allowed: not converged
}

TEST(LessonChecksFail, IterationsAtMost) {
  const auto c = runOne("{kind: iterations_at_most, value: 1}", "{name: ddp, max_iterations: 50, regularization: 10}");
  EXPECT_FALSE(c.passed) << c.detail;
  EXPECT_GT(c.measured, 1.0);
}

TEST(LessonChecksFail, FinalFrameNear) {
  const auto c = runOne("{kind: final_frame_near, frame: mass, target: [0, 0, 1], tolerance: 0.1}");
  EXPECT_FALSE(c.passed) << c.detail;
  EXPECT_GT(c.measured, 1.0);
  const auto d = runOne("{kind: final_frame_near, frame: nowhere, target: [1, 0, 0], tolerance: 0.1}");
  EXPECT_FALSE(d.passed) << d.detail;
}

TEST(LessonChecksFail, CostBelow) {
  const auto c = runOne("{kind: cost_below, value: 1.0e-3}");
  EXPECT_FALSE(c.passed) << c.detail;
}

TEST(LessonChecksFail, MaxAbsControl) {
  const auto c = runOne("{kind: max_abs_control, value: 0.01}");
  EXPECT_FALSE(c.passed) << c.detail;
  EXPECT_GT(c.measured, 0.01);
}

TEST(LessonChecksFail, GapsBelow) {
  // FDDP stopped before any iteration keeps the gaps of the zero guess; the mass starts moving
  // (v = 1), so xs = x0 repeated is not a trajectory of the dynamics.
  const std::string yaml = pointMass("      - {kind: gaps_below, value: 1.0e-9}\n",
                                     "{name: fddp, max_iterations: 0, initial_guess: zero}");
  std::string moving = yaml;
  moving.replace(moving.find("v: [0.0]"), 8, "v: [1.0]");
  const Lesson L = loadLessonString(moving, kDir, "t.yaml");
  const auto r = runStep(L, L.steps[0]);
  EXPECT_FALSE(r.checks.at(0).passed) << r.checks.at(0).detail;
  EXPECT_GT(r.checks.at(0).measured, 1e-3);
}

TEST(LessonChecksFail, MatchesRiccati) {
  // Regularised gains (stopped after one iteration) are not the Riccati gains.
  const auto c = runOne("{kind: matches_riccati, tolerance: 1.0e-8}",
                        "{name: ddp, max_iterations: 1, regularization: 10}");
  EXPECT_FALSE(c.passed) << c.detail;
}

// ---- parameter references in check arguments ---------------------------------------------

TEST(LessonParamRef, TargetFollowsTheParameter) {
  const Lesson L = loadLessonString(
      pointMass("      - {kind: final_frame_near, frame: mass, target: [{param: target}, 0, 0],"
                " tolerance: 0.2}\n"),
      kDir, "t.yaml");
  const auto& arg = L.steps[0].checks[0].args.at("target");
  ASSERT_EQ(arg.listParams.size(), 3u);
  EXPECT_EQ(arg.listParams[0], "target");
  EXPECT_EQ(arg.list[0], 1.0);  // the default stands in until the checks run
  for (const double t : {1.0, -1.0, 2.0}) {
    const LessonCheck c = resolveCheck(L, L.steps[0], L.steps[0].checks[0], {{"target", t}});
    EXPECT_EQ(c.args.at("target").list, (std::vector<double>{t, 0.0, 0.0}));
    const StepResult r = runStep(L, L.steps[0], {{"target", t}});
    ASSERT_EQ(r.checks.size(), 1u);
    EXPECT_TRUE(r.checks[0].passed) << "target " << t << ": " << r.checks[0].detail;
    EXPECT_LT(r.checks[0].measured, 0.2);
  }
}

TEST(LessonParamRef, ScalarReference) {
  const Lesson L = loadLessonString(pointMass("      - {kind: cost_below, value: {param: target}}\n"),
                                    kDir, "t.yaml");
  const auto& arg = L.steps[0].checks[0].args.at("value");
  EXPECT_EQ(arg.param, "target");
  EXPECT_TRUE(arg.isNumber);
  EXPECT_EQ(resolveCheck(L, L.steps[0], L.steps[0].checks[0], {{"target", -1.5}}).number("value", 0),
            -1.5);
  EXPECT_EQ(resolveCheck(L, L.steps[0], L.steps[0].checks[0]).number("value", 0), 1.0);
  // cost ≥ 0, so "cost below −1.5" fails: the resolved value is what the check compares with.
  const StepResult r = runStep(L, L.steps[0], {{"target", -1.5}});
  EXPECT_FALSE(r.checks.at(0).passed) << r.checks[0].detail;
  EXPECT_NE(r.checks[0].detail.find("-1.5"), std::string::npos) << r.checks[0].detail;
}

// ---- checks on the iteration traces ---------------------------------------------------------

/// Lesson 03 (the two-link pendulum steps), from the source tree.
Lesson forwardPassLesson() { return loadLesson(std::string(MCOP_SOURCE_DIR) + "/lessons/03-forward-pass"); }

LessonCheck makeCheck(const std::string& kind, std::map<std::string, double> numbers = {}) {
  LessonCheck c;
  c.kind = kind;
  c.where = {"test", 0};
  for (const auto& [name, v] : numbers) {
    CheckArg a;
    a.isNumber = true;
    a.number = v;
    a.text = std::to_string(v);
    c.args[name] = a;
  }
  return c;
}

TEST(LessonTraces, OnePerIteration) {
  const auto L = loadLessonString(pointMass("      - {kind: converged}\n",
                                            "{name: ddp, max_iterations: 50, regularization: 10}"),
                                  kDir, "t.yaml");
  const StepResult r = runStep(L, L.steps[0]);
  ASSERT_EQ(static_cast<int>(r.traces.size()), r.iterations);
  for (int i = 0; i < r.iterations; ++i) EXPECT_EQ(r.traces[i].iter, i);
  EXPECT_EQ(r.traces.front().reg, 10.0);
}

TEST(LessonChecks, RegularizationRoseOnTheTwoLinkPendulum) {
  const Lesson L = forwardPassLesson();
  const StepResult r = runStep(L, L.steps.at(0));
  ASSERT_TRUE(r.passed());
  ASSERT_FALSE(r.traces.empty());
  EXPECT_EQ(r.traces[0].backwardFailures, 1);  // Quu singular at reg 0: Cholesky fails
  EXPECT_EQ(r.traces[0].reg, 1e-9);            // …so reg jumps from 0 to its minimum
  EXPECT_FALSE(r.traces[0].accepted);          // and the line search still finds no step
}

TEST(LessonChecksFail, RegularizationRose) {
  // LQ point mass, reg 0: full Newton steps, the regularisation never moves.
  const auto a = runOne("{kind: regularization_rose}");
  EXPECT_FALSE(a.passed) << a.detail;
  EXPECT_NE(a.detail.find("never rose"), std::string::npos) << a.detail;
  // From 10 it only falls.
  const auto b = runOne("{kind: regularization_rose}", "{name: ddp, max_iterations: 50, regularization: 10}");
  EXPECT_FALSE(b.passed) << b.detail;
  EXPECT_EQ(b.measured, 10.0);
  // No iteration at all.
  const auto c = runOne("{kind: regularization_rose}", "{name: ddp, max_iterations: 0, regularization: 0}");
  EXPECT_FALSE(c.passed) << c.detail;
  // Rises and stays: only a terminal cost and a free control, reg 0 → the Cholesky factorisation of
  // the singular Quu fails, reg jumps to its minimum 1e-9 and full steps cannot lower it further.
  std::string y = pointMass("      - {kind: regularization_rose}\n");
  const std::string runningState = "{type: state, reference: [1.0, 0.0], weight: 1.0}";
  const std::string control = "{type: control, weight: 0.1}";
  y.replace(y.find(runningState), runningState.size(), "{type: state, reference: [1.0, 0.0], weight: 0.0}");
  y.replace(y.find(control), control.size(), "{type: control, weight: 0.0}");
  const Lesson Ld = loadLessonString(y, kDir, "t.yaml");
  const StepResult d = runStep(Ld, Ld.steps[0]);
  ASSERT_FALSE(d.traces.empty());
  EXPECT_GE(d.traces[0].backwardFailures, 1);
  EXPECT_FALSE(d.checks.at(0).passed) << d.checks[0].detail;
  EXPECT_NE(d.checks[0].detail.find("did not come down"), std::string::npos) << d.checks[0].detail;
  // Rises and falls from line searches alone (initial reg 1e-9: Quu + 1e-9 I is positive
  // definite), so asking for a rejected backward pass fails.
  const Lesson L = forwardPassLesson();
  LessonStep step = L.steps.at(0);
  step.checks = {makeCheck("regularization_rose"),
                 makeCheck("regularization_rose", {{"min_backward_failures", 1}})};
  const StepResult e = runStep(L, step, {{"initial_regularization", 1e-9}});
  EXPECT_TRUE(e.checks.at(0).passed) << e.checks[0].detail;
  EXPECT_FALSE(e.checks.at(1).passed) << e.checks[1].detail;
}

TEST(LessonChecksFail, GapsClosedAt) {
  // A rollout guess has no gaps to close.
  const auto a = runOne("{kind: gaps_closed_at, iteration: 0}");
  EXPECT_FALSE(a.passed) << a.detail;
  EXPECT_NE(a.detail.find("no gaps"), std::string::npos) << a.detail;
  // A moving mass with the zero guess: the LQ step is a full one and closes the gaps at once.
  std::string y = pointMass("      - {kind: gaps_closed_at, iteration: 1}\n"
                            "      - {kind: gaps_closed_at, iteration: 0}\n",
                            "{name: fddp, max_iterations: 10, initial_guess: zero, regularization: 0}");
  y.replace(y.find("v: [0.0]"), 8, "v: [1.0]");
  const Lesson L = loadLessonString(y, kDir, "t.yaml");
  const StepResult r = runStep(L, L.steps[0]);
  EXPECT_FALSE(r.checks.at(0).passed) << r.checks[0].detail;
  EXPECT_EQ(r.checks[0].measured, 0.0);
  EXPECT_TRUE(r.checks.at(1).passed) << r.checks[1].detail;
  // No iteration: never closed.
  std::string z = y;
  z.replace(z.find("max_iterations: 10"), 18, "max_iterations: 0");
  const Lesson Lz = loadLessonString(z, kDir, "t.yaml");
  EXPECT_FALSE(runStep(Lz, Lz.steps[0]).checks.at(1).passed);
}

TEST(LessonChecksFail, GapsShrinkByStep) {
  const auto a = runOne("{kind: gaps_shrink_by_step}");  // feasible guess: no gaps
  EXPECT_FALSE(a.passed) << a.detail;
  // DDP from the infeasible guess of lesson 03: its first step (α = ½) closes every gap at once.
  const Lesson L = forwardPassLesson();
  LessonStep ddp = L.steps.at(1);
  ASSERT_EQ(ddp.title, "DDP from an infeasible guess");
  ddp.checks = {makeCheck("gaps_shrink_by_step")};
  const StepResult r = runStep(L, ddp);
  ASSERT_FALSE(r.traces.empty());
  EXPECT_LT(r.traces[0].alpha, 1.0);
  EXPECT_EQ(r.traces[0].gapNormAfter, 0.0);
  EXPECT_FALSE(r.checks.at(0).passed) << r.checks[0].detail;
  EXPECT_NEAR(r.checks[0].measured, 1.0 - r.traces[0].alpha, 1e-12);
}

TEST(LessonRegistry, CustomKind) {
  registerCheck("always_fails", CheckKind{{}, {}, [](const CheckContext&, const LessonCheck& c) {
                                            return CheckResult{c.kind, false, 0.0, "never"};
                                          }});
  const auto c = runOne("{kind: always_fails}");
  EXPECT_FALSE(c.passed);
}

/// The LessonError of loading `yaml`, checked for key and line.
void expectError(const std::string& yaml, const std::string& key, int line, const std::string& text) {
  try {
    loadLessonString(yaml, kDir, "bad.yaml");
    FAIL() << "no error for " << key;
  } catch (const LessonError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(LessonMalformed, UnknownKey) {
  std::string y = pointMass("      - {kind: converged}\n");
  y.replace(y.find("    checks:"), 0, "    chekcs: []\n");
  expectError(y, "steps[0].chekcs", 16, "unknown key");
  expectError("id: a\ntitle: b\nsummary: c\nstesp: []\n", "stesp", 4, "unknown key");
}

TEST(LessonMalformed, MissingProblem) {
  expectError("id: a\ntitle: b\nsummary: c\nsteps:\n  - checks: []\n", "steps[0].problem", 5,
              "missing problem");
  expectError("id: a\ntitle: b\nsummary: c\nsteps:\n  - problem: nothere.yaml\n", "steps[0].problem", 5,
              "no problem file");
}

TEST(LessonMalformed, DefaultOutsideRange) {
  std::string y = pointMass("      - {kind: converged}\n");
  y.replace(y.find("default: 1.0"), 12, "default: 7.0");
  expectError(y, "steps[0].parameters[0].default", 15, "outside [-2.0, 2.0]");
}

TEST(LessonMalformed, UnknownCheckKindAndBadKey) {
  expectError(pointMass("      - {kind: convergd}\n"), "steps[0].checks[0].kind", 17, "unknown check kind");
  std::string y = pointMass("      - {kind: converged}\n");
  y.replace(y.find("costs[0].reference[0]"), 21, "costs[9].reference[0]");
  expectError(y, "steps[0].parameters[0].keys[0]", 15, "no key 'costs[9].reference[0]'");
}

TEST(LessonMalformed, UnknownParameterReference) {
  expectError(pointMass("      - {kind: final_frame_near, frame: mass, target: [{param: tagret}, 0, 0],"
                        " tolerance: 0.1}\n"),
              "steps[0].checks[0].target[0]", 17, "no parameter 'tagret' in this step (it has: target)");
  expectError(pointMass("      - {kind: cost_below, value: {param: nope}}\n"), "steps[0].checks[0].value", 17,
              "no parameter 'nope'");
  expectError(pointMass("      - {kind: cost_below, value: {parm: target}}\n"), "steps[0].checks[0].value", 17,
              "expected a number or a parameter reference {param: NAME}");
}

TEST(LessonCatalog, MalformedLessonReportedOthersListed) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / "mcop_lesson_catalog_test";
  fs::remove_all(root);
  fs::create_directories(root / "01-good");
  fs::create_directories(root / "02-bad");
  std::string good = pointMass("      - {kind: converged}\n");
  good.replace(good.find("../../assets"), 12, std::string(MCOP_SOURCE_DIR) + "/assets");
  std::ofstream(root / "01-good" / "lesson.yaml") << good;
  std::ofstream(root / "02-bad" / "lesson.yaml") << "id: bad\ntitle: b\nsummary: c\nsteps:\n  - {}\n";
  const auto cat = listLessons(root.string());
  ASSERT_EQ(cat.lessons.size(), 1u);
  EXPECT_EQ(cat.lessons[0].id, "t");
  ASSERT_EQ(cat.errors.size(), 1u);
  EXPECT_EQ(cat.errors[0].key(), "steps[0].problem");
  EXPECT_EQ(cat.errors[0].line(), 5);
  fs::remove_all(root);
}

// ---- figures the text quotes (issue 13) --------------------------------------------------------

/// A lesson folder with `yaml` (pointMass + figures) and `md`; returns its path.
std::string lessonFolder(const std::string& name, const std::string& figures, const std::string& md) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("mcop_figures_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string y = pointMass("      - {kind: converged}\n") + figures;
  y.replace(y.find("../../assets"), 12, std::string(MCOP_SOURCE_DIR) + "/assets");
  std::ofstream(dir / "lesson.yaml") << y;
  std::ofstream(dir / "lesson.md") << md;
  return dir.string();
}

TEST(LessonFigures, RenderedMeasuredAndCompared) {
  const std::string dir = lessonFolder(
      "ok",
      "    figures:\n"
      "      iterations: {measure: iterations, value: 1, text: one}\n"
      "      end: {measure: final_frame, frame: mass, axis: x, value: 0.7}\n"
      "      wrong: {measure: cost, value: 1.0e-6, text: \"10^{-6}\"}\n"
      "      bound: {measure: matches_riccati, value: 1.0e-12, compare: at_most, tolerance: 0}\n"
      "      at2: {measure: final_frame, frame: mass, axis: x, value: 1.4, params: {target: 2.0}}\n",
      "# T\n\n## Step\n\nIt takes {{iterations}} iteration and ends at {{end}} m; cost ${{wrong}}$,\n"
      "round-off {{bound}}; at 2 m it ends at {{at2}} m.\n");
  const Lesson L = loadLesson(dir);
  const auto& st = L.steps.at(0);
  EXPECT_NE(st.text.find("It takes one iteration and ends at 0.7 m; cost $10^{-6}$"), std::string::npos) << st.text;
  ASSERT_EQ(st.figures.size(), 5u);
  EXPECT_DOUBLE_EQ(st.figures[1].tolerance, 0.05);   // "0.7": half a unit of its last digit
  EXPECT_DOUBLE_EQ(st.figures[2].tolerance, 5e-8);   // "1.0e-6"
  const StepResult r = runStep(L, st);
  ASSERT_EQ(r.figures.size(), 5u);
  EXPECT_TRUE(r.figures[0].applies && r.figures[0].passed) << r.figures[0].detail;
  // The point mass ends near 0.7 m of its 1 m target only if the solve is what the text says;
  // measure it independently of the figure code.
  const double end = r.xs.back()[0];
  EXPECT_EQ(r.figures[1].passed, std::abs(end - 0.7) <= 0.05) << r.figures[1].detail;
  EXPECT_NEAR(r.figures[1].measured, end, 1e-12);
  EXPECT_FALSE(r.figures[2].passed) << r.figures[2].detail;  // the cost is not 1e-6
  EXPECT_NEAR(r.figures[2].measured, r.cost, 1e-12);
  EXPECT_TRUE(r.figures[3].passed) << r.figures[3].detail;   // Riccati round-off ≤ 1e-12
  EXPECT_FALSE(r.figures[4].applies);                       // measured at target = 2 only
  const StepResult r2 = runStep(L, st, {{"target", 2.0}});
  EXPECT_TRUE(r2.figures[4].applies);
  EXPECT_FALSE(r2.figures[0].applies);  // measured at the defaults
  EXPECT_NEAR(r2.figures[4].measured, r2.xs.back()[0], 1e-12);
  EXPECT_NEAR(r2.figures[4].measured, 2.0 * r.figures[1].measured, 1e-9);  // LQ: linear in the target
  std::filesystem::remove_all(dir);
}

TEST(LessonFigures, MalformedOnesNamed) {
  const auto expectLoadError = [](const std::string& name, const std::string& figures,
                                  const std::string& md, const std::string& key, const std::string& text) {
    const std::string dir = lessonFolder(name, figures, md);
    try {
      loadLesson(dir);
      ADD_FAILURE() << "no error for " << name;
    } catch (const LessonError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
    }
    std::filesystem::remove_all(dir);
  };
  const std::string md = "# T\n\n## Step\n\n{{n}}\n";
  expectLoadError("unknown_measure", "    figures:\n      n: {measure: iteratoins, value: 1}\n", md,
                  "steps[0].figures.n.measure", "unknown measure 'iteratoins'");
  expectLoadError("missing_arg", "    figures:\n      n: {measure: alpha, value: 1}\n", md,
                  "steps[0].figures.n", "needs 'iteration'");
  expectLoadError("bad_param", "    figures:\n      n: {measure: cost, value: 1, params: {tagret: 1}}\n", md,
                  "steps[0].figures.n.params.tagret", "no parameter 'tagret'");
  expectLoadError("unquoted", "    figures:\n      n: {measure: cost, value: 1}\n      m: {measure: cost, value: 2}\n",
                  md, "steps[0].figures.m", "is not quoted");
  expectLoadError("unknown_name", "    figures:\n      n: {measure: cost, value: 1}\n",
                  "# T\n\n## Step\n\n{{n}}\n\nand {{nn}}\n", "{{nn}}", "no figure 'nn'");
}

TEST(LessonFigures, IterationMeasuresFollowTheTraces) {
  // alpha / gaps_after / initial_gaps read the traces in the table's definitions.
  const std::string dir = lessonFolder(
      "traces",
      "    figures:\n"
      "      a0: {measure: alpha, iteration: 0, value: 1}\n"
      "      g0: {measure: gaps_after, iteration: 0, value: 0}\n"
      "      gi: {measure: initial_gaps, value: 0}\n"
      "      late: {measure: alpha, iteration: 5, value: 1}\n",
      "# T\n\n## Step\n\n{{a0}} {{g0}} {{gi}} {{late}}\n");
  const Lesson L = loadLesson(dir);
  const StepResult r = runStep(L, L.steps.at(0));
  ASSERT_FALSE(r.traces.empty());
  EXPECT_DOUBLE_EQ(r.figures[0].measured, r.traces[0].alpha);
  EXPECT_DOUBLE_EQ(r.figures[1].measured, r.traces[0].gapNormAfter);
  EXPECT_DOUBLE_EQ(r.figures[2].measured, r.traces[0].gapNorm);
  EXPECT_FALSE(r.figures[3].passed);  // there is no iteration 5 of an LQ problem: an error, not a pass
  EXPECT_NE(r.figures[3].detail.find("did not run"), std::string::npos) << r.figures[3].detail;
  std::filesystem::remove_all(dir);
}

// ---- physics checks, choice parameters, effort limits ---------------------------------------

/// A one-step lesson (in the source tree, so relative paths resolve) on a shipped problem file or
/// an inline problem, with the given parameters and checks.
Lesson oneStep(const std::string& problem, const std::string& parameters, const std::string& checks) {
  return loadLessonString("id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: " + problem + "\n" +
                              (parameters.empty() ? "" : "    parameters:\n" + parameters) +
                              "    checks:\n" + checks,
                          kDir, "t.yaml");
}

TEST(LessonPhysicsChecks, FlightIsBallisticOnlyInFlight) {
  mcop::box2d::registerChecks();
  const Lesson hop = oneStep("../../assets/problems/hopper_hop.yaml", "",
                             "      - {kind: flight_is_ballistic, tolerance: 0.6}\n"
                             "      - {kind: flight_is_ballistic, tolerance: 0.1}\n");
  const StepResult r = runStep(hop, hop.steps[0]);
  EXPECT_TRUE(r.checks[0].passed) << r.checks[0].detail;
  EXPECT_FALSE(r.checks[1].passed) << r.checks[1].detail;  // RK4's error right after take-off
  EXPECT_GT(r.checks[0].measured, 0.0);
  // a fixed root is never in flight: a failure, not a vacuous pass
  const CheckResult fixed = runOne("{kind: flight_is_ballistic}");
  EXPECT_FALSE(fixed.passed);
  EXPECT_NE(fixed.detail.find("fixed"), std::string::npos) << fixed.detail;
}

TEST(LessonPhysicsChecks, AbaMatchesCrbaAndEnergy) {
  const std::string swing =
      "{robot: {urdf: ../../assets/robots/pendulum.urdf}, horizon: {knots: 200, dt: 0.01, integrator: euler},"
      " initial_state: {q: [1.0], v: [0.0]}, costs: [{type: control, weight: 1.0}],"
      " solver: {name: fddp, max_iterations: 5}}";
  const Lesson L = oneStep(swing,
                           "      - {name: integrator, keys: [horizon.integrator], choices: [euler, rk4], default: euler}\n",
                           "      - {kind: aba_matches_crba}\n"
                           "      - {kind: energy_error_below, value: 0.05}\n"
                           "      - {kind: energy_error_below, value: 1.0e-3}\n"
                           "      - {kind: energy_error_below, value: 1.0, over: final}\n");
  const StepResult euler = runStep(L, L.steps[0]);
  EXPECT_TRUE(euler.checks[0].passed) << euler.checks[0].detail;
  EXPECT_LT(euler.checks[0].measured, 1e-12);
  EXPECT_TRUE(euler.checks[1].passed) << euler.checks[1].detail;
  EXPECT_FALSE(euler.checks[2].passed) << euler.checks[2].detail;  // Euler's error is 0.04 J
  EXPECT_LE(euler.checks[3].measured, euler.checks[1].measured);   // final ≤ largest
  const StepResult rk4 = runStep(L, L.steps[0], {{"integrator", 1.0}});
  EXPECT_LT(rk4.checks[1].measured, 1e-4 * euler.checks[1].measured);  // RK4: fourth order
  EXPECT_TRUE(rk4.checks[2].passed) << rk4.checks[2].detail;
}

TEST(LessonChoices, ParsedAppliedAndNamed) {
  const Lesson L = oneStep("../../assets/problems/cart_pole_swingup.yaml",
                           "      - {name: solver, keys: [solver.name], choices: [box-fddp, fddp], default: fddp}\n"
                           "      - {name: effort, keys: [\"robot.actuation.effort[0]\"], default: 6, min: 2, max: 100}\n",
                           "      - {kind: converged}\n");
  const auto& st = L.steps[0];
  ASSERT_EQ(st.parameters[0].choices, (std::vector<std::string>{"box-fddp", "fddp"}));
  EXPECT_EQ(st.parameters[0].defaultValue, 1.0);
  EXPECT_EQ(st.parameters[0].max, 1.0);
  EXPECT_NE(stepProblemYaml(L, st).find("name: fddp"), std::string::npos);
  EXPECT_NE(stepProblemYaml(L, st, {{"solver", 0.0}}).find("name: box-fddp"), std::string::npos);
  EXPECT_EQ(parameterValue(L, st, "solver", "box-fddp"), 0.0);
  EXPECT_EQ(parameterValue(L, st, "effort", "7.5"), 7.5);
  EXPECT_THROW(parameterValue(L, st, "solver", "ilqr"), LessonError);
  EXPECT_THROW(stepProblemYaml(L, st, {{"solver", 0.5}}), LessonError);  // not an index
  EXPECT_THROW(stepProblemYaml(L, st, {{"solver", 2.0}}), LessonError);
  // the effort key replaces the URDF's limit: box-fddp's bounds follow it
  const BuiltProblem b = buildStepProblem(L, st, {{"effort", 7.5}});
  EXPECT_DOUBLE_EQ(b.problem->runningModels()[0]->uUpper()[0], 7.5);
  EXPECT_DOUBLE_EQ(b.problem->runningModels()[0]->uLower()[0], -7.5);
  EXPECT_DOUBLE_EQ(b.model->effortLimit[b.actuation.dofs()[0]], 7.5);
  expectError("id: a\ntitle: b\nsummary: c\nsteps:\n  - problem: ../../assets/problems/cart_pole_swingup.yaml\n"
              "    parameters:\n      - {name: s, keys: [solver.name], choices: [ddp, fddp], default: ilqr}\n",
              "steps[0].parameters[0].default", 7, "not one of the choices");
}

TEST(LessonChecks, MaxAbsControlReachesItsBound) {
  const Lesson L = oneStep("../../assets/problems/cart_pole_swingup.yaml",
                           "      - {name: effort, keys: [\"robot.actuation.effort[0]\"], default: 6, min: 2, max: 100}\n",
                           "      - {kind: max_abs_control, value: {param: effort}, at_least: {param: effort}}\n"
                           "      - {kind: max_abs_control, value: 100, at_least: 7}\n");
  const StepResult r = runStep(L, L.steps[0]);
  EXPECT_TRUE(r.checks[0].passed) << r.checks[0].detail;   // box-fddp's bound is active
  EXPECT_FALSE(r.checks[1].passed) << r.checks[1].detail;  // and never exceeded
  EXPECT_NEAR(r.checks[0].measured, 6.0, 1e-9);
}

TEST(LessonCatalog, SourceLessonsLoad) {
  // the shipped lessons use box2d_agrees, which mcop_box2d registers (as the sandbox does first)
  mcop::box2d::registerChecks();
  const auto cat = listLessons(std::string(MCOP_SOURCE_DIR) + "/lessons");
  for (const auto& e : cat.errors) ADD_FAILURE() << e.what();
  EXPECT_GE(cat.lessons.size(), 3u);
  for (const auto& L : cat.lessons)
    for (const auto& s : L.steps) EXPECT_FALSE(s.text.empty()) << L.id << " step " << s.number;
}

}  // namespace

namespace mcop::problem {
namespace {

// ---- lesson 06: Gauss's principle, the weight on the contacts, loop closures ----------------

TEST(LessonContactChecks, GaussWeightAndLoopPassAndFail) {
  // Standing still on one point: Gauss holds to round-off, the floor carries m g; leaning, the
  // robot accelerates and the weight check fails. Two points with damping 1e-3: Gauss's exact
  // solution is left by 0.3 (relative), so a tight tolerance fails.
  const Lesson stand = oneStep("../../assets/problems/hopper_stand.yaml",
                               "      - {name: lean, keys: [\"phases[0].costs[1].target[0]\"], default: 0.014329, min: -0.1, max: 0.1}\n",
                               "      - {kind: gauss_principle}\n"
                               "      - {kind: contacts_carry_weight, tolerance: 0.1}\n"
                               "      - {kind: loop_closed}\n");
  const StepResult still = runStep(stand, stand.steps[0]);
  EXPECT_TRUE(still.checks[0].passed) << still.checks[0].detail;
  EXPECT_LT(still.checks[0].measured, 1e-10);
  EXPECT_TRUE(still.checks[1].passed) << still.checks[1].detail;
  EXPECT_FALSE(still.checks[2].passed);  // no loop: a failure naming why, not a vacuous pass
  EXPECT_NE(still.checks[2].detail.find("no loop"), std::string::npos) << still.checks[2].detail;
  const StepResult lean = runStep(stand, stand.steps[0], {{"lean", 0.04}});
  EXPECT_FALSE(lean.checks[1].passed) << lean.checks[1].detail;
  EXPECT_GT(lean.checks[1].measured, 10.0);

  const Lesson flat = oneStep("../../assets/problems/hopper_flat_foot.yaml",
                              "      - {name: damping, keys: [\"phases[0].damping\"], choices: [\"1.0e-6\", \"1.0e-3\"], default: \"1.0e-6\"}\n",
                              "      - {kind: gauss_principle, tolerance: 1.0e-3}\n");
  EXPECT_TRUE(runStep(flat, flat.steps[0]).checks[0].passed);
  const StepResult stiff = runStep(flat, flat.steps[0], {{"damping", 1.0}});
  EXPECT_FALSE(stiff.checks[0].passed) << stiff.checks[0].detail;
  EXPECT_GT(stiff.checks[0].measured, 0.1);
}

TEST(LessonContactChecks, LoopClosedFailsWhenTheLoopDrifts) {
  const Lesson fb = oneStep("../../assets/problems/four_bar_crank.yaml",
                            "      - {name: kp, keys: [\"robot.loops[0].gains[0]\"], default: 100, min: 0, max: 1000}\n"
                            "      - {name: kd, keys: [\"robot.loops[0].gains[1]\"], default: 20, min: 0, max: 1000}\n"
                            "      - {name: integrator, keys: [horizon.integrator], choices: [rk4, euler], default: rk4}\n",
                            "      - {kind: loop_closed, tolerance: 1.0e-5}\n"
                            "      - {kind: gauss_principle}\n");
  const StepResult rk4 = runStep(fb, fb.steps[0]);
  EXPECT_TRUE(rk4.checks[0].passed) << rk4.checks[0].detail;
  EXPECT_TRUE(rk4.checks[1].passed) << rk4.checks[1].detail;
  const StepResult euler = runStep(fb, fb.steps[0], {{"kp", 0.0}, {"kd", 0.0}, {"integrator", 1.0}});
  EXPECT_FALSE(euler.checks[0].passed) << euler.checks[0].detail;
  EXPECT_GT(euler.checks[0].measured, 1e-3);
}

TEST(LessonView, ParsedAndChecked) {
  const std::string head = "id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: ../../assets/problems/hopper_stand.yaml\n";
  const Lesson L = loadLessonString(head + "    view: {panel: kkt, knot: 12}\n    checks: [{kind: converged}]\n", kDir, "t.yaml");
  EXPECT_EQ(L.steps[0].viewPanel, "kkt");
  EXPECT_EQ(L.steps[0].viewKnot, 12);
  EXPECT_THROW(loadLessonString(head + "    view: {panel: movie}\n    checks: [{kind: converged}]\n", kDir, "t.yaml"),
               LessonError);
  EXPECT_THROW(loadLessonString(head + "    view: {panel: kkt, knot: -3}\n    checks: [{kind: converged}]\n", kDir, "t.yaml"),
               LessonError);
}

}  // namespace
}  // namespace mcop::problem

namespace mcop::problem {
namespace {

TEST(LessonContactChecks, ForcesUnilateralFailsForAPlanThatPulls) {
  // hopper_crouch.yaml: with the cone barriers the plan pushes (violation < 1e-3 N); without them
  // the optimum pulls the robot down (f_z < 0) and the check fails with the pull as its measure.
  const Lesson L = oneStep("../../assets/problems/hopper_crouch.yaml",
                           "      - {name: w, keys: [\"phases[0].costs[0].weight\", \"phases[1].costs[0].weight\", "
                           "\"phases[2].costs[0].weight\"], default: 1000, min: 0, max: 1000}\n",
                           "      - {kind: forces_unilateral, mu: 0.8, tolerance: 0.01}\n"
                           "      - {kind: forces_unilateral, mu: 0.01, tolerance: 0.01}\n");
  const StepResult cone = runStep(L, L.steps[0]);
  EXPECT_TRUE(cone.checks[0].passed) << cone.checks[0].detail;
  EXPECT_FALSE(cone.checks[1].passed) << cone.checks[1].detail;  // the same forces, a tiny μ
  const StepResult pull = runStep(L, L.steps[0], {{"w", 0.0}});
  EXPECT_FALSE(pull.checks[0].passed) << pull.checks[0].detail;
  EXPECT_GT(pull.checks[0].measured, 100.0);
  EXPECT_NE(pull.checks[0].detail.find("smallest f_z -"), std::string::npos) << pull.checks[0].detail;
}

}  // namespace
}  // namespace mcop::problem

namespace mcop::problem {
namespace {

TEST(LessonView, CompareParamsAreParametersOfTheStep) {
  const std::string head = "id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: ../../assets/problems/four_bar_crank.yaml\n"
                           "    parameters:\n"
                           "      - {name: integrator, keys: [horizon.integrator], choices: [rk4, euler], default: rk4}\n"
                           "      - {name: kp, keys: [\"robot.loops[0].gains[0]\"], default: 100, min: 0, max: 1000}\n";
  const Lesson L = loadLessonString(head + "    view: {panel: compare, params: {integrator: euler, kp: 0}}\n"
                                            "    checks: [{kind: converged}]\n", kDir, "t.yaml");
  EXPECT_EQ(L.steps[0].viewPanel, "compare");
  EXPECT_EQ(L.steps[0].viewParams.at("integrator"), 1.0);
  EXPECT_EQ(L.steps[0].viewParams.at("kp"), 0.0);
  for (const std::string bad : {"{panel: compare}", "{panel: compare, params: {dt: 1}}",
                                "{panel: compare, params: {integrator: midpoint}}", "{panel: compare, params: {kp: 5000}}",
                                "{panel: kkt, params: {kp: 1}}"})
    EXPECT_THROW(loadLessonString(head + "    view: " + bad + "\n    checks: [{kind: converged}]\n", kDir, "t.yaml"),
                 LessonError)
        << bad;
}

}  // namespace
}  // namespace mcop::problem

namespace mcop::problem {
namespace {

// momentum_balance: the hop with its landing impulse obeys Newton and Euler exactly at every knot
// and across the impulse, and between knots within RK4's error at dt = 0.01 (12 % of m g at
// the fastest force change); a trajectory with dynamics gaps (one FDDP iteration from the
// quasi-static guess) does not; a fixed-base arm is refused.
TEST(LessonContactChecks, MomentumBalance) {
  mcop::box2d::registerChecks();
  const Lesson hop = oneStep("../../assets/problems/hopper_hop_land.yaml", "",
                             "      - {kind: momentum_balance, tolerance: 0.25}\n"
                             "      - {kind: momentum_balance, tolerance: 0.01}\n");
  const StepResult r = runStep(hop, hop.steps[0]);
  ASSERT_EQ(r.checks.size(), 2u);
  EXPECT_TRUE(r.checks[0].passed) << r.checks[0].detail;
  EXPECT_FALSE(r.checks[1].passed) << r.checks[1].detail;
  EXPECT_GT(r.checks[0].measured, 0.01);
  EXPECT_NE(r.checks[0].detail.find("1 impulse knots"), std::string::npos) << r.checks[0].detail;

  // the same hop stopped after one iteration: its states do not follow from its forces
  const std::string assets = std::string(MCOP_SOURCE_DIR) + "/assets/";
  std::ifstream in(assets + "problems/hopper_hop_land.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string yaml = ss.str();
  for (std::size_t at = yaml.find("../robots/"); at != std::string::npos; at = yaml.find("../robots/", at))
    yaml.replace(at, 3, assets);
  const std::string from = "max_iterations: 300";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), "max_iterations: 1");
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() / "mcop_momentum_gaps.yaml";
  std::ofstream(tmp) << yaml;
  const Lesson gaps = oneStep(tmp.string(), "", "      - {kind: momentum_balance, tolerance: 0.25}\n");
  const StepResult g = runStep(gaps, gaps.steps[0]);
  EXPECT_FALSE(g.checks[0].passed) << g.checks[0].detail;
  EXPECT_GT(g.checks[0].measured, 0.25);
  std::filesystem::remove(tmp);

  const Lesson arm = oneStep("../../assets/problems/arm_reach.yaml", "", "      - {kind: momentum_balance}\n");
  const StepResult a = runStep(arm, arm.steps[0]);
  EXPECT_FALSE(a.checks[0].passed);
  EXPECT_NE(a.checks[0].detail.find("fixed"), std::string::npos) << a.checks[0].detail;
}

}  // namespace
}  // namespace mcop::problem

namespace mcop::problem {
namespace {

// Found by fuzz_lesson: a problem path longer than the file system allows made
// std::filesystem throw (ENAMETOOLONG) past the loader, and `sandbox list` terminated. It is a
// lesson error of that step now, like any missing file.
TEST(LessonErrors, AProblemPathTooLongForTheFileSystem) {
  const std::string yaml = "id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: " + std::string(5000, 'x') +
                           ".yaml\n    checks: [{kind: converged}]\n";
  try {
    (void)loadLessonString(yaml, kDir, "t.yaml");
    ADD_FAILURE() << "no error";
  } catch (const LessonError& e) {
    EXPECT_EQ(e.key(), "steps[0].problem") << e.what();
    EXPECT_NE(std::string(e.what()).find("no problem file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mcop::problem

namespace mcop::problem {
namespace {

// com_in_support on lesson 10's CoM shift: over the four feet at every knot; over the triangle of
// three feet only at the end (at knot 0 the CoM stands on the triangle's long edge, 1 cm outside);
// a planar model has no polygon (frame_yaw_turn is judged by lesson 10's figures: +170° and −190°).
TEST(LessonFloatingChecks, ComInSupport) {
  const std::string dir = std::string(MCOP_SOURCE_DIR) + "/lessons/10-floating-base";
  const Lesson shift = loadLessonString(
      "id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: com_shift.yaml\n    checks:\n"
      "      - {kind: com_in_support, margin: 0.05}\n"
      "      - {kind: com_in_support, frames: \"FL_FOOT FR_FOOT HL_FOOT\"}\n"
      "      - {kind: com_in_support, frames: \"FL_FOOT FR_FOOT HL_FOOT\", knot: -1}\n"
      "      - {kind: com_in_support, knot: 500}\n",
      dir, "t.yaml");
  const StepResult r = runStep(shift, shift.steps[0]);
  ASSERT_EQ(r.checks.size(), 4u);
  EXPECT_TRUE(r.checks[0].passed) << r.checks[0].detail;
  EXPECT_FALSE(r.checks[1].passed) << r.checks[1].detail;
  EXPECT_LT(r.checks[1].measured, 0.0);
  EXPECT_NE(r.checks[1].detail.find("knot 0"), std::string::npos) << r.checks[1].detail;
  EXPECT_TRUE(r.checks[2].passed) << r.checks[2].detail;
  EXPECT_GT(r.checks[2].measured, 0.05);
  EXPECT_FALSE(r.checks[3].passed);
  EXPECT_NE(r.checks[3].detail.find("not a running knot"), std::string::npos) << r.checks[3].detail;

  const Lesson hop = oneStep("../../assets/problems/hopper_stand.yaml", "", "      - {kind: com_in_support}\n");
  const StepResult h = runStep(hop, hop.steps[0]);
  EXPECT_FALSE(h.checks[0].passed);
  EXPECT_NE(h.checks[0].detail.find("planar"), std::string::npos) << h.checks[0].detail;
}

}  // namespace
}  // namespace mcop::problem

namespace mcop::problem {
namespace {

// The same finding one level down: an inline problem whose robot path is too long for the file
// system (build.cpp's loadRobot asked std::filesystem, which threw). A problem error, key named.
TEST(LessonErrors, ARobotPathTooLongForTheFileSystem) {
  const std::string spec = "robot: {urdf: " + std::string(5000, 'r') + ".urdf}\nhorizon: {knots: 3, dt: 0.1}\n";
  try {
    (void)buildProblem(parseProblemString(spec, kDir, "<inline>"));
    ADD_FAILURE() << "no error";
  } catch (const ProblemError& e) {
    EXPECT_EQ(e.key(), "robot.urdf") << e.what();
    EXPECT_NE(std::string(e.what()).find("no file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mcop::problem

namespace mcop::problem {
namespace {

// Lesson 11's trot judged by stance_slip and base_advances, and the same gait broken two ways: a
// base held at x = 0 by its state cost while the feet step on (no com_weight) does not advance
// with its feet. A slip bound below the plan's 0.1 mm fails and names the foot.
TEST(LessonGaitChecks, StanceSlipAndBaseAdvances) {
  const std::string dir = std::string(MCOP_SOURCE_DIR) + "/lessons/11-quadruped-gaits";
  const Lesson trot = loadLessonString(
      "id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: gait.yaml\n    parameters:\n"
      "      - {name: com, keys: [gait.com_weight], default: 10000, min: 0, max: 1e6}\n"
      "      - {name: hold_x, keys: [\"costs[0].weights[0]\"], default: 0, min: 0, max: 1e6}\n"
      "    checks:\n"
      "      - {kind: stance_slip, slip: 0.002}\n"
      "      - {kind: base_advances, frame: base_link, ratio: 0.9}\n"
      "      - {kind: stance_slip, slip: 1.0e-7}\n"
      "      - {kind: base_advances, frame: no_such_frame}\n",
      dir, "t.yaml");
  const StepResult r = runStep(trot, trot.steps[0]);
  ASSERT_EQ(r.checks.size(), 4u);
  EXPECT_TRUE(r.checks[0].passed) << r.checks[0].detail;
  EXPECT_GT(r.checks[0].measured, 0.0);
  EXPECT_TRUE(r.checks[1].passed) << r.checks[1].detail;
  EXPECT_NEAR(r.checks[1].measured, 1.0, 0.1);
  EXPECT_NE(r.checks[1].detail.find("4 feet"), std::string::npos) << r.checks[1].detail;
  EXPECT_FALSE(r.checks[2].passed);
  EXPECT_NE(r.checks[2].detail.find("_FOOT"), std::string::npos) << r.checks[2].detail;
  EXPECT_NE(r.checks[2].detail.find("12 stances"), std::string::npos) << r.checks[2].detail;
  EXPECT_FALSE(r.checks[3].passed);
  EXPECT_NE(r.checks[3].detail.find("no frame"), std::string::npos) << r.checks[3].detail;

  const StepResult held = runStep(trot, trot.steps[0], {{"com", 0.0}, {"hold_x", 1000.0}});
  EXPECT_FALSE(held.checks[1].passed) << held.checks[1].detail;
  EXPECT_LT(held.checks[1].measured, 0.5) << held.checks[1].detail;
}

}  // namespace
}  // namespace mcop::problem

namespace mcop::problem {
namespace {

// The humanoid standing on its two soles (6d contacts) for 10 knots, shifting its CoM by 2 cm, and
// the checks of lesson 12 on it: with wrench_cone costs the soles' wrenches are inside the real
// sole's cone, and outside for a sole shrunk to a point or a floor without friction; without the
// costs the plan leans on a sole's edge (its centre of pressure outside the sole). Torques within
// the URDF's efforts, beyond motors of 1 N·m under fddp (nothing bounds them), and within them
// under Box-FDDP.
/// A one-step lesson whose problem is given inline (its text indented under `problem:`).
Lesson inlineStep(const std::string& problem, const std::string& checks, const std::string& dir) {
  std::string indented;
  for (std::size_t a = 0, b; a < problem.size(); a = b + 1) {
    b = problem.find('\n', a);
    indented += "      " + problem.substr(a, b - a) + "\n";
  }
  return loadLessonString("id: t\ntitle: T\nsummary: S\nsteps:\n  - problem:\n" + indented + "    checks:\n" + checks,
                          dir, "t.yaml");
}

std::string humanoidStanding(const std::string& effort, const std::string& solver, bool cones = true) {
  const std::string cone = cones ? "    costs:\n"
                                   "      - {type: wrench_cone, frame: left_sole, mu: 0.7, half_lengths: [0.1, 0.05], weight: 10.0}\n"
                                   "      - {type: wrench_cone, frame: right_sole, mu: 0.7, half_lengths: [0.1, 0.05], weight: 10.0}\n"
                                 : "";
  return "robot: {urdf: " + std::string(MCOP_SOURCE_DIR) + "/assets/robots/humanoid.urdf, srdf: " +
         std::string(MCOP_SOURCE_DIR) + "/assets/robots/humanoid.srdf, root: free" + effort + "}\n" +
         "horizon: {dt: 0.02}\n"
         "initial_state: {q: half_sitting, v: zero}\n"
         "phases:\n"
         "  - knots: 10\n"
         "    dynamics: contact\n"
         "    contacts: [{frame: left_sole, type: 6d, gains: [0, 30]}, {frame: right_sole, type: 6d, gains: [0, 30]}]\n" +
         cone +
         "costs:\n"
         "  - {type: state, reference: half_sitting, weight: 1.0}\n"
         "  - {type: control, weight: 1.0e-3}\n"
         "  - {type: com_position, target: [0.02, 0.02, 0.7], weights: [1, 1, 0], weight: 1000.0, stage: terminal}\n"
         "solver: {name: " + solver + ", max_iterations: 50, initial_guess: quasi_static}\n";
}

TEST(LessonHumanoidChecks, SoleWrenchLimitsAndMomentum) {
  const std::string dir = std::string(MCOP_SOURCE_DIR) + "/lessons/12-humanoid-walk";
  const std::string checks =
      "      - {kind: sole_wrench_inside, mu: 0.7, half_lengths: [0.11, 0.06], tolerance: 0.01}\n"
      "      - {kind: sole_wrench_inside, mu: 0.7, half_lengths: [0.0001, 0.0001]}\n"
      "      - {kind: sole_wrench_inside, mu: 0.0001, half_lengths: [0.11, 0.06]}\n"
      "      - {kind: within_limits}\n"
      "      - {kind: momentum_peak_below, component: px, value: 100}\n"
      "      - {kind: momentum_peak_below, component: qq, value: 1}\n"
      "      - {kind: sole_wrench_inside, mu: 0.7, half_lengths: [0.1]}\n";
  const auto lessonOf = [&](const std::string& problem) { return inlineStep(problem, checks, dir); };
  const Lesson ok = lessonOf(humanoidStanding("", "fddp"));
  const StepResult r = runStep(ok, ok.steps[0]);
  ASSERT_EQ(r.checks.size(), 7u);
  EXPECT_TRUE(r.checks[0].passed) << r.checks[0].detail;
  EXPECT_NE(r.checks[0].detail.find("20 sole wrenches"), std::string::npos) << r.checks[0].detail;
  EXPECT_FALSE(r.checks[1].passed) << r.checks[1].detail;
  EXPECT_FALSE(r.checks[2].passed);
  EXPECT_NE(r.checks[2].detail.find("friction"), std::string::npos) << r.checks[2].detail;
  EXPECT_TRUE(r.checks[3].passed) << r.checks[3].detail;  // the URDF's efforts are far away
  EXPECT_TRUE(r.checks[4].passed) << r.checks[4].detail;
  EXPECT_GT(r.checks[4].measured, 0.0);                   // the CoM moves 2 cm: some momentum
  EXPECT_FALSE(r.checks[5].passed);
  EXPECT_NE(r.checks[5].detail.find("component must be"), std::string::npos) << r.checks[5].detail;
  EXPECT_FALSE(r.checks[6].passed);
  EXPECT_NE(r.checks[6].detail.find("half_lengths must be"), std::string::npos) << r.checks[6].detail;

  const Lesson edge = lessonOf(humanoidStanding("", "fddp", false));
  const StepResult e = runStep(edge, edge.steps[0]);
  EXPECT_FALSE(e.checks[0].passed) << e.checks[0].detail;
  EXPECT_NE(e.checks[0].detail.find("centre of pressure outside the sole"), std::string::npos) << e.checks[0].detail;

  std::string ones = ", actuation: {effort: [";
  for (int i = 0; i < 19; ++i) ones += (i ? ", 1" : "1");
  ones += "]}";
  const Lesson weak = lessonOf(humanoidStanding(ones, "fddp"));
  const StepResult w = runStep(weak, weak.steps[0]);
  EXPECT_FALSE(w.checks[3].passed) << w.checks[3].detail;  // fddp ignores the 1 N·m motors
  EXPECT_NE(w.checks[3].detail.find("control"), std::string::npos) << w.checks[3].detail;
  const Lesson boxed = lessonOf(humanoidStanding(ones, "box-fddp"));
  const StepResult b = runStep(boxed, boxed.steps[0]);
  EXPECT_LE(b.checks[3].measured, 1e-9) << b.checks[3].detail;  // Box-FDDP holds them
}

// sole_flat: the standing humanoid's soles are flat (the posture's feet are level); the same robot
// started with its pelvis pitched by 0.1 rad has its soles pitched with it, and the contacts hold
// them so for the whole phase.
TEST(LessonHumanoidChecks, SoleFlat) {
  const std::string dir = std::string(MCOP_SOURCE_DIR) + "/lessons/12-humanoid-walk";
  const auto run = [&](const std::string& q) {
    std::string problem = humanoidStanding("", "fddp");
    if (!q.empty()) problem.replace(problem.find("q: half_sitting"), 15, "q: " + q);
    const Lesson l = inlineStep(problem, "      - {kind: sole_flat, angle: 0.02}\n", dir);
    return runStep(l, l.steps[0]).checks.at(0);
  };
  const CheckResult flat = run("");
  EXPECT_TRUE(flat.passed) << flat.detail;
  EXPECT_LT(flat.measured, 1e-6) << flat.detail;
  // q: root (pitched 0.1 rad about y), left leg, right leg, torso, left arm, right arm
  const CheckResult tilted = run(
      "[0, 0, 0.8, 0, 0.0499792, 0, 0.9987503, 0, 0, -0.4, 0.8, -0.4, 0, 0, 0, -0.4, 0.8, -0.4, 0, 0, "
      "-0.15, 0.15, -0.5, -0.15, -0.15, -0.5]");
  EXPECT_FALSE(tilted.passed) << tilted.detail;
  EXPECT_NEAR(tilted.measured, 0.1, 0.01) << tilted.detail;
}

// momentum_peak_below on lesson 11's trot: |L_z| and |p_x| are what the walk generates (the base
// moves 0.16 m in 0.74 s: p_x is of the order of m · 0.2 m/s); a bound below them fails.
TEST(LessonHumanoidChecks, MomentumPeakOfATrot) {
  const std::string dir = std::string(MCOP_SOURCE_DIR) + "/lessons/11-quadruped-gaits";
  const Lesson trot = loadLessonString(
      "id: t\ntitle: T\nsummary: S\nsteps:\n  - problem: gait.yaml\n    checks:\n"
      "      - {kind: momentum_peak_below, component: px, value: 10}\n"
      "      - {kind: momentum_peak_below, component: px, value: 0.05}\n"
      "      - {kind: momentum_peak_below, value: 1.0e-9}\n",
      dir, "t.yaml");
  const StepResult r = runStep(trot, trot.steps[0]);
  ASSERT_EQ(r.checks.size(), 3u);
  EXPECT_TRUE(r.checks[0].passed) << r.checks[0].detail;
  EXPECT_GT(r.checks[0].measured, 0.1) << r.checks[0].detail;
  EXPECT_FALSE(r.checks[1].passed);
  EXPECT_FALSE(r.checks[2].passed);  // default component: L_z
  EXPECT_NE(r.checks[2].detail.find("L_z"), std::string::npos) << r.checks[2].detail;
}

}  // namespace
}  // namespace mcop::problem
