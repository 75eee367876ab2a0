// The solver pool (scheduler.hpp).
#include "scheduler.hpp"

#include <algorithm>

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace sandbox {

namespace {

/// SCHED_BATCH (the kernel treats the thread as CPU-bound: no wake-up preference) and nice +10
/// for the calling thread only (Linux applies setpriority to a thread id).
bool lowerMyPriority() {
#ifdef __linux__
  sched_param p{};
  p.sched_priority = 0;
  const bool batch = pthread_setschedparam(pthread_self(), SCHED_BATCH, &p) == 0;
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  const bool nice = setpriority(PRIO_PROCESS, tid, 10) == 0;
  return batch && nice;
#else
  return false;
#endif
}

}  // namespace

Scheduler::Scheduler(int workers) {
  workers = std::max(1, workers);
  // each worker lowers its own priority before it takes work; wait until all have tried
  std::mutex sm;
  std::condition_variable scv;
  int started = 0, low = 0;
  for (int i = 0; i < workers; ++i)
    threads_.emplace_back([this, &sm, &scv, &started, &low] {
      const bool l = lowerMyPriority();
      {
        std::lock_guard<std::mutex> lock(sm);
        ++started;
        low += l ? 1 : 0;
        scv.notify_all();  // under the lock: the constructor (and sm, scv) may end right after
      }
      loop();
    });
  std::unique_lock<std::mutex> lock(sm);
  scv.wait(lock, [&] { return started == workers; });
  lowPriority_ = low == workers;
}

Scheduler::~Scheduler() {
  std::deque<std::shared_ptr<Task>> ready;
  std::vector<std::shared_ptr<Task>> timed;
  {
    std::lock_guard<std::mutex> lock(m_);
    quit_ = true;
    ready.swap(ready_);  // released outside the lock: a task's destructor may cancel()
    timed.swap(timed_);
  }
  cv_.notify_all();
  for (auto& t : threads_) t.join();
}

void Scheduler::submit(const std::shared_ptr<Task>& task) {
  {
    std::lock_guard<std::mutex> lock(m_);
    if (quit_) return;
    if (task->running_) {
      task->again_ = true;
      return;
    }
    if (task->queued_) return;
    if (task->timed_) {  // a paced task with news (pause, a faster rate): now
      timed_.erase(std::find(timed_.begin(), timed_.end(), task));
      task->timed_ = false;
      task->notBefore_ = {};
    }
    task->queued_ = true;
    ready_.push_back(task);
  }
  cv_.notify_one();
}

void Scheduler::cancel(Task* task) {
  std::unique_lock<std::mutex> lock(m_);
  const auto same = [task](const std::shared_ptr<Task>& t) { return t.get() == task; };
  ready_.erase(std::remove_if(ready_.begin(), ready_.end(), same), ready_.end());
  timed_.erase(std::remove_if(timed_.begin(), timed_.end(), same), timed_.end());
  task->queued_ = false;
  task->timed_ = false;
  task->notBefore_ = {};
  task->again_ = false;
  idle_.wait(lock, [task] { return !task->running_; });
}

Scheduler::Stats Scheduler::stats() const {
  std::lock_guard<std::mutex> lock(m_);
  return {static_cast<int>(threads_.size()), running_, static_cast<int>(ready_.size()),
          static_cast<int>(timed_.size())};
}

bool Scheduler::saturated() const {
  std::lock_guard<std::mutex> lock(m_);
  return running_ + static_cast<int>(ready_.size()) >= static_cast<int>(threads_.size());
}

void Scheduler::wakeDue(Task::Clock::time_point now) {
  for (std::size_t i = 0; i < timed_.size();) {
    if (timed_[i]->notBefore_ <= now) {
      timed_[i]->timed_ = false;
      timed_[i]->notBefore_ = {};
      timed_[i]->queued_ = true;
      ready_.push_back(std::move(timed_[i]));
      timed_.erase(timed_.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
}

void Scheduler::loop() {
  for (;;) {
    std::shared_ptr<Task> task;
    {
      std::unique_lock<std::mutex> lock(m_);
      for (;;) {
        wakeDue(Task::Clock::now());
        if (quit_ || !ready_.empty()) break;
        if (timed_.empty()) {
          cv_.wait(lock);
        } else {
          auto next = timed_.front()->notBefore_;
          for (const auto& t : timed_) next = std::min(next, t->notBefore_);
          cv_.wait_until(lock, next);
        }
      }
      if (quit_) return;
      task = std::move(ready_.front());
      ready_.pop_front();
      task->queued_ = false;
      task->running_ = true;
      ++running_;
    }
    bool more = false;
    try {
      more = task->quantum();
    } catch (...) {
      more = false;  // a task reports its own faults; never let one end a worker
    }
    bool notify = false;
    {
      std::lock_guard<std::mutex> lock(m_);
      task->running_ = false;
      --running_;
      if (more && !task->again_ && !quit_ && task->notBefore_ > Task::Clock::now()) {
        task->timed_ = true;  // paced: it sleeps without a worker until its time
        timed_.push_back(task);
        notify = true;        // a waiting worker recomputes its deadline
      } else {
        if ((more || task->again_) && !quit_) {
          task->queued_ = true;
          ready_.push_back(task);  // round-robin: behind every task already waiting
          notify = true;
        }
        task->notBefore_ = {};
      }
      task->again_ = false;
    }
    idle_.notify_all();
    if (notify) cv_.notify_one();
  }
}

}  // namespace sandbox
