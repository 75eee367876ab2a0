#pragma once
// One sandbox session (sandbox/API.md, "Sessions"): a lesson step (or a problem file) with its
// own solver. HTTP threads send commands; the server's solver pool (scheduler.hpp) runs them in
// quanta — a command, or one iteration of a run — on one worker at a time, with the solver's
// stepping API (computeDirection / tryStep / acceptTrial / finishIteration — the calls solve() is
// made of, in the same order, so a session reproduces `sandbox run` exactly), and the session
// appends events to its log.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "encode.hpp"
#include "event_log.hpp"
#include "mcop/problem/lesson.hpp"
#include "scheduler.hpp"

namespace sandbox {

enum class SessionState { Idle, Running, Paused, Converged, Stopped, Failed, Diverged };
const char* stateName(SessionState s);

enum class Command { Run, Pause, Iterate, Backward, Forward, Reset };
std::optional<Command> parseCommand(const std::string& name);

/// What a session solves: step `step` (from 1) of `lesson`. `kind` is "lesson", "problem" (the
/// --problem file) or "inline" (a problem posted by the browser).
struct SessionSource {
  std::shared_ptr<const mcop::problem::Lesson> lesson;
  int step = 1;
  std::string kind = "lesson";
};

struct SessionLimits {
  int maxKnots = 5000;  ///< horizons beyond are refused (400, field horizon.knots)
  std::size_t matricesBudget = 32u << 20;  ///< bytes of backward-pass matrices kept
  std::size_t matricesKept = 8;            ///< latest iterations whose matrices are kept
  std::size_t trajectoryBudget = EventLog::kTrajectoryBudget;  ///< bytes of trajectories in the log
  /// Folders (canonical) under which robot, SRDF and mesh files may be opened; empty: anywhere
  /// (the CLI). A problem naming a file elsewhere is refused before the file is touched.
  std::vector<std::string> roots;
  /// Bytes a session's problem may take (estimated from nv and the knots before it is built;
  /// 0: no cap).
  std::size_t maxSessionBytes = 0;
};

/// Whether `path` (made canonical: `..` and symlinks resolved) lies under one of `roots`.
bool underRoots(const std::string& path, const std::vector<std::string>& roots);

/// A command refused in the session's state (HTTP 409).
struct Conflict {
  std::string message;
};

class Session : public Task, public std::enable_shared_from_this<Session> {
 public:
  /// Builds the step's problem with `values` (missing ones take their defaults) and its initial
  /// guess, appends `model`, `initial` and `status` (idle). Throws mcop::problem::LessonError /
  /// ProblemError / mcop::Error on bad input (HTTP 400). Its work runs on `scheduler`'s workers;
  /// create it with std::make_shared (commands submit shared_from_this()).
  Session(std::string id, SessionSource source, const mcop::problem::ParameterValues& values,
          std::shared_ptr<Scheduler> scheduler, SessionLimits limits = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const std::string& id() const { return id_; }
  const SessionSource& source() const { return source_; }
  const mcop::problem::Lesson& lesson() const { return *source_.lesson; }
  const mcop::problem::LessonStep& lessonStep() const {
    return source_.lesson->steps[static_cast<std::size_t>(source_.step - 1)];
  }
  EventLog& log() { return log_; }

  /// Queues a command for the worker; a Conflict when the state forbids it.
  std::optional<Conflict> command(Command c);
  /// Validates the changed values (throws LessonError naming the parameter), then queues a
  /// rebuild and a run: from the step's initial guess, or warm-started from the current iterate
  /// when `warm` (default: the lesson step's warm_start). Returns all values.
  mcop::problem::ParameterValues setParams(const mcop::problem::ParameterValues& changes,
                                           std::optional<bool> warm = std::nullopt);
  /// Iterations per second of runs (0: as fast as the solver goes). A paced run waits between
  /// iterations without holding a solver of the pool.
  void setRate(double iterationsPerSecond);
  double rate() const { return rate_; }

  /// Turns the Box2D overlay on or off (no re-solve). On: a `box2d` event for the current iterate
  /// now, and one after every accepted iteration. Returns the reason when the model cannot be
  /// mirrored (the overlay stays off).
  std::optional<std::string> setBox2D(bool on);
  bool box2d() const { return box2dOn_; }

  /// {id, lesson, step, state, iteration, …} (full: params, cost, stop, gaps, reg, …).
  json summary(bool full) const;
  /// The matrices of iteration n (all knots, or knot `knot` only), or nullopt (with the kept
  /// iterations in `kept`).
  std::optional<json> matrices(int n, std::vector<int>& kept,
                               std::optional<std::size_t> knot = std::nullopt) const;
  std::string trajectoryCsv() const;
  std::string trajectoryJson() const;  ///< the current iterate's trajectory (JSON text)
  /// The KKT system of running knot `knot` at the current iterate (kktJson), or nullopt when the
  /// knot does not exist (with the number of running knots in `knots`).
  std::optional<json> kkt(std::size_t knot, std::size_t& knots) const;
  /// Resolved file of visual element `index` when it is a mesh ("" otherwise).
  std::string meshPath(std::size_t index) const;

  /// Seconds since the last request touched the session.
  double idleSeconds() const;
  void touch();
  std::atomic<int> streams{0};  ///< open event streams
  std::atomic<bool> hadStream{false};  ///< a stream was opened once (the grace period applies)

  /// Drops the queued work, waits for a quantum that runs, closes the log (idempotent).
  void shutdown();

  /// One quantum on a pool worker: a command, or one iteration of a run (Task).
  bool quantum() override;

 private:
  struct Job {
    enum Kind { Run, Iterate, Backward, Forward, Reset, Params, Box2D } kind = Run;
    mcop::problem::ParameterValues values;
    bool warm = false;     // Params: warm-start from the current iterate
    bool started = false;  // a run that has had its first quantum
  };
  class Observer;

  void build(const mcop::problem::ParameterValues& values);
  void emitInitial(const std::string& reason, bool warm = false);
  void emitStatus(const std::string& message);
  void emitChecks();
  void emitBox2D();  // the Box2D replays of the current iterate (worker thread)
  void setState(SessionState s, const std::string& message);
  bool execute(Job& job);  // one quantum of the job; true when it needs more
  bool runQuantum(Job& job);
  void schedule();  // under m_: hand the session to the pool (a `queue` event when it must wait)
  bool backwardHalf();  // false when the iteration cannot go on (converged, stopped, failed, …)
  void forwardHalf();
  void publishIterate();  // copies xs/us/scalars for the HTTP threads

  void onBackward(const mcop::solvers::SolverDDP& s, const mcop::solvers::IterationTrace& t);
  void onTrial(const mcop::solvers::SolverDDP& s, const mcop::solvers::IterationTrace& t);
  void onIteration(const mcop::solvers::SolverDDP& s, const mcop::solvers::IterationTrace& t);

  const std::string id_;
  std::string nonFiniteWhere() const;
  const SessionSource source_;
  const SessionLimits limits_;
  EventLog log_;

  // ---- worker-owned (built in the constructor, replaced by Params jobs) -----------------------
  std::shared_ptr<mcop::problem::BuiltProblem> built_;
  std::unique_ptr<mcop::solvers::SolverDDP> solver_;
  std::unique_ptr<TrajectoryEncoder> encoder_;
  std::string lastTrajectory_;
  std::vector<mcop::solvers::IterationTrace> traces_;  // of the iterations since the last (re)start
  bool feasibleGuess_ = true;
  bool jobEnded_ = false;  // the running job has reported its final state

  // ---- shared with HTTP threads (under m_) ----------------------------------------------------
  mutable std::mutex m_;
  std::deque<Job> jobs_;
  bool busy_ = false;  // a job is queued or running
  bool quit_ = false;
  SessionState state_ = SessionState::Idle;
  bool pendingForward_ = false;  // a backward pass waits for its line search
  mcop::problem::ParameterValues values_;
  std::shared_ptr<const mcop::Model> model_;
  std::shared_ptr<const mcop::problem::BuiltProblem> builtNow_;  // the problem xs_, us_ belong to
  std::vector<mcop::VectorX> xs_, us_;
  std::string trajectoryNow_;
  double dt_ = 0.0;
  int iteration_ = 0, maxIterations_ = 0;
  double cost_ = 0.0, stop_ = 0.0, gaps_ = 0.0, reg_ = 0.0;
  std::string solverName_;
  std::deque<BackwardMatrices> matrices_;
  BackwardMatrices spare_;                        // storage recycled between iterations
  Eigen::SelfAdjointEigenSolver<mcop::MatrixX> eig_;
  std::chrono::steady_clock::time_point touched_;
  std::atomic<bool> pauseRequested_{false};
  std::shared_ptr<Scheduler> scheduler_;
  std::optional<Job> current_;  // the job a quantum works on (pool worker only)
  bool queued_ = false;         // a job waits for its first quantum behind a saturated pool (m_)
  std::atomic<bool> box2dOn_{false};
  std::atomic<double> rate_{0.0};
  std::string box2dUnavailable_;  // why the model cannot be mirrored ("" when it can)
};

}  // namespace sandbox
