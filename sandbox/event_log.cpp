// The append-only event log of one session: see event_log.hpp.
#include "event_log.hpp"

#include <string_view>

#include "encode.hpp"

namespace sandbox {

namespace {

std::shared_ptr<const std::string> wireForm(std::uint64_t id, const std::string& type,
                                            const std::string& data) {
  auto s = std::make_shared<std::string>();
  s->reserve(data.size() + type.size() + 40);
  *s += "id: ";
  *s += std::to_string(id);
  *s += "\nevent: ";
  *s += type;
  *s += "\ndata: ";
  *s += data;
  *s += "\n\n";
  return s;
}

std::string dump(const nlohmann::json& j) {
  // nlohmann writes NaN and infinities as null; invalid UTF-8 is replaced instead of throwing.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

std::uint64_t EventLog::append(const std::string& type, nlohmann::json payload,
                               std::initializer_list<Raw> raw) {
  payload["stamp"] = stampMicros();
  auto splice = [&raw](std::string text, bool withTrajectory) {
    for (const Raw& r : raw) {
      const bool isTrajectory = std::string_view(r.name) == "trajectory";
      text.pop_back();  // the closing brace of the object
      text += text.size() > 1 ? ",\"" : "\"";
      text += r.name;
      text += "\":";
      text += isTrajectory && !withTrajectory ? std::string("null") : *r.text;
      text += '}';
    }
    return text;
  };
  const std::string base = dump(payload);
  std::string text = splice(base, true);
  std::string compact;
  bool hasTrajectory = false;
  for (const Raw& r : raw) hasTrajectory = hasTrajectory || std::string_view(r.name) == "trajectory";
  if ((type == "trial" || type == "iteration") && hasTrajectory) compact = splice(base, false);
  std::lock_guard<std::mutex> lock(m_);
  const std::uint64_t id = events_.size() + 1;
  Stored s;
  s.event.id = id;
  s.event.type = type;
  s.event.wire = wireForm(id, type, text);
  if (!compact.empty()) s.compact = wireForm(id, type, compact);
  bytes_ += s.event.wire->size();
  events_.push_back(std::move(s));
  const auto strip = [this](std::size_t index) {
    Stored& old = events_[index];
    if (!old.compact) return;
    bytes_ -= old.event.wire->size();
    trajectoryBytes_ -= old.event.wire->size() - old.compact->size();
    old.event.wire = std::move(old.compact);
    old.compact.reset();
    bytes_ += old.event.wire->size();
  };
  if (!compact.empty()) {
    const std::size_t index = events_.size() - 1;
    trajectoryBytes_ += events_.back().event.wire->size() - events_.back().compact->size();
    withTrajectory_.push_back(index);
    if (type == "trial") {
      trialsWithTrajectory_.push_back(index);
      // Keep the trajectories of the latest trials only: the oldest one loses its trajectory.
      if (trialsWithTrajectory_.size() > kTrialTrajectoriesKept) {
        strip(trialsWithTrajectory_.front());
        trialsWithTrajectory_.pop_front();
      }
    }
    // Beyond the byte budget the oldest trial or iteration loses its trajectory, never the
    // newest event (a large horizon keeps fewer of them).
    while (trajectoryBytes_ > budget_ && withTrajectory_.size() > 1) {
      strip(withTrajectory_.front());
      withTrajectory_.pop_front();
    }
    while (!withTrajectory_.empty() && !events_[withTrajectory_.front()].compact) withTrajectory_.pop_front();
  }
  cv_.notify_all();
  return id;
}

bool EventLog::readAfter(std::uint64_t cursor, std::chrono::milliseconds timeout,
                         std::vector<Event>& out, std::size_t maxEvents) {
  out.clear();
  std::unique_lock<std::mutex> lock(m_);
  cv_.wait_for(lock, timeout, [&] { return closed_ || events_.size() > cursor; });
  for (std::size_t i = cursor; i < events_.size() && out.size() < maxEvents; ++i)
    out.push_back(events_[i].event);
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
