#pragma once
// The HTTP server's worker pool (cpp-httplib's TaskQueue): one task per accepted connection, which
// holds its worker while it reads the request, answers and keeps the connection alive. httplib's
// own pool has a fixed size, so slow clients that trickle a request byte by byte (slowloris) held
// every worker and left the others unanswered. This one keeps `base` workers and, whenever a
// connection arrives with none idle, starts another, up to `max`; the extra ones end after
// `idle` without work. A slow client then costs one blocked thread, not the service.
//
// The idle workers form a stack: a new connection goes to the one that became idle last (its
// stack pages and caches are warm), so a server that serves a few connections at a time keeps
// using the same few threads. With a shared queue any of the 64 workers woke, each in turn
// touched its own stack, and the resident size crept up for thousands of requests.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <list>
#include <mutex>
#include <thread>
#include <vector>

#include <httplib.h>

namespace sandbox {

class ElasticPool : public httplib::TaskQueue {
 public:
  ElasticPool(std::size_t base, std::size_t max, std::chrono::milliseconds idle);
  ~ElasticPool() override;
  void enqueue(std::function<void()> fn) override;
  void shutdown() override;
  /// Workers now (busy or idle), and the most there have been.
  std::size_t workers() const;
  std::size_t peak() const;

 private:
  struct Worker {
    std::thread thread;
    std::condition_variable cv;
    std::function<void()> job;  ///< handed over by enqueue while the worker was idle
    bool extra = false;
    bool done = false;
  };
  Worker* spawn(bool extra, std::function<void()> first);  // under m_
  void run(Worker* self);
  void reap();  // joins the workers that retired (under m_)
  mutable std::mutex m_;
  std::deque<std::function<void()>> jobs_;  // waiting while every worker is busy at the cap
  std::list<Worker> workers_;
  std::vector<Worker*> idle_;  // the idle workers, the most recently idle last
  std::size_t base_, max_, live_ = 0, peak_ = 0;
  std::chrono::milliseconds idleTime_;
  bool stop_ = false;
};

}  // namespace sandbox
