#pragma once
// The HTTP server of `sandbox serve`, in-process: tests/fuzz/fuzz_http.cpp sends its inputs through
// the real request handlers (routing, parsing, sessions) with it, over a loopback socket.
#include <memory>
#include <string>

namespace sandbox {

class EmbeddedServer {
 public:
  /// Serves `lessons` and `assets` (folders, as --lessons / --assets) on 127.0.0.1 at a free port,
  /// quietly, with `solvers` solver workers, on a thread of its own. Throws mcop::Error when it
  /// cannot bind.
  EmbeddedServer(const std::string& lessons, const std::string& assets, int solvers = 1);
  ~EmbeddedServer();
  EmbeddedServer(const EmbeddedServer&) = delete;
  EmbeddedServer& operator=(const EmbeddedServer&) = delete;
  int port() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sandbox
