#pragma once
// A deadline on every connection's reading (sandbox/API.md, "Limits"). cpp-httplib times each read
// of a socket (--read-timeout: 10 s), not a whole request: a client that trickles one byte every
// few seconds (slowloris) held its worker for as long as it liked, and enough of them held all
// 1024. Here a connection is timed from the moment it waits for a request — accepted, or its
// previous answer handed over — until a handler starts on the request; one past the deadline is
// shut down, which ends its worker's read (the worker then closes it, as for any client that
// leaves). Handlers and event streams are not timed: what they do is bounded elsewhere.
//
// cpp-httplib 0.11 (Debian 12) has no public hook on an accepted connection. Its one hook is the
// private virtual `Server::process_and_close_socket(sock)`, which serves a connection from start to
// end: DeadlineServer overrides it to time the socket around the library's own definition, which it
// calls by the symbol the shared library exports (a call through the vtable would come back here).
// Where that symbol is missing (another build of the library), makeHttpServer() returns a plain
// httplib::Server and `deadlineAvailable()` says so; the server then runs without the deadline.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <httplib.h>

namespace sandbox {

class DeadlineServer final : public httplib::Server {
 public:
  /// deadline > 0; the watchdog thread starts here and checks every deadline / 8 (at most 250 ms).
  explicit DeadlineServer(std::chrono::milliseconds deadline);
  ~DeadlineServer() override;
  DeadlineServer(const DeadlineServer&) = delete;
  DeadlineServer& operator=(const DeadlineServer&) = delete;

  /// While one lives (a handler running, an event stream open) the connection of `req` is not
  /// timed; when the last ends, its clock restarts. `d` may be null (no deadline): then nothing.
  class Untimed {
   public:
    Untimed(DeadlineServer* d, const httplib::Request& req);
    ~Untimed();
    Untimed(const Untimed&) = delete;
    Untimed& operator=(const Untimed&) = delete;

   private:
    DeadlineServer* d_;
    std::string key_;
  };

  /// Connections shut down by the deadline so far.
  std::size_t cut() const { return cut_.load(); }
  std::chrono::milliseconds deadline() const { return deadline_; }

 private:
  bool process_and_close_socket(socket_t sock) override;
  void watch();
  void begin(const std::string& key);
  void end(const std::string& key);

  struct Connection {
    int fd = -1;  ///< a dup of the served socket: shut down by the watchdog, closed when served
    int busy = 0;
    std::chrono::steady_clock::time_point since;
    bool cut = false;
  };
  std::chrono::milliseconds deadline_;
  std::mutex m_;
  std::condition_variable cv_;
  std::map<std::string, Connection> open_;  // by peer key ("address port")
  bool stop_ = false;
  std::atomic<std::size_t> cut_{0};
  std::thread watchdog_;
};

/// Whether this build of cpp-httplib lets connections be timed (see above).
bool deadlineAvailable();

/// A DeadlineServer when `deadline` > 0 and deadlineAvailable(), else a plain httplib::Server.
std::unique_ptr<httplib::Server> makeHttpServer(std::chrono::milliseconds deadline);

}  // namespace sandbox
