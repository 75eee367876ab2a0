#include "elastic_pool.hpp"

#include <algorithm>

namespace sandbox {

ElasticPool::ElasticPool(std::size_t base, std::size_t max, std::chrono::milliseconds idle)
    : base_(base), max_(std::max(base, max)), idleTime_(idle) {
  std::lock_guard<std::mutex> lock(m_);
  idle_.reserve(max_);
  for (std::size_t i = 0; i < base_; ++i) spawn(false, nullptr);
}

ElasticPool::~ElasticPool() { shutdown(); }

ElasticPool::Worker* ElasticPool::spawn(bool extra, std::function<void()> first) {
  workers_.emplace_back();
  Worker* w = &workers_.back();
  w->extra = extra;
  w->job = std::move(first);
  ++live_;
  peak_ = std::max(peak_, live_);
  w->thread = std::thread([this, w] { run(w); });
  return w;
}

void ElasticPool::enqueue(std::function<void()> fn) {
  std::unique_lock<std::mutex> lock(m_);
  if (stop_) return;
  reap();
  if (!idle_.empty()) {
    Worker* w = idle_.back();  // the warmest
    idle_.pop_back();
    w->job = std::move(fn);
    lock.unlock();
    w->cv.notify_one();
    return;
  }
  if (live_ < max_) {
    spawn(true, std::move(fn));
    return;
  }
  jobs_.push_back(std::move(fn));
}

void ElasticPool::run(Worker* self) {
  std::unique_lock<std::mutex> lock(m_);
  for (;;) {
    std::function<void()> fn;
    if (self->job) {
      fn = std::move(self->job);
      self->job = nullptr;
    } else if (!jobs_.empty()) {
      fn = std::move(jobs_.front());
      jobs_.pop_front();
    } else if (stop_) {
      break;
    } else {
      idle_.push_back(self);
      const auto handed = [this, self] { return stop_ || static_cast<bool>(self->job); };
      bool got;
      if (self->extra) {
        got = self->cv.wait_for(lock, idleTime_, handed);
      } else {
        self->cv.wait(lock, handed);
        got = true;
      }
      if (!got) {  // idle too long: retire (no job was handed, so it is still in idle_)
        idle_.erase(std::find(idle_.begin(), idle_.end(), self));
        break;
      }
      if (!self->job) {  // stopping: leave the idle stack
        const auto it = std::find(idle_.begin(), idle_.end(), self);
        if (it != idle_.end()) idle_.erase(it);
      }
      continue;
    }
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
    for (auto& w : workers_) w.cv.notify_one();
    all.splice(all.end(), workers_);
    idle_.clear();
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
