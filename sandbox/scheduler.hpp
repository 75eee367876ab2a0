#pragma once
// The solver pool of `sandbox serve` (README, "A classroom on one server"): a bounded number of
// worker threads, at a lower priority than the HTTP and stream threads, run the sessions' work in
// quanta — one solver iteration (or one command) at a time — taking the sessions that have work
// round-robin. A session without work (idle, paused, converged) is not in the queue and costs
// nothing; a session is in the queue at most once and never runs on two workers at once, so its
// solver calls keep their order and every session computes exactly what it computes alone.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace sandbox {

/// What the pool runs: quantum() does one unit of work and says whether more is left.
class Task {
 public:
  using Clock = std::chrono::steady_clock;
  virtual ~Task() = default;
  virtual bool quantum() = 0;

 protected:
  /// Called inside quantum() that returns true: the next quantum not before `t` (a paced run);
  /// the task waits without a worker, and a submit() in the meantime wakes it at once.
  void deferUntil(Clock::time_point t) { notBefore_ = t; }

 private:
  friend class Scheduler;
  bool queued_ = false;   // in the ready queue (under the scheduler's lock)
  bool timed_ = false;    // waiting for notBefore_ (under the scheduler's lock)
  bool running_ = false;  // a worker runs its quantum now
  bool again_ = false;    // submitted while running: requeue after the quantum
  Clock::time_point notBefore_{};
};

class Scheduler {
 public:
  /// `workers` threads (≥ 1). On Linux each lowers its own priority: SCHED_BATCH and nice +10
  /// (setpriority on the thread), so that HTTP and stream threads are served first.
  explicit Scheduler(int workers);
  ~Scheduler();  ///< stops the workers after their current quantum
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  /// Queue `task` (at the back) unless it is queued already; a task submitted while its quantum
  /// runs is queued again when the quantum ends.
  void submit(const std::shared_ptr<Task>& task);
  /// Drop `task` from the queue and wait until no worker runs its quantum.
  void cancel(Task* task);

  struct Stats {
    int workers = 0;
    int running = 0;  ///< quanta being run now
    int waiting = 0;  ///< tasks with work waiting for a worker
    int paced = 0;    ///< paced runs sleeping until their next iteration (no worker held)
  };
  Stats stats() const;
  /// Every worker is busy: a newly submitted task waits.
  bool saturated() const;
  int workers() const { return static_cast<int>(threads_.size()); }
  /// Whether the workers could lower their priority (false where the OS refused).
  bool lowPriority() const { return lowPriority_; }

 private:
  void loop();

  void wakeDue(Task::Clock::time_point now);  // under m_: timed tasks whose time has come → ready

  mutable std::mutex m_;
  std::condition_variable cv_, idle_;
  std::deque<std::shared_ptr<Task>> ready_;
  std::vector<std::shared_ptr<Task>> timed_;  // paced tasks waiting for their notBefore_
  int running_ = 0;
  bool quit_ = false;
  bool lowPriority_ = true;
  std::vector<std::thread> threads_;
};

}  // namespace sandbox
