#pragma once
// The append-only event log of one session (sandbox/API.md, "The event stream"). The worker
// thread appends; every SSE client reads with its own cursor (the id of the last event it
// received), so a slow client never blocks the solver: appending takes a short lock, and readers
// share the events' text (reference-counted, never copied per client).
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sandbox {

struct Event {
  std::uint64_t id = 0;  ///< 1, 2, 3 …
  std::string type;      ///< model, initial, backward, trial, iteration, status, checks
  /// SSE wire form: "id: N\nevent: TYPE\ndata: JSON\n\n".
  std::shared_ptr<const std::string> wire;
};

class EventLog {
 public:
  /// Trials whose trajectory is kept (older trial events lose it: "trajectory": null).
  static constexpr std::size_t kTrialTrajectoriesKept = 64;
  /// Bytes of trajectories the trial and iteration events may hold together (default); beyond it
  /// the oldest lose theirs ("trajectory": null), however few that leaves (the newest keeps its
  /// own). `sandbox serve --trajectory-budget MiB` sets it.
  static constexpr std::size_t kTrajectoryBudget = std::size_t(96) << 20;
  explicit EventLog(std::size_t trajectoryBudget = kTrajectoryBudget) : budget_(trajectoryBudget) {}

  /// A member of a payload given as ready JSON text (the large arrays, written by encode.cpp).
  struct Raw {
    const char* name;
    const std::string* text;
  };
  /// Appends `payload` (a JSON object; `stamp` is set here) plus the `raw` members as an event of
  /// `type`; returns its id. A trial's "trajectory" member is dropped when it gets old, and a
  /// trial's or an iteration's beyond the byte budget.
  std::uint64_t append(const std::string& type, nlohmann::json payload,
                       std::initializer_list<Raw> raw = {});
  /// Events with id > cursor, waiting up to `timeout` for at least one. Returns false once the
  /// log is closed and everything after the cursor has been read.
  bool readAfter(std::uint64_t cursor, std::chrono::milliseconds timeout, std::vector<Event>& out,
                 std::size_t maxEvents = 256);
  /// Ends every reader (session deleted / server stopping).
  void close();
  bool closed() const;
  std::uint64_t lastId() const;
  std::size_t bytes() const;  ///< memory held by the events' text

 private:
  struct Stored {
    Event event;
    std::shared_ptr<const std::string> compact;  // a trial's wire form without its trajectory
  };
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::vector<Stored> events_;
  std::deque<std::size_t> trialsWithTrajectory_;  // indices into events_
  std::deque<std::size_t> withTrajectory_;        // trials and iterations, oldest first
  std::size_t trajectoryBytes_ = 0;               // their trajectories' share of bytes_
  std::size_t budget_;
  std::size_t bytes_ = 0;
  bool closed_ = false;
};

}  // namespace sandbox
