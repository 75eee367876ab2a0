// The append-only event log of one session: see event_log.hpp.
#include "event_log.hpp"

#include "encode.hpp"

namespace sandbox {

std::string Event::wire() const {
  std::string s;
  s.reserve(data.size() + type.size() + 32);
  s += "id: ";
  s += std::to_string(id);
  s += "\nevent: ";
  s += type;
  s += "\ndata: ";
  s += data;
  s += "\n\n";
  return s;
}

std::uint64_t EventLog::append(const std::string& type, nlohmann::json payload) {
  payload["stamp"] = stampMicros();
  const bool trialWithTrajectory =
      type == "trial" && payload.contains("trajectory") && !payload["trajectory"].is_null();
  // nlohmann writes NaN and infinities as null; replace invalid UTF-8 instead of throwing.
  std::string text = payload.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::lock_guard<std::mutex> lock(m_);
  Event e;
  e.id = events_.size() + 1;
  e.type = type;
  e.data = std::move(text);
  bytes_ += e.data.size();
  events_.push_back(std::move(e));
  if (trialWithTrajectory) {
    trialsWithTrajectory_.push_back(events_.size() - 1);
    // Keep the trajectories of the latest trials only: the oldest one is re-written without.
    if (trialsWithTrajectory_.size() > kTrialTrajectoriesKept) {
      Event& old = events_[trialsWithTrajectory_.front()];
      trialsWithTrajectory_.pop_front();
      auto j = nlohmann::json::parse(old.data);
      j["trajectory"] = nullptr;
      std::string c = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      bytes_ -= old.data.size();
      bytes_ += c.size();
      old.data = std::move(c);
    }
  }
  cv_.notify_all();
  return events_.size();
}

bool EventLog::readAfter(std::uint64_t cursor, std::chrono::milliseconds timeout,
                         std::vector<Event>& out, std::size_t maxEvents) {
  out.clear();
  std::unique_lock<std::mutex> lock(m_);
  cv_.wait_for(lock, timeout, [&] { return closed_ || events_.size() > cursor; });
  for (std::size_t i = cursor; i < events_.size() && out.size() < maxEvents; ++i)
    out.push_back(events_[i]);
  return !(closed_ && out.empty());
}

void EventLog::close() {
  std::lock_guard<std::mutex> lock(m_);
  closed_ = true;
  cv_.notify_all();
}

bool EventLog::closed() const {
  std::lock_guard<std::mutex> lock(m_);
  return closed_;
}

std::uint64_t EventLog::lastId() const {
  std::lock_guard<std::mutex> lock(m_);
  return events_.size();
}

std::size_t EventLog::bytes() const {
  std::lock_guard<std::mutex> lock(m_);
  return bytes_;
}

}  // namespace sandbox
