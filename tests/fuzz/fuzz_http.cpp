// The HTTP API through the real server (sandbox::EmbeddedServer on 127.0.0.1, the handlers of
// `sandbox serve`): each input becomes one request on a fresh connection.
//   - An input whose first byte is a printable character is sent as it is: a raw request (request
//     line, headers, body — cpp-httplib's parser and our header checks).
//   - Otherwise the first byte picks a route of the table below and the rest is its JSON body or
//     query string, with a valid request line and headers around it: the JSON reader, the
//     parameter checks and the session commands.
// The server must answer every well-formed request with a status line, and never with a 5xx (a
// 500 is an exception that escaped a handler, 503 is allowed: it is how the server says it is
// full); afterwards it must still answer GET /api/health. Streams (…/events) are read for a short
// while and then dropped, as a closed tab does.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "fuzz_support.hpp"
#include "server.hpp"

namespace {

sandbox::EmbeddedServer& server() {
  static auto* s = new sandbox::EmbeddedServer(fuzz::sourceDir() + "/lessons", fuzz::sourceDir() + "/assets");
  return *s;
}

/// Sends `request` and returns what came back before the server closed or `timeoutMs` passed.
/// `halfClose`: end the sending side after the request (raw inputs, which need not be complete
/// requests; a well-formed one is answered without it — and httplib drops the answer of a client
/// that half-closed while its handler ran, taking that for a client gone).
std::string exchange(const std::string& request, int timeoutMs, bool halfClose = false) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) std::abort();
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(server().port()));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  // libFuzzer's timer (SIGALRM, once a second) may interrupt connect: the connection then goes
  // on in the background, so wait until the socket is writable (found by a 100 000-run fuzz).
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    bool connected = false;
    if (errno == EINTR) {
      pollfd p{fd, POLLOUT, 0};
      int r;
      do r = ::poll(&p, 1, 5000); while (r < 0 && errno == EINTR);
      int err = 0;
      socklen_t len = sizeof err;
      connected = r == 1 && ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) == 0 && err == 0;
    }
    if (!connected) {
      std::perror("fuzz_http: connect");
      std::abort();
    }
  }
  timeval tv{timeoutMs / 1000, (timeoutMs % 1000) * 1000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  std::size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
  if (halfClose) ::shutdown(fd, SHUT_WR);
  std::string out;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() > (8u << 20)) break;
  }
  ::close(fd);
  return out;
}

std::string request(const std::string& method, const std::string& target, const std::string& body) {
  std::string r = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(server().port()) +
                  "\r\nConnection: close\r\n";
  if (!body.empty() || method == "POST" || method == "PATCH")
    r += "Content-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  return r + "\r\n" + body;
}

int status(const std::string& response) {
  if (response.rfind("HTTP/1.1 ", 0) != 0 || response.size() < 12) return 0;
  return std::atoi(response.c_str() + 9);
}

/// Percent-encodes a query value (so the fuzzer reaches the handlers, not only the URL parser).
std::string encode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.') {
      out.push_back(static_cast<char>(c));
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

struct Route {
  const char* method;
  const char* path;  ///< {s}: the current session; the payload goes to the body, or after '?' as a value
  bool query;
  const char* key;   ///< the query key the payload is the value of
};

const Route kRoutes[] = {
    {"POST", "/api/sessions", false, nullptr},
    {"PATCH", "/api/sessions/{s}/params", false, nullptr},
    {"POST", "/api/sessions/{s}/speed", false, nullptr},
    {"POST", "/api/sessions/{s}/box2d", false, nullptr},
    {"POST", "/api/sessions/{s}/iterate", false, nullptr},
    {"POST", "/api/sessions/{s}/backward", false, nullptr},
    {"POST", "/api/sessions/{s}/forward", false, nullptr},
    {"POST", "/api/sessions/{s}/reset", false, nullptr},
    {"POST", "/api/sessions/{s}/run", false, nullptr},
    {"POST", "/api/sessions/{s}/pause", false, nullptr},
    {"DELETE", "/api/sessions/{s}", false, nullptr},
    {"GET", "/api/sessions/{s}/kkt", true, "knot"},
    {"GET", "/api/sessions/{s}/iterations/", true, nullptr},
    {"GET", "/api/lessons/", true, nullptr},
    {"GET", "/api/sessions/{s}/events", true, "last"},
    {"GET", "/api/sessions/{s}/trajectory.json", true, "knots"},
    {"GET", "/api/sessions/{s}/meshes/", true, nullptr},
    {"GET", "/api/problems", true, "path"},
};

std::string current = "s1";

void ensureSession() {
  const std::string r = exchange(request("GET", "/api/sessions/" + current, ""), 2000);
  if (status(r) == 200) return;
  const std::string c =
      exchange(request("POST", "/api/sessions", "{\"lesson\": \"06-gauss-kkt\", \"step\": 1}"), 5000);
  const auto at = c.find("\"id\":\"");
  if (at != std::string::npos) current = c.substr(at + 6, c.find('"', at + 6) - at - 6);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static unsigned n = 0;
  if (n++ % 64 == 0) ensureSession();
  const std::string payload = fuzz::text(data, size);
  if (size > 0 && data[0] >= 0x20) {
    (void)exchange(payload, 300, true);  // raw: any answer (or none, for garbage) will do
  } else {
    const Route& r = kRoutes[size == 0 ? 0 : data[0] % (sizeof kRoutes / sizeof kRoutes[0])];
    const std::string body = size > 1 ? payload.substr(1) : std::string();
    std::string path = r.path;
    if (const auto at = path.find("{s}"); at != std::string::npos) path.replace(at, 3, current);
    std::string target = path, content;
    if (!r.query) {
      content = body;
    } else if (r.key) {
      target += std::string("?") + r.key + "=" + encode(body);
    } else {
      target += encode(body);
    }
    const bool stream = std::strstr(r.path, "/events") != nullptr;
    std::string answer = exchange(request(r.method, target, content), stream ? 200 : 10000);
    // Once in a few thousand inputs (under ASan, with solves running beside) a connection ended
    // without its answer; the same request again is answered, so a second miss is the finding.
    if (status(answer) == 0 && !stream) answer = exchange(request(r.method, target, content), 10000);
    const int st = status(answer);
    if (st == 0 && !stream) {
      std::fprintf(stderr, "fuzz_http: no answer to %s %s\n", r.method, target.c_str());
      std::abort();
    }
    if (st >= 500 && st != 503) {
      std::fprintf(stderr, "fuzz_http: %d for %s %s body %zu bytes:\n%s\n", st, r.method, target.c_str(), content.size(),
                   answer.substr(0, 2000).c_str());
      std::abort();
    }
  }
  if (status(exchange(request("GET", "/api/health", ""), 5000)) != 200) {
    std::fprintf(stderr, "fuzz_http: the server stopped answering /api/health\n");
    std::abort();
  }
  return 0;
}
