// One sandbox session: see session.hpp.
#include "session.hpp"

#include "mcop/multibody/urdf.hpp"
#include "mcop/solvers/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "box2d_report.hpp"
#include "mcop/box2d/problem_replay.hpp"
#include "mcop/error.hpp"

namespace sandbox {

namespace mp = mcop::problem;
using mcop::VectorX;

const char* stateName(SessionState s) {
  switch (s) {
    case SessionState::Idle: return "idle";
    case SessionState::Running: return "running";
    case SessionState::Paused: return "paused";
    case SessionState::Converged: return "converged";
    case SessionState::Stopped: return "stopped";
    case SessionState::Failed: return "failed";
    case SessionState::Diverged: return "diverged";
  }
  return "?";
}

std::optional<Command> parseCommand(const std::string& n) {
  if (n == "run") return Command::Run;
  if (n == "pause") return Command::Pause;
  if (n == "iterate") return Command::Iterate;
  if (n == "backward") return Command::Backward;
  if (n == "forward") return Command::Forward;
  if (n == "reset") return Command::Reset;
  return std::nullopt;
}

// Forwards the solver's callbacks to the session (on the worker thread).
class Session::Observer : public mcop::solvers::Callback {
 public:
  explicit Observer(Session& s) : s_(s) {}
  void afterBackwardPass(const mcop::solvers::SolverDDP& solver,
                         const mcop::solvers::IterationTrace& t) override {
    s_.onBackward(solver, t);
  }
  void afterTrial(const mcop::solvers::SolverDDP& solver, const mcop::solvers::IterationTrace& t,
                  const mcop::solvers::LineSearchTrial&) override {
    s_.onTrial(solver, t);
  }
  void afterIteration(const mcop::solvers::SolverDDP& solver,
                      const mcop::solvers::IterationTrace& t) override {
    s_.onIteration(solver, t);
  }

 private:
  Session& s_;
};

namespace {

bool allFinite(const std::vector<VectorX>& vs) {
  for (const auto& v : vs)
    if (!v.allFinite()) return false;
  return true;
}

}  // namespace

Session::Session(std::string id, SessionSource source, const mp::ParameterValues& values,
                 std::shared_ptr<Scheduler> scheduler, SessionLimits limits)
    : id_(std::move(id)), source_(std::move(source)), limits_(limits), log_(limits.trajectoryBudget),
      scheduler_(std::move(scheduler)) {
  if (!source_.lesson || source_.step < 1 ||
      source_.step > static_cast<int>(source_.lesson->steps.size()))
    throw mcop::Error("step " + std::to_string(source_.step) + " does not exist");
  touched_ = std::chrono::steady_clock::now();
  build(values);
  json model = encoder_->model();
  for (std::size_t i = 0; i < built_->model->visuals.size(); ++i)
    if (!meshPath(i).empty())
      model["visuals"][i]["meshUrl"] = "/api/sessions/" + id_ + "/meshes/" + std::to_string(i);
  model["session"] = id_;
  model["stopThreshold"] = built_->solver.stop;  // the problem's solver.stop
  model["lesson"] = source_.lesson->id;
  model["step"] = source_.step;
  model["bounds"] = encoder_->bounds(solver_->xs());
  model["goals"] = encoder_->goals();
  log_.append("model", std::move(model));
  emitInitial("created");
  if (!std::isfinite(solver_->cost()))
    setState(SessionState::Diverged, "the initial guess has a non-finite cost" + nonFiniteWhere());
  else
    emitStatus("ready: send run, iterate or backward");
}

Session::~Session() { shutdown(); }

void Session::shutdown() {
  {
    std::lock_guard<std::mutex> lock(m_);
    quit_ = true;
    jobs_.clear();
  }
  pauseRequested_ = true;
  scheduler_->cancel(this);  // waits for a quantum that runs now
  log_.close();
}

void Session::schedule() {
  const bool wait = scheduler_->saturated();
  scheduler_->submit(shared_from_this());
  if (wait && !queued_) {
    queued_ = true;
    const auto st = scheduler_->stats();
    log_.append("queue", {{"queued", true}, {"waiting", st.waiting}, {"workers", st.workers}});
  }
}

// Build the step's problem with the parameters (refusing absurd horizons before anything is
// allocated), a solver with the session's observer, and the initial guess.
void Session::build(const mp::ParameterValues& values) {
  const mp::Lesson& L = *source_.lesson;
  const mp::LessonStep& step = L.steps[static_cast<std::size_t>(source_.step - 1)];
  const std::string yaml = mp::stepProblemYaml(L, step, values);  // validates the values
  mp::ProblemSpec spec = mp::parseProblemString(yaml, step.problemBaseDir, step.problemSource);
  if (!limits_.roots.empty()) {
    // The server opens robot files only under its folders; the answer is the same whether or not
    // the file exists (nothing is opened to find out).
    const auto outside = [&](const std::string& file) { return !file.empty() && !underRoots(file, limits_.roots); };
    const char* why =
        "the server opens robot files only under its asset, lesson and --allow folders, and this "
        "path leads outside them";
    if (outside(spec.robot.urdf)) throw mp::ProblemError("robot.urdf", spec.robot.where.line, why);
    if (outside(spec.robot.srdf)) throw mp::ProblemError("robot.srdf", spec.robot.srdfWhere.line, why);
  }
  // Memory before anything of size nv² per knot is allocated: the datas and the solver's
  // workspaces take about 700 nv² bytes per knot (measured: a 25-dof humanoid over 1000 knots
  // holds 399 MB once created). The robot file is read once more for nv (milliseconds).
  if (limits_.maxSessionBytes > 0) {
    mcop::UrdfOptions o;
    o.root = spec.robot.root == "free"     ? mcop::RootJoint::Free
             : spec.robot.root == "planar" ? mcop::RootJoint::Planar
                                           : mcop::RootJoint::Fixed;
    int nv = 0;
    try {
      nv = mcop::buildModelFromUrdf(spec.robot.urdf, o).nv;
    } catch (const mcop::Error& e) {
      throw mp::ProblemError("robot.urdf", spec.robot.where.line, e.what());
    }
    const double bytes = 700.0 * nv * nv * (spec.horizon.knots + 1) + 4e6;
    if (bytes > static_cast<double>(limits_.maxSessionBytes))
      throw mp::ProblemError("horizon.knots", spec.horizon.where.line,
                             std::to_string(spec.horizon.knots) + " knots of a robot with nv = " + std::to_string(nv) +
                                 " would take about " + std::to_string(static_cast<long long>(bytes / 1048576.0)) +
                                 " MiB; a session may take at most " +
                                 std::to_string(limits_.maxSessionBytes >> 20) + " MiB (--max-session-mb)");
  }
  if (spec.horizon.knots > limits_.maxKnots)
    throw mp::ProblemError("horizon.knots", spec.horizon.where.line,
                           std::to_string(spec.horizon.knots) + " knots: the server takes at most " +
                               std::to_string(limits_.maxKnots));
  auto built = std::make_shared<mp::BuiltProblem>(mp::buildProblem(spec));
  auto solver = mp::makeSolver(*built);
  solver->setThStop(built->solver.stop);
  solver->setCallbacks({std::make_shared<Observer>(*this)});
  feasibleGuess_ = built->solver.initialGuess == "rollout";
  solver->setCandidate(built->xs0, built->us0, feasibleGuess_);
  solver->setReg(built->solver.regularization);
  auto encoder = std::make_unique<TrajectoryEncoder>(*built);
  traces_.clear();
  built_ = std::move(built);
  solver_ = std::move(solver);
  encoder_ = std::move(encoder);
  mp::ParameterValues all;
  for (const auto& p : step.parameters) {
    const auto it = values.find(p.name);
    all[p.name] = it == values.end() ? p.defaultValue : it->second;
  }
  std::string unavailable;
  try {
    (void)mcop::box2d::mirrorOptionsFor(*built_);
  } catch (const mcop::Error& e) {
    unavailable = e.what();
  }
  std::lock_guard<std::mutex> lock(m_);
  box2dUnavailable_ = unavailable;
  if (!unavailable.empty()) box2dOn_ = false;
  values_ = all;
  model_ = built_->model;
  dt_ = built_->spec.horizon.dt;
  maxIterations_ = built_->solver.maxIterations;
  solverName_ = built_->solver.name;
  matrices_.clear();
}

void Session::publishIterate() {
  std::lock_guard<std::mutex> lock(m_);
  xs_ = solver_->xs();
  us_ = solver_->us();
  builtNow_ = built_;
  trajectoryNow_ = lastTrajectory_;
  iteration_ = solver_->iter();
  cost_ = solver_->cost();
  stop_ = solver_->stop();
  gaps_ = solver_->gapNorm();
  reg_ = solver_->reg();
}

void Session::emitInitial(const std::string& reason, bool warm) {
  lastTrajectory_ = encoder_->trajectory(solver_->xs(), solver_->us(), built_->problem.get());
  publishIterate();
  json params = json::object();
  {
    std::lock_guard<std::mutex> lock(m_);
    for (const auto& [k, v] : values_) params[k] = v;
  }
  log_.append("initial",
              {{"iteration", solver_->iter()},
               {"cost", solver_->cost()},
               {"gaps", solver_->gapNorm()},
               {"reason", reason},
               {"warm", warm},
               {"params", params},
               {"T", built_->problem->T()},
               {"dt", built_->spec.horizon.dt},
               {"goals", encoder_->goals()},
               {"phases", encoder_->phases()}},
              {{"trajectory", &lastTrajectory_}});
}

void Session::emitStatus(const std::string& message) {
  SessionState s;
  bool pf;
  {
    std::lock_guard<std::mutex> lock(m_);
    s = state_;
    pf = pendingForward_;
  }
  log_.append("status", {{"state", stateName(s)},
                         {"iteration", solver_->iter()},
                         {"pending", pf ? "forward" : "backward"},
                         {"message", message}});
}

void Session::setState(SessionState s, const std::string& message) {
  {
    std::lock_guard<std::mutex> lock(m_);
    state_ = s;
    // A state other than running ends the job: commands are accepted from this moment on (they
    // queue behind the rest of this job, which only reports).
    if (s != SessionState::Running && jobs_.empty()) busy_ = false;
  }
  if (s != SessionState::Running) jobEnded_ = true;
  emitStatus(message);
}

// The lesson step's checks on the current iterate: the same code as `sandbox run`
// (mcop::problem::evaluateStep), with the session's parameter values and iteration traces.
void Session::emitChecks() {
  const mp::LessonStep& step = source_.lesson->steps[static_cast<std::size_t>(source_.step - 1)];
  bool converged;
  mp::ParameterValues values;
  {
    std::lock_guard<std::mutex> lock(m_);
    converged = state_ == SessionState::Converged;
    values = values_;
  }
  const mp::StepResult r =
      mp::evaluateStep(*source_.lesson, step, values, *built_, *solver_, converged, traces_);
  json results = json::array();
  for (const auto& res : r.checks)
    results.push_back(
        {{"kind", res.kind}, {"passed", res.passed}, {"measured", res.measured}, {"detail", res.detail}});
  // The figures the step's text quotes: measured when they apply to the session's parameters.
  json figures = json::array();
  for (const auto& f : r.figures) figures.push_back(figureJson(f));
  log_.append("checks", {{"iteration", solver_->iter()}, {"passed", r.passed()}, {"results", results},
                         {"figures", figures}});
}

// ": knot K: QUANTITY is not finite (NaN)" for the first non-finite value, or "".
std::string Session::nonFiniteWhere() const {
  const auto bad = mcop::solvers::findNonFinite(*solver_);
  return bad ? ": " + bad->describe() : std::string();
}

// ---- solver observer (worker thread) -------------------------------------------------------

void Session::onBackward(const mcop::solvers::SolverDDP& s, const mcop::solvers::IterationTrace& t) {
  std::string knots;
  std::vector<int> keptIterations;
  {
    std::lock_guard<std::mutex> lock(m_);
    // A pass repeated at the same iteration (after a reset) replaces the older one. Beyond the
    // count and the byte budget the oldest entry the lesson does not refer to (keep_matrices)
    // is recycled, so its storage is reused; the ones it refers to stay.
    const auto& keep = source_.lesson->steps[static_cast<std::size_t>(source_.step - 1)].keepMatrices;
    const auto kept = [&keep](int it) { return std::find(keep.begin(), keep.end(), it) != keep.end(); };
    const auto evictOne = [&] {  // never the newest entry
      for (auto it = matrices_.begin(); matrices_.size() > 1 && it != std::prev(matrices_.end()); ++it)
        if (!kept(it->iteration)) {
          spare_ = std::move(*it);
          matrices_.erase(it);
          return true;
        }
      return false;
    };
    while (!matrices_.empty() && matrices_.back().iteration >= t.iter) {
      spare_ = std::move(matrices_.back());
      matrices_.pop_back();
    }
    const auto ordinary = std::count_if(matrices_.begin(), matrices_.end(),
                                        [&](const BackwardMatrices& m) { return !kept(m.iteration); });
    if (static_cast<std::size_t>(ordinary) >= limits_.matricesKept) evictOne();
    spare_.assign(s, t.iter, eig_);
    matrices_.push_back(std::move(spare_));
    spare_ = BackwardMatrices();
    const auto total = [&] {
      std::size_t bytes = 0;
      for (const auto& m : matrices_) bytes += m.bytes;
      return bytes;
    };
    while (matrices_.size() > 1 && total() > limits_.matricesBudget)
      if (!evictOne()) matrices_.pop_front();
    knots = knotsText(t, matrices_.back().QuuEig);
    for (const auto& m : matrices_) keptIterations.push_back(m.iteration);
  }
  json b = backwardJson(t);
  std::sort(keptIterations.begin(), keptIterations.end());
  b["matricesKept"] = keptIterations;
  log_.append("backward", b, {{"knots", &knots}});
}

void Session::onTrial(const mcop::solvers::SolverDDP& s, const mcop::solvers::IterationTrace& t) {
  const std::string trajectory = encoder_->trajectory(s.xsTry(), s.usTry(), &s.problem());
  log_.append("trial", trialJson(t, t.trials.size() - 1), {{"trajectory", &trajectory}});
}

void Session::onIteration(const mcop::solvers::SolverDDP& s, const mcop::solvers::IterationTrace& t) {
  // After an accepted trial the datas hold calc at the new iterate (the last trial); otherwise
  // the iterate did not move and its trajectory is the previous one.
  traces_.push_back(t);
  if (t.accepted) lastTrajectory_ = encoder_->trajectory(s.xs(), s.us(), &s.problem());
  log_.append("iteration", iterationJson(t), {{"trajectory", &lastTrajectory_}});
  if (t.accepted && box2dOn_) emitBox2D();
}

// Both replays of the current iterate with the latest gains (zero before the first backward
// pass). Our contact forces are not recomputed (that would run calc between the solver's calls).
void Session::emitBox2D() {
  json payload{{"iteration", solver_->iter()}};
  std::string trajectories;
  try {
    const auto r = mcop::box2d::replayProblem(*built_, *solver_, false);
    payload["dt"] = r.options.dt;
    payload["warnings"] = r.warnings;
    trajectories = "{";
    for (const auto* rr : {&r.openLoop, &r.closedLoop}) {
      const std::string name = mcop::box2d::replayModeName(rr->mode);
      json j = replayJson(*rr, true);
      json forces = json::array();
      for (std::size_t k = 0; k < rr->forces.size(); ++k) {
        json knot = json::array();
        for (std::size_t c = 0; c < rr->forces[k].size(); ++c)
          if (rr->touching[k][c]) {
            const auto& f = rr->forces[k][c];
            knot.push_back({{"frame", r.options.contacts[c].frame}, {"force", {round7(f.x()), 0.0, round7(f.z())}}});
          }
        forces.push_back(knot);
      }
      j["forces"] = forces;
      payload[name] = j;
      if (trajectories.size() > 1) trajectories += ',';
      trajectories += "\"" + name + "\":" + encoder_->trajectory(rr->xs, rr->us, nullptr);
    }
    trajectories += "}";
  } catch (const std::exception& e) {
    payload["error"] = e.what();
    trajectories = "{}";
  }
  log_.append("box2d", std::move(payload), {{"trajectories", &trajectories}});
}

std::optional<std::string> Session::setBox2D(bool on) {
  touch();
  std::lock_guard<std::mutex> lock(m_);
  if (on && !box2dUnavailable_.empty()) return box2dUnavailable_;
  const bool was = box2dOn_.exchange(on);
  // On: show the current iterate now — at once when idle (a job that changes nothing else),
  // after the next accepted iteration when running.
  if (on && !was && !busy_) {
    Job job;
    job.kind = Job::Box2D;  // does not make the session busy: commands still queue behind it
    jobs_.push_back(std::move(job));
    schedule();
  }
  return std::nullopt;
}

// ---- commands (HTTP threads) ---------------------------------------------------------------

std::optional<Conflict> Session::command(Command c) {
  touch();
  std::unique_lock<std::mutex> lock(m_);
  if (c == Command::Pause) {
    pauseRequested_ = true;
    return std::nullopt;
  }
  if (busy_) return Conflict{"the session is running: send pause first"};
  if (c == Command::Forward && !pendingForward_)
    return Conflict{"no fresh backward pass: send backward (or iterate) first"};
  if (c == Command::Backward && pendingForward_)
    return Conflict{"a backward pass is already pending: send forward to run its line search"};
  Job job;
  switch (c) {
    case Command::Run: job.kind = Job::Run; break;
    case Command::Iterate: job.kind = Job::Iterate; break;
    case Command::Backward: job.kind = Job::Backward; break;
    case Command::Forward: job.kind = Job::Forward; break;
    case Command::Reset: job.kind = Job::Reset; break;
    case Command::Pause: break;
  }
  pauseRequested_ = false;
  busy_ = true;
  if (c != Command::Reset) state_ = SessionState::Running;
  jobs_.push_back(std::move(job));
  schedule();
  return std::nullopt;
}

mp::ParameterValues Session::setParams(const mp::ParameterValues& changes, std::optional<bool> warm) {
  touch();
  const mp::Lesson& L = *source_.lesson;
  const mp::LessonStep& step = L.steps[static_cast<std::size_t>(source_.step - 1)];
  mp::ParameterValues all;
  {
    std::lock_guard<std::mutex> lock(m_);
    all = values_;
  }
  for (const auto& [k, v] : changes) all[k] = v;
  (void)mp::stepProblemYaml(L, step, all);  // throws LessonError for unknown names / ranges
  std::lock_guard<std::mutex> lock(m_);
  pauseRequested_ = true;  // a running solve stops at its next half-step
  Job job;
  job.kind = Job::Params;
  job.values = all;
  job.warm = warm.value_or(step.warmStart);
  busy_ = true;
  state_ = SessionState::Running;
  jobs_.push_back(std::move(job));
  schedule();
  return all;
}

// ---- worker -------------------------------------------------------------------------------

bool Session::quantum() {
  if (quit_) return false;
  if (!current_) {
    bool wasQueued;
    {
      std::lock_guard<std::mutex> lock(m_);
      if (quit_ || jobs_.empty()) return false;
      current_ = std::move(jobs_.front());
      jobs_.pop_front();
      wasQueued = queued_;
      queued_ = false;
    }
    jobEnded_ = false;
    if (wasQueued) log_.append("queue", {{"queued", false}});
  }
  bool more = false;
  try {
    more = execute(*current_);
  } catch (const std::exception& e) {
    // A fault of a model or the solver: the session reports it and stays usable.
    setState(SessionState::Failed, std::string("error: ") + e.what());
    more = false;
  }
  if (more) return true;
  current_.reset();
  std::lock_guard<std::mutex> lock(m_);
  if (jobs_.empty()) busy_ = false;
  return !jobs_.empty() && !quit_;
}

bool Session::execute(Job& job) {
  switch (job.kind) {
    case Job::Reset:
      solver_->setCandidate(built_->xs0, built_->us0, feasibleGuess_);
      solver_->setReg(built_->solver.regularization);
      traces_.clear();
      {
        std::lock_guard<std::mutex> lock(m_);
        pendingForward_ = false;
        matrices_.clear();
      }
      emitInitial("reset");
      setState(SessionState::Idle, "reset to the initial guess");
      return false;
    case Job::Params: {
      pauseRequested_ = false;
      const std::vector<VectorX> xs = solver_->xs(), us = solver_->us();
      const int T = solver_->T();
      build(job.values);
      // From the step's initial guess (build() set it), or warm from the previous iterate when
      // asked and its sizes still fit.
      bool fits = job.warm && solver_->T() == T && xs.size() == solver_->xs().size();
      for (std::size_t k = 0; fits && k < xs.size(); ++k)
        fits = xs[k].size() == solver_->xs()[k].size() &&
               (k >= us.size() || us[k].size() == solver_->us()[k].size());
      if (fits && allFinite(xs) && allFinite(us)) solver_->setCandidate(xs, us, false);
      {
        std::lock_guard<std::mutex> lock(m_);
        pendingForward_ = false;
      }
      const bool warmed = fits && allFinite(xs) && allFinite(us);
      emitInitial("params", warmed);
      job.kind = Job::Run;  // the re-solve: the next quanta run it iteration by iteration
      job.started = false;
      return true;
    }
    case Job::Run: return runQuantum(job);
    case Job::Box2D: emitBox2D(); return false;
    case Job::Iterate:
      setState(SessionState::Running, "iterate");
      if (!pendingForward_ && !backwardHalf()) return false;
      forwardHalf();
      break;
    case Job::Backward:
      setState(SessionState::Running, "backward");
      if (!backwardHalf()) return false;
      break;
    case Job::Forward:
      setState(SessionState::Running, "forward");
      forwardHalf();
      break;
  }
  if (!jobEnded_)
    setState(SessionState::Paused, pendingForward_ ? "backward pass done: send forward for its line search"
                                                   : "iteration done");
  return false;
}

// As solve(): computeDirection, then stop test, then the iteration budget. On success the
// session waits for the line search (state paused, pending forward) unless it runs.
bool Session::backwardHalf() {
  const bool ok = solver_->computeDirection();
  publishIterate();
  if (!ok) {
    bool finite = std::isfinite(solver_->cost()) && allFinite(solver_->Vx());
    if (finite)
      setState(SessionState::Failed,
               "Quu not positive definite up to the largest regularisation " +
                   std::to_string(solver_->reg()));
    else
      setState(SessionState::Diverged, "the backward pass met a non-finite value" + nonFiniteWhere());
    if (finite) emitChecks();
    return false;
  }
  if (solver_->stopReached()) {
    if (solver_->advanceOuter()) {
      // The single formulation's augmented Lagrangian moved on (multipliers, penalty): the same
      // iterate on the updated problem, whose backward pass follows at once.
      const auto* o = solver_->outerLoop();
      log_.append("outer", {{"iteration", solver_->iter()},
                            {"round", o->rounds()},
                            {"violation", o->violation()},
                            {"penalty", o->penalty()}});
      return backwardHalf();
    }
    {
      std::lock_guard<std::mutex> lock(m_);
      pendingForward_ = false;
    }
    std::ostringstream os;
    os << "stop " << solver_->stop() << " and gaps " << solver_->gapNorm() << " below thresholds";
    setState(SessionState::Converged, os.str());
    emitChecks();
    return false;
  }
  if (solver_->iter() >= maxIterations_) {
    setState(SessionState::Stopped,
             "the iteration budget (" + std::to_string(maxIterations_) + ") is spent");
    emitChecks();
    return false;
  }
  std::lock_guard<std::mutex> lock(m_);
  pendingForward_ = true;
  return true;
}

// As solve(): α = 1, ½, … until one is accepted, then finishIteration.
void Session::forwardHalf() {
  for (double alpha : solver_->alphas())
    if (solver_->tryStep(alpha)) {
      solver_->acceptTrial();
      break;
    }
  solver_->finishIteration();
  {
    std::lock_guard<std::mutex> lock(m_);
    pendingForward_ = false;
  }
  publishIterate();
  // Trials that overflow are simply rejected (the regularisation rises, as in solve()); only a
  // non-finite iterate is a divergence.
  if (!std::isfinite(solver_->cost()) || !allFinite(solver_->xs()) || !allFinite(solver_->us()))
    setState(SessionState::Diverged, "the iterate is no longer finite" + nonFiniteWhere());
}

// One quantum of a run: as solve() — stop test after the backward pass, line search, next —
// one iteration per quantum, so sessions take turns on the pool's workers. The order of the
// solver's calls is that of one uninterrupted loop: a run computes what solve() computes.
bool Session::runQuantum(Job& job) {
  const auto began = Clock::now();
  if (!job.started) {
    setState(SessionState::Running, "running");
    job.started = true;
  }
  if (pauseRequested_) {
    setState(SessionState::Paused, "paused");
    return false;
  }
  if (!pendingForward_) {
    if (!backwardHalf()) return false;
    if (pauseRequested_) {
      setState(SessionState::Paused, "paused");
      return false;
    }
  }
  forwardHalf();
  if (jobEnded_) return false;  // diverged
  const double rate = rate_;
  if (rate > 0.0)  // paced: the next iteration 1/rate after this one began, without a worker
    deferUntil(began + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate)));
  return true;
}

void Session::setRate(double iterationsPerSecond) {
  touch();
  rate_ = iterationsPerSecond;
  std::lock_guard<std::mutex> lock(m_);
  if (busy_) scheduler_->submit(shared_from_this());  // a paced run waiting: take the new rate now
}

// ---- readers (HTTP threads) ----------------------------------------------------------------

json Session::summary(bool full) const {
  std::lock_guard<std::mutex> lock(m_);
  json j = {{"id", id_},
            {"lesson", source_.lesson->id},
            {"step", source_.step},
            {"state", stateName(state_)},
            {"iteration", iteration_}};
  if (full) {
    json params = json::object();
    for (const auto& [k, v] : values_) params[k] = v;
    j["params"] = params;
    j["pending"] = pendingForward_ ? "forward" : "backward";
    j["cost"] = cost_;
    j["stop"] = stop_;
    j["gaps"] = gaps_;
    j["reg"] = reg_;
    j["solver"] = solverName_;
    j["maxIterations"] = maxIterations_;
    j["events"] = log_.lastId();
    j["queued"] = queued_;
    j["rate"] = rate_.load();
    j["box2d"] = box2dOn_.load();
    j["box2dAvailable"] = box2dUnavailable_.empty();
    if (!box2dUnavailable_.empty()) j["box2dUnavailable"] = box2dUnavailable_;
  }
  return j;
}

std::optional<json> Session::matrices(int n, std::vector<int>& kept,
                                      std::optional<std::size_t> knot) const {
  std::lock_guard<std::mutex> lock(m_);
  kept.clear();
  for (const auto& m : matrices_) kept.push_back(m.iteration);
  for (const auto& m : matrices_)
    if (m.iteration == n) {
      json j = m.toJson(knot);
      j["kept"] = kept;
      return j;
    }
  return std::nullopt;
}

std::string Session::trajectoryCsv() const {
  std::lock_guard<std::mutex> lock(m_);
  return sandbox::trajectoryCsv(*model_, dt_, xs_, us_);
}

std::string Session::trajectoryJson() const {
  std::lock_guard<std::mutex> lock(m_);
  return trajectoryNow_;
}

std::optional<json> Session::kkt(std::size_t knot, std::size_t& knots) const {
  std::shared_ptr<const mp::BuiltProblem> b;
  mcop::VectorX x, u;
  {
    std::lock_guard<std::mutex> lock(m_);
    b = builtNow_;
    knots = us_.size();
    if (!b || knot >= us_.size() || us_.size() != static_cast<std::size_t>(b->problem->T())) return std::nullopt;
    x = xs_[knot];
    u = us_[knot];
  }
  // The action models are immutable and kktAt works on its own Data: no lock while it runs.
  return kktJson(mp::kktAt(*b, knot, x, u), *b->model);
}

std::string Session::meshPath(std::size_t index) const {
  std::lock_guard<std::mutex> lock(m_);
  if (index >= model_->visuals.size()) return "";
  const std::string& p = model_->visuals[index].meshPath;
  if (!limits_.roots.empty() && !p.empty() && !underRoots(p, limits_.roots)) return "";
  return p;
}

bool underRoots(const std::string& path, const std::vector<std::string>& roots) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  if (ec) return false;
  for (const auto& r : roots) {
    const std::filesystem::path root(r);
    auto a = root.begin(), b = p.begin();
    for (; a != root.end() && b != p.end() && *a == *b; ++a, ++b) {
    }
    if (a == root.end() || (std::next(a) == root.end() && a->empty())) return true;  // r/ may end in ""
  }
  return false;
}

double Session::idleSeconds() const {
  std::lock_guard<std::mutex> lock(m_);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - touched_).count();
}

void Session::touch() {
  std::lock_guard<std::mutex> lock(m_);
  touched_ = std::chrono::steady_clock::now();
}

}  // namespace sandbox
