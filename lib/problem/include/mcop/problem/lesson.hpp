#pragma once
/// \file lesson.hpp
/// Lessons as data (issue 5): lessons/NN-slug/lesson.yaml (+ lesson.md, one `## ` section per
/// step). A lesson has an id, a title, a summary and steps numbered from 1; each step names a
/// problem (a problem file relative to the lesson folder, or an inline mapping with the schema of
/// problem.hpp), parameters bound to problem keys (`costs[0].target[2]`) and named checks.
///
/// Parameters are applied to the problem's YAML before it is parsed as a problem, so a lesson
/// can say nothing a problem file cannot, except narrative, parameters and checks (DESIGN.md).
/// Check kinds live in a registry (name → function); C++ can register more.
///
/// A check argument may follow a parameter of its step: write `{param: NAME}` where a number is
/// expected, as the whole value or as an entry of a list, e.g.
///   - {kind: final_frame_near, frame: mass, target: [{param: target}, 0.0, 0.0], tolerance: 0.1}
/// The reference is resolved with the step's parameter values when the checks run (resolveCheck,
/// runChecks); until then it holds the parameter's default. A reference to a name that is not a
/// parameter of the step is a LessonError naming the argument's key and line.
///
/// Check kinds (arguments besides `kind`; [optional]):
///   converged            [within]                    converged, in at most `within` iterations
///   iterations_at_most   value
///   final_frame_near     frame, target: [x, y, z], tolerance   (last knot, world frame)
///   cost_below           value                       final cost < value
///   max_abs_control      value, [at_least]           max_k ‖u_k‖∞ ≤ value (and ≥ at_least: a
///                                                    control limit the solution reaches)
///   gaps_below           value                       final ‖fs‖∞ < value
///   matches_riccati      [tolerance]                 gains = an independent Riccati recursion
///   regularization_rose  [min_backward_failures]     the regularisation rose above its initial
///                        value and came down again (final < peak); at least that many backward
///                        passes were rejected for a Quu that is not positive definite
///   gaps_closed_at       iteration, [tolerance]      the infeasible guess's gaps first fell
///                        below tolerance (1e-9) after exactly that iteration (from 0)
///   gaps_shrink_by_step  [tolerance]                 every iteration that starts with gaps left
///                        (1 − α) of them (FDDP's rule; DDP closes them at once), to within the
///                        relative tolerance (1e-6)
/// The last three read StepResult::traces (one IterationTrace per solver iteration). Physics
/// claims, each recomputed independently of the solver on the solution:
///   flight_is_ballistic  [tolerance (m/s², 0.05)]    in free-dynamics phases the centre of mass
///                        falls as a stone: |(c_{k+1} − 2c_k + c_{k−1})/dt² − g| ≤ tolerance
///   aba_matches_crba     [tolerance (1e-9)]          ABA's v̇ equals M⁻¹(τ − h) (CRBA, RNEA,
///                        Cholesky) at every knot, relative to max(1, |v̇|)
///   energy_error_below   value (J), [over: max | final]   |E_k − E_0| of T + V along xs
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "mcop/problem/problem.hpp"
#include "mcop/solvers/ddp.hpp"

namespace mcop::problem {

/// A bad lesson: what() = "FILE: KEY: MESSAGE (line N)".
class LessonError : public Error {
 public:
  LessonError(const std::string& file, const std::string& key, int line,
              const std::string& message);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, key_;
  int line_;
  std::string message_;
};

/// Parameter values by name: missing names take their default; unknown names and values outside
/// [min, max] throw LessonError (key "param NAME").
using ParameterValues = std::map<std::string, double>;

/// A parameter is a number in [min, max], or a choice among named values (`choices: [euler,
/// rk4]`, `default: euler`): its value is then the index of the choice (min 0, max n − 1), and
/// the problem keys receive the choice's text. Wherever a value is written by a person (the CLI's
/// --param, the server's params, a figure's params) a choice may be given by name.
struct LessonParameter {
  std::string name;
  std::vector<std::string> keys;  ///< problem key paths, e.g. costs[0].target[2]
  double defaultValue = 0.0, min = 0.0, max = 0.0;
  std::string unit, meaning;
  std::vector<std::string> choices;  ///< empty for a number
  Where where;
};

/// One argument of a check: a scalar (text, and number when it reads as one) or a number list.
/// Parameter references ({param: NAME}): `param` names the parameter a scalar follows, and
/// `listParams[i]` the one entry i of a list follows ("" for a literal entry); `number` / `list`
/// hold the parameter's default until resolveCheck puts in the step's values.
struct CheckArg {
  std::string text;
  bool isNumber = false;
  double number = 0.0;
  bool isList = false;
  std::vector<double> list;
  int line = 0;
  std::string param;
  std::vector<std::string> listParams;
};

struct LessonCheck {
  std::string kind;
  std::map<std::string, CheckArg> args;
  Where where;  ///< steps[i].checks[j]
  double number(const std::string& name, double fallback) const;
};

/// A figure the lesson text quotes (issue 13: figures are data, the text renders them). In
/// lesson.yaml, under a step:
///   figures:
///     iterations: {measure: iterations, value: 21}
///     peak: {measure: reg_peak, value: 1.0e-6, text: "10^{-6}"}
///     cw6: {measure: iterations, value: 76, params: {control_weight: 1.0e-6}}
/// The step's text (its `## ` section of lesson.md) writes `{{iterations}}` where the figure
/// goes; the loader puts in `text` (default: `value` as written). Every `{{NAME}}` must name a
/// figure of the step and every figure must be quoted.
/// A figure is measured on the step solved at its `params` (the other parameters at their
/// defaults); it passes when |measured − value| ≤ tolerance (`compare: equal`, the default), or
/// measured ≤ value + tolerance (`at_most`), or measured ≥ value − tolerance (`at_least`). The
/// default tolerance is half a unit of the last digit `value` is written with (21 → 0.5,
/// 1.35886 → 5e-6, 1.0e-6 → 5e-8): the figure is right to the digits the text quotes. Measures:
/// figureMeasures() (lesson figures.cpp lists them with their arguments); every check kind is
/// one too, measuring its CheckResult::measured (a check argument named `tolerance` cannot be
/// given there: the key is the figure's).
struct LessonFigure {
  std::string name;
  std::string measure;
  std::map<std::string, CheckArg> args;  ///< the measure's arguments
  double value = 0.0;
  std::string valueText;                  ///< `value` as written
  std::string text;                       ///< what the lesson text shows
  double tolerance = 0.0;
  std::string compare = "equal";          ///< equal | at_most | at_least
  ParameterValues params;                 ///< where it is measured (others: defaults)
  Where where;
};

struct LessonStep {
  int number = 0;              ///< from 1
  std::string title;           ///< optional
  std::string problemYaml;     ///< the problem mapping as YAML text (parameters not applied)
  std::string problemBaseDir;  ///< folder relative paths of the problem resolve against
  std::string problemSource;   ///< file of the problem (lesson.yaml for an inline one)
  std::vector<LessonParameter> parameters;
  std::vector<LessonCheck> checks;
  std::vector<LessonFigure> figures;  ///< the figures its text quotes
  std::string text;            ///< its `## ` section of lesson.md, figures put in ("" when absent)
  /// A parameter change re-solves from the step's initial guess (false, the default), or from
  /// the current solution (`warm_start: true`); the browser's "warm start" box starts there.
  bool warmStart = false;
  /// Iterations whose backward-pass matrices the server keeps for the whole session
  /// (`keep_matrices: [0, 3]`: the ones the text asks to compare), beside the latest ones.
  std::vector<int> keepMatrices;
  /// `view: {panel, knot}`: the panel the viewer opens with the step (kkt: the KKT system of
  /// `viewKnot`; compare: two sessions side by side), "" for none.
  std::string viewPanel;
  int viewKnot = -1;
  /// compare: the second session's parameter values (the step's defaults overridden; choice
  /// parameters by index).
  ParameterValues viewParams;
  Where where;
};

struct Lesson {
  std::string id, title, summary;
  std::string dir;   ///< lesson folder
  std::string file;  ///< lesson.yaml path
  std::vector<LessonStep> steps;
};

/// Read and check dir/lesson.yaml (and dir/lesson.md if present). Throws LessonError.
Lesson loadLesson(const std::string& dir);
/// Same from text; `dir` is the lesson folder, `file` the name used in messages.
Lesson loadLessonString(const std::string& yaml, const std::string& dir,
                        const std::string& file = "<string>");

/// Every lesson folder (a subfolder holding lesson.yaml) of `root`, sorted by folder name. A
/// malformed lesson lands in `errors` and the others still load; duplicate ids are errors.
struct LessonCatalog {
  std::vector<Lesson> lessons;
  std::vector<LessonError> errors;
};
LessonCatalog listLessons(const std::string& root);

/// The value of parameter `name` of the step written as `text`: a choice's name (or its index),
/// or a number. Throws LessonError (key "param NAME") for an unknown name or choice.
double parameterValue(const Lesson& lesson, const LessonStep& step, const std::string& name,
                      const std::string& text);
/// The step's problem YAML with the parameters applied.
std::string stepProblemYaml(const Lesson& lesson, const LessonStep& step,
                            const ParameterValues& values = {});
/// Parse + build the step's problem with the parameters applied.
BuiltProblem buildStepProblem(const Lesson& lesson, const LessonStep& step,
                              const ParameterValues& values = {});

struct CheckResult {
  std::string kind;
  bool passed = false;
  double measured = 0.0;  ///< the value compared (iterations, distance, cost, …)
  std::string detail;     ///< one line: what was measured against what
};

struct FigureResult {
  std::string name;
  bool applies = false;   ///< measured at these parameter values (else not measured)
  bool passed = false;
  double expected = 0.0, measured = 0.0, tolerance = 0.0;
  std::string compare;
  ParameterValues params;  ///< the figure's own parameter values
  std::string detail;      ///< one line
};

struct StepResult {
  int step = 0;
  std::string solver;
  bool converged = false;
  int iterations = 0;
  double cost = 0.0, stop = 0.0, gaps = 0.0;
  /// When not converged: why, in one line (solvers::whyNotConverged: a non-finite value with its
  /// knot and quantity, a backward pass that failed, or the iteration limit); "" when converged.
  std::string failure;
  bool finite = true;  ///< false when a value of the iterate or its derivatives is NaN or ±∞
  std::vector<VectorX> xs, us;
  std::vector<CheckResult> checks;
  /// Every figure of the step: measured when it applies to the values solved at.
  std::vector<FigureResult> figures;
  /// One trace per solver iteration, in order (what Callback::afterIteration received; see
  /// TraceRecorder). The closing backward pass that only confirms convergence is not among them.
  std::vector<solvers::IterationTrace> traces;
  bool passed() const;
};

/// Appends every completed iteration's trace to a vector (attach it with SolverDDP::setCallbacks
/// to fill StepResult::traces outside runStep, e.g. in a stepping session).
class TraceRecorder : public solvers::Callback {
 public:
  explicit TraceRecorder(std::vector<solvers::IterationTrace>& out) : out_(out) {}
  void afterIteration(const solvers::SolverDDP&, const solvers::IterationTrace& t) override {
    out_.push_back(t);
  }

 private:
  std::vector<solvers::IterationTrace>& out_;
};

/// What a check sees: the built problem and the solver after solve (its xs, us, K, k, reg(),
/// trace()), and the result (its traces). The solve started from built.solver.regularization.
struct CheckContext {
  const BuiltProblem& built;
  solvers::SolverDDP& solver;
  const StepResult& result;
  /// The step being judged and its parameter values (null outside evaluateStep): checks that solve
  /// the step again with other values (same_motion_as_compare) read them.
  const Lesson* lesson = nullptr;
  const LessonStep* step = nullptr;
  const ParameterValues* values = nullptr;
};
using CheckFunction = std::function<CheckResult(const CheckContext&, const LessonCheck&)>;
struct CheckKind {
  std::vector<std::string> required, optional;  ///< argument names besides `kind`
  CheckFunction run;
};
/// Add (or replace) a check kind. Lessons loaded afterwards may use it.
void registerCheck(const std::string& name, CheckKind kind);
const std::map<std::string, CheckKind>& checkRegistry();

/// The solver the problem names (ddp | fddp | box-fddp).
std::unique_ptr<solvers::SolverDDP> makeSolver(const BuiltProblem& built);

/// The check with its parameter references replaced by the values (missing names take their
/// defaults; the values are not range-checked here: stepProblemYaml does that). Throws
/// LessonError if a reference names no parameter of the step.
LessonCheck resolveCheck(const Lesson& lesson, const LessonStep& step, const LessonCheck& check,
                         const ParameterValues& values = {});
/// Every check of the step, resolved with `values`, on `ctx` (an unknown kind fails).
std::vector<CheckResult> runChecks(const Lesson& lesson, const LessonStep& step,
                                   const ParameterValues& values, const CheckContext& ctx);

/// The full parameter values a figure is measured at (defaults, then its params).
ParameterValues figureValues(const LessonStep& step, const LessonFigure& figure);
/// Whether the figure is measured at `values` (missing names: defaults).
bool figureApplies(const LessonStep& step, const LessonFigure& figure, const ParameterValues& values);
/// Every figure of the step on `ctx`, solved at `values`: measured where it applies.
std::vector<FigureResult> measureFigures(const Lesson& lesson, const LessonStep& step,
                                         const ParameterValues& values, const CheckContext& ctx);
/// Names and arguments of the figure measures (besides the check kinds).
struct FigureMeasure {
  std::vector<std::string> required, optional;
  std::function<double(const CheckContext&, const std::map<std::string, CheckArg>&)> run;
};
const std::map<std::string, FigureMeasure>& figureMeasures();
/// Puts the figures into a step text ({{NAME}} → figure text); throws LessonError for an unknown
/// name (in `file`, lesson.md, at its line counted from `firstLine`) or a figure the text does not
/// quote (in `yamlFile`, at the figure).
std::string renderFigures(const LessonStep& step, const std::string& text, const std::string& file,
                          int firstLine, const std::string& yamlFile);

/// The result of a step whose solver has run — by solve() or by the stepping API (the sandbox's
/// sessions): fills it from the solver, recomputes cost and gaps at the iterate, and runs the
/// checks resolved with `values`. `traces` are the iterations' traces (TraceRecorder).
StepResult evaluateStep(const Lesson& lesson, const LessonStep& step, const ParameterValues& values,
                        BuiltProblem& built, solvers::SolverDDP& solver, bool converged,
                        std::vector<solvers::IterationTrace> traces);

/// Called by runStep after the checks with the built problem and the solver (e.g. a Box2D replay).
using AfterSolve = std::function<void(const BuiltProblem&, const solvers::SolverDDP&)>;
/// Build, solve (verbose table to `table` if non-null; traces recorded) and run the checks of one
/// step: buildStepProblem + solve + evaluateStep, then `after` if given.
StepResult runStep(const Lesson& lesson, const LessonStep& step,
                   const ParameterValues& values = {}, std::ostream* table = nullptr,
                   const AfterSolve* after = nullptr);

}  // namespace mcop::problem
