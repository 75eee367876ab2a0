#include "request_deadline.hpp"

#include <dlfcn.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>

#include <netinet/in.h>

namespace sandbox {
namespace {

// httplib::Server::process_and_close_socket(int), as the shared library exports it (Itanium ABI:
// a member function takes `this` as its first argument).
using ServeSocket = bool (*)(httplib::Server*, int);

ServeSocket librarysServeSocket() {
  static const ServeSocket f =
      reinterpret_cast<ServeSocket>(dlsym(RTLD_DEFAULT, "_ZN7httplib6Server24process_and_close_socketEi"));
  return f;
}

// The peer of a connected socket as httplib writes it into Request::remote_addr / remote_port
// (getnameinfo, numeric host).
std::string peerOf(int fd) {
  sockaddr_storage addr{};
  socklen_t len = sizeof(addr);
  if (getpeername(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return {};
  int port = 0;
  if (addr.ss_family == AF_INET) port = ntohs(reinterpret_cast<sockaddr_in*>(&addr)->sin_port);
  else if (addr.ss_family == AF_INET6) port = ntohs(reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port);
  else return {};
  std::array<char, NI_MAXHOST> host{};
  if (getnameinfo(reinterpret_cast<sockaddr*>(&addr), len, host.data(), host.size(), nullptr, 0, NI_NUMERICHOST) != 0)
    return {};
  return std::string(host.data()) + " " + std::to_string(port);
}

}  // namespace

bool deadlineAvailable() { return librarysServeSocket() != nullptr; }

std::unique_ptr<httplib::Server> makeHttpServer(std::chrono::milliseconds deadline) {
  if (deadline.count() > 0 && deadlineAvailable()) return std::make_unique<DeadlineServer>(deadline);
  return std::make_unique<httplib::Server>();
}

DeadlineServer::DeadlineServer(std::chrono::milliseconds deadline) : deadline_(deadline) {
  watchdog_ = std::thread([this] { watch(); });
}

DeadlineServer::~DeadlineServer() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  cv_.notify_all();
  watchdog_.join();
}

DeadlineServer::Untimed::Untimed(DeadlineServer* d, const httplib::Request& req)
    : d_(d), key_(d ? req.remote_addr + " " + std::to_string(req.remote_port) : std::string()) {
  if (d_) d_->begin(key_);
}

DeadlineServer::Untimed::~Untimed() {
  if (d_) d_->end(key_);
}

void DeadlineServer::begin(const std::string& key) {
  std::lock_guard<std::mutex> lock(m_);
  if (auto it = open_.find(key); it != open_.end()) ++it->second.busy;
}

void DeadlineServer::end(const std::string& key) {
  std::lock_guard<std::mutex> lock(m_);
  if (auto it = open_.find(key); it != open_.end() && it->second.busy > 0)
    if (--it->second.busy == 0) it->second.since = std::chrono::steady_clock::now();
}

bool DeadlineServer::process_and_close_socket(socket_t sock) {
  const std::string key = peerOf(sock);
  // The watchdog shuts down a dup of the socket: the library closes `sock` itself when it is done,
  // and its number may then be reused by the next connection before this one is unlisted.
  const int fd = key.empty() ? -1 : ::dup(sock);
  bool listed = false;
  if (fd >= 0) {
    std::lock_guard<std::mutex> lock(m_);
    listed = open_.emplace(key, Connection{fd, 0, std::chrono::steady_clock::now(), false}).second;
  }
  if (fd >= 0 && !listed) ::close(fd);  // (a peer key seen twice cannot happen on one listener)
  const bool served = librarysServeSocket()(this, sock);
  if (listed) {
    std::lock_guard<std::mutex> lock(m_);
    ::close(fd);
    open_.erase(key);
  }
  return served;
}

void DeadlineServer::watch() {
  const auto period = std::clamp(deadline_ / 8, std::chrono::milliseconds(10), std::chrono::milliseconds(250));
  std::unique_lock<std::mutex> lock(m_);
  while (!cv_.wait_for(lock, period, [this] { return stop_; })) {
    const auto now = std::chrono::steady_clock::now();
    for (auto& [key, c] : open_)
      if (c.busy == 0 && !c.cut && now - c.since > deadline_) {
        ::shutdown(c.fd, SHUT_RDWR);  // its worker's poll or recv returns; it closes the connection
        c.cut = true;
        ++cut_;
      }
  }
}

}  // namespace sandbox
