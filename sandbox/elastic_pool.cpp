#include "elastic_pool.hpp"

namespace sandbox {

ElasticPool::ElasticPool(std::size_t base, std::size_t max, std::chrono::milliseconds idle)
    : base_(base), max_(std::max(base, max)), idleTime_(idle) {
  std::lock_guard<std::mutex> lock(m_);
  for (std::size_t i = 0; i < base_; ++i) {
    workers_.emplace_back();
    Worker* w = &workers_.back();
    ++live_;
    w->thread = std::thread([this, w] { run(w, false); });
  }
  peak_ = live_;
}

ElasticPool::~ElasticPool() { shutdown(); }

void ElasticPool::enqueue(std::function<void()> fn) {
  {
    std::lock_guard<std::mutex> lock(m_);
    if (stop_) return;
    reap();
    jobs_.push_back(std::move(fn));
    // every worker busy (the queued jobs beyond the idle ones): one more, within the cap
    if (jobs_.size() > idle_ && live_ < max_) {
      workers_.emplace_back();
      Worker* w = &workers_.back();
      ++live_;
      peak_ = std::max(peak_, live_);
      w->thread = std::thread([this, w] { run(w, true); });
    }
  }
  cv_.notify_one();
}

void ElasticPool::run(Worker* self, bool extra) {
  std::unique_lock<std::mutex> lock(m_);
  for (;;) {
    ++idle_;
    bool work;
    if (extra)
      work = cv_.wait_for(lock, idleTime_, [this] { return stop_ || !jobs_.empty(); });
    else
      cv_.wait(lock, [this] { return stop_ || !jobs_.empty(); }), work = true;
    --idle_;
    if (jobs_.empty() && (stop_ || !work)) break;  // shut down, or an extra worker idle too long
    std::function<void()> fn = std::move(jobs_.front());
    jobs_.pop_front();
    lock.unlock();
    fn();
    lock.lock();
  }
  --live_;
  self->done = true;
}

void ElasticPool::reap() {
  for (auto it = workers_.begin(); it != workers_.end();) {
    if (it->done) {
      it->thread.join();
      it = workers_.erase(it);
    } else {
      ++it;
    }
  }
}

void ElasticPool::shutdown() {
  std::list<Worker> all;
  {
    std::lock_guard<std::mutex> lock(m_);
    if (stop_ && workers_.empty()) return;
    stop_ = true;
  }
  cv_.notify_all();
  {
    std::lock_guard<std::mutex> lock(m_);
    all.splice(all.end(), workers_);
  }
  for (auto& w : all)
    if (w.thread.joinable()) w.thread.join();
}

std::size_t ElasticPool::workers() const {
  std::lock_guard<std::mutex> lock(m_);
  return live_;
}

std::size_t ElasticPool::peak() const {
  std::lock_guard<std::mutex> lock(m_);
  return peak_;
}

}  // namespace sandbox
