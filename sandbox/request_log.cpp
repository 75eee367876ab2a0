// The request log (request_log.hpp).
#include "request_log.hpp"

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

namespace sandbox {

namespace {

constexpr std::size_t kMaxQueued = 10000;

struct Log {
  std::mutex m;
  std::condition_variable cv;
  std::deque<std::string> lines;
  std::size_t dropped = 0;
  bool writing = false;

  void loop() {
    std::unique_lock<std::mutex> lock(m);
    for (;;) {
      cv.wait(lock, [&] { return !lines.empty(); });
      std::deque<std::string> batch;
      batch.swap(lines);
      const std::size_t lost = dropped;
      dropped = 0;
      writing = true;
      lock.unlock();
      for (const auto& l : batch) std::fputs((l + '\n').c_str(), stdout);
      if (lost) std::fprintf(stdout, "(%zu log lines dropped: the log could not keep up)\n", lost);
      std::fflush(stdout);
      lock.lock();
      writing = false;
      cv.notify_all();
    }
  }
};

Log* theLog = nullptr;  // created once, never destroyed (its writer may outlive main)
std::once_flag started;

}  // namespace

void startRequestLog() {
  std::call_once(started, [] {
    theLog = new Log;
    std::thread([] { theLog->loop(); }).detach();
  });
}

void logLine(std::string text) {
  if (!theLog) return;
  {
    std::lock_guard<std::mutex> lock(theLog->m);
    if (theLog->lines.size() >= kMaxQueued) {
      ++theLog->dropped;
      return;
    }
    theLog->lines.push_back(std::move(text));
  }
  theLog->cv.notify_all();
}

void drainRequestLog(std::chrono::milliseconds timeout) {
  if (!theLog) return;
  std::unique_lock<std::mutex> lock(theLog->m);
  theLog->cv.wait_for(lock, timeout, [] { return theLog->lines.empty() && !theLog->writing; });
}

}  // namespace sandbox
