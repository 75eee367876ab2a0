// `sandbox serve`: the embedded HTTP server (cpp-httplib) of sandbox/API.md — lessons, sessions
// with their commands, the Server-Sent-Events stream, matrices on demand, exports, meshes and
// the static files of the viewer.
// Eigen before httplib.h: httplib pulls in <resolv.h>, whose `_res` macro breaks Eigen's headers.
#include "cli.hpp"
#include "elastic_pool.hpp"
#include "request_deadline.hpp"
#include "server.hpp"
#include "request_log.hpp"
#include "session.hpp"
#include "mcop/file.hpp"
#include "mcop/multibody/urdf.hpp"

#include <httplib.h>
#include <malloc.h>
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MCOP_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) && !defined(MCOP_ASAN)
#define MCOP_ASAN 1
#endif
#ifdef MCOP_ASAN
#include <sanitizer/allocator_interface.h>
#endif
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <new>
#include <optional>
#include <sstream>

#ifndef MCOP_SOURCE_DIR
#define MCOP_SOURCE_DIR "."
#endif
#ifndef MCOP_BINARY_DIR
#define MCOP_BINARY_DIR "."
#endif
#ifndef MCOP_VERSION
#define MCOP_VERSION "0.0.0"
#endif

namespace sandbox {

namespace {

namespace fs = std::filesystem;
namespace mp = mcop::problem;

// Shortest time between two writes of one event stream (see events()).
constexpr std::chrono::milliseconds kFlush(15);
/// The most HTTP worker threads (connections served at once); beyond --threads they are started on
/// demand and end after 5 s idle.
constexpr std::size_t kMaxHttpThreads = 1024;

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string web, lessons, assets, problem;
  std::vector<std::string> allow;  ///< --allow DIR: more folders robot files may come from
  std::string token;  ///< --token: the access token off loopback (default: generated)
  int maxSessions = 32;
  /// Off loopback (a classroom): sessions one client address may hold at once (0: no cap).
  int maxSessionsPerClient = 4;
  double sessionTtl = 1800.0;
  /// A session whose streams were all closed (a tab closed) ends after this many seconds
  /// without a request or a stream; one that never opened a stream waits for sessionTtl.
  double sessionGrace = 60.0;
  /// Bytes of trial and iteration trajectories one session's event log keeps.
  std::size_t trajectoryBudget = EventLog::kTrajectoryBudget;
  /// Bytes one session's problem may take (--max-session-mb, 1024).
  std::size_t maxSessionBytes = std::size_t(1024) << 20;
  int maxStreams = 48;
  /// A connection must deliver each request within this many seconds of waiting for it
  /// (--request-deadline; 0: no deadline). request_deadline.hpp.
  double requestDeadline = 30.0;
  int threads = 64;
  int maxKnots = 5000;
  int solvers = 0;  ///< solver pool size; 0: the number of cores
  bool quiet = false;  ///< no request log
};

/// A 4xx answer: {"error": message, "field": field}.
struct HttpError {
  int status;
  std::string message;
  std::string field;
};

fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

// The first existing folder among: the installed share/mcop/NAME next to the executable, the
// build tree's NAME next to bin/, the source tree's NAME.
std::string findResource(const std::string& name, const std::vector<fs::path>& extra = {}) {
  const fs::path exe = executableDir();
  std::vector<fs::path> candidates = {exe / ".." / "share" / "mcop" / name, exe / ".." / name};
  for (const auto& e : extra) candidates.push_back(e);
  candidates.push_back(fs::path(MCOP_SOURCE_DIR) / name);
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_directory(c, ec)) return fs::weakly_canonical(c).string();
  }
  return "";
}

void sendJson(httplib::Response& res, const json& j, int status = 200) {
  res.status = status;
  res.set_content(j.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
}

void sendError(httplib::Response& res, const HttpError& e) {
  sendJson(res, {{"error", e.message}, {"field", e.field}}, e.status);
}

// Deepest nesting of objects and arrays a request body may have: bounded *while* parsing (the
// callback sees each opening bracket's depth), so a body of 500 000 '[' is refused at the 65th.
constexpr int kMaxJsonDepth = 64;

json parseBody(const httplib::Request& req) {
  if (req.body.empty()) return json::object();
  struct TooDeep {};
  try {
    json j = json::parse(req.body, [](int depth, json::parse_event_t event, json&) {
      if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
          depth >= kMaxJsonDepth)
        throw TooDeep{};
      return true;
    });
    if (!j.is_object()) throw HttpError{400, "the body must be a JSON object", "body"};
    return j;
  } catch (const json::exception& e) {  // syntax errors, and numbers beyond double's range
    throw HttpError{400, std::string("malformed JSON: ") + e.what(), "body"};
  } catch (const TooDeep&) {
    throw HttpError{400, "the body nests objects and arrays more than " + std::to_string(kMaxJsonDepth) +
                             " levels deep", "body"};
  }
}

// {"name": number, …} → values; refuses non-numbers and non-finite numbers.
/// A 400 for the first key of `body` that is not one of `known` ("unknown field 'x' (a, b)").
void onlyFields(const json& body, std::initializer_list<const char*> known) {
  for (const auto& [k, v] : body.items()) {
    bool ok = false;
    std::string list;
    for (const char* n : known) {
      ok = ok || k == n;
      list += (list.empty() ? "" : ", ") + std::string(n);
    }
    if (!ok) throw HttpError{400, "unknown field '" + k + "' (" + list + ")", k};
  }
}

// The body's params: numbers, or for a choice parameter its choice's name (the value is then the
// choice's index, as everywhere else).
mp::ParameterValues parseParams(const json& body, const mp::Lesson& lesson, const mp::LessonStep& step) {
  mp::ParameterValues v;
  if (!body.contains("params")) return v;
  const json& p = body["params"];
  if (!p.is_object()) throw HttpError{400, "params must be an object {name: number}", "params"};
  for (const auto& item : p.items()) {
    const std::string k = item.key();  // (clang 14 cannot capture a structured binding)
    const json& val = item.value();
    if (val.is_string()) {
      const auto par = std::find_if(step.parameters.begin(), step.parameters.end(),
                                    [&](const mp::LessonParameter& q) { return q.name == k; });
      if (par != step.parameters.end() && !par->choices.empty()) {
        try {
          v[k] = mp::parameterValue(lesson, step, k, val.get<std::string>());
        } catch (const mp::LessonError& e) {
          throw HttpError{400, "parameter '" + k + "': " + e.message(), "params." + k};
        }
        continue;
      }
    }
    if (!val.is_number())
      throw HttpError{400, "parameter '" + k + "' must be a number" + std::string(val.is_string() ? " or a choice" : "") +
                               ", got " + (val.is_structured() ? std::string(val.type_name()) : val.dump().substr(0, 100)),
                      "params." + k};
    const double d = val.get<double>();
    if (!std::isfinite(d))
      throw HttpError{400, "parameter '" + k + "' is not finite", "params." + k};
    v[k] = d;
  }
  return v;
}

// Field of a lesson / problem error: "param NAME" → "params.NAME"; a problem key as is.
HttpError toHttpError(const std::exception& e) {
  if (auto* le = dynamic_cast<const mp::LessonError*>(&e)) {
    std::string f = le->key();
    if (f.rfind("param ", 0) == 0) f = "params." + f.substr(6);
    return {400, le->message(), f};
  }
  if (auto* pe = dynamic_cast<const mp::ProblemError*>(&e)) {
    std::string msg = pe->message();
    if (pe->line() > 0) msg += " (line " + std::to_string(pe->line()) + ")";
    // an error of the file as a whole (YAML syntax, nesting) is the problem's
    return {400, msg, pe->key().empty() ? "problem" : pe->key()};
  }
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return {503, "the server ran out of memory for this request (a smaller problem may fit)", ""};
  return {400, e.what(), ""};
}

json lessonJson(const mp::Lesson& L, const std::string& kind) {
  json steps = json::array();
  for (const auto& s : L.steps) {
    json params = json::array();
    for (const auto& p : s.parameters) {
      params.push_back({{"name", p.name}, {"keys", p.keys}, {"default", p.defaultValue},
                        {"min", p.min}, {"max", p.max}, {"unit", p.unit}, {"meaning", p.meaning}});
      if (!p.choices.empty()) params.back()["choices"] = p.choices;
    }
    json checks = json::array();
    for (const auto& c : s.checks) {
      json args = json::object();
      for (const auto& [name, a] : c.args) {
        if (a.isList)
          args[name] = a.list;
        else if (a.isNumber)
          args[name] = a.number;
        else
          args[name] = a.text;
      }
      checks.push_back({{"kind", c.kind}, {"args", args}});
    }
    json figures = json::array();
    for (const auto& f : s.figures) {
      json fp = json::object();
      for (const auto& [n, v] : f.params) fp[n] = v;
      figures.push_back({{"name", f.name}, {"measure", f.measure}, {"value", f.value}, {"text", f.text},
                         {"tolerance", f.tolerance}, {"compare", f.compare}, {"params", fp}});
    }
    json step = {{"number", s.number}, {"title", s.title},   {"text", s.text},
                 {"parameters", params}, {"checks", checks}, {"figures", figures},
                 {"warmStart", s.warmStart}};
    if (!s.viewPanel.empty()) {
      step["view"] = {{"panel", s.viewPanel}};
      if (s.viewKnot >= 0) step["view"]["knot"] = s.viewKnot;
      if (!s.viewParams.empty()) {
        json vp = json::object();
        for (const auto& [n, v] : s.viewParams) vp[n] = v;
        step["view"]["params"] = vp;
      }
    }
    // What the step solves, read from its problem (defaults applied); a broken one says so.
    try {
      const mp::ProblemSpec spec = mp::parseProblemString(mp::stepProblemYaml(L, s, {}),
                                                          s.problemBaseDir, s.problemSource);
      step["solver"] = spec.solver.name;
      step["robot"] = fs::path(spec.robot.urdf).filename().string();
      step["root"] = spec.robot.root;
      step["knots"] = spec.horizon.knots;
      step["dt"] = spec.horizon.dt;
    } catch (const std::exception& e) {
      step["problemError"] = e.what();
    }
    steps.push_back(std::move(step));
  }
  return {{"id", L.id}, {"title", L.title}, {"summary", L.summary}, {"kind", kind},
          {"steps", steps}};
}

// A lesson of one step made of a problem file (sandbox serve --problem) or posted YAML.
std::shared_ptr<mp::Lesson> problemLesson(const std::string& id, const std::string& title,
                                          const std::string& yaml, const std::string& baseDir,
                                          const std::string& source) {
  auto L = std::make_shared<mp::Lesson>();
  L->id = id;
  L->title = title;
  L->summary = "the problem file " + source;
  L->dir = baseDir;
  L->file = source;
  mp::LessonStep s;
  s.number = 1;
  s.title = title;
  s.problemYaml = yaml;
  s.problemBaseDir = baseDir;
  s.problemSource = source;
  s.text = "## " + title + "\n\nSolving `" + source + "` (no lesson text, parameters or checks).\n";
  L->steps.push_back(std::move(s));
  return L;
}

// Hands the freed memory of a deleted session back to the system (glibc keeps freed blocks of
// its per-thread arenas otherwise, and the server's resident size would only ever grow).
// Under AddressSanitizer glibc's malloc is not the allocator, and its functions must not be
// called: they initialise glibc's unused arenas lazily, and two requests doing so at once crashed
// the sanitized server (SEGV in int_mallinfo, a burst of /api/health).
void releaseMemory() {
#ifndef MCOP_ASAN
  malloc_trim(0);
#endif
}

// The server's own memory, for /api/health: the resident size and threads (/proc/self/status)
// and the bytes malloc holds allocated (mallinfo2: every arena and the mmapped blocks; includes
// the per-thread caches). The resident size minus the heap is code, thread stacks and free memory
// glibc keeps; a leak shows in the heap.
json memoryStats() {
  long rss = -1, threads = -1;
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") in >> rss;
    else if (key == "Threads:") in >> threads;
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  long heap = -1;
#ifdef MCOP_ASAN
  heap = static_cast<long>(__sanitizer_get_current_allocated_bytes() / 1024);
#elif defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 mi = mallinfo2();
  heap = static_cast<long>((mi.uordblks + mi.hblkhd) / 1024);
#endif
  return {{"rssKiB", rss}, {"heapKiB", heap}, {"threads", threads}};
}

std::string readFile(const std::string& path) {
  return mcop::readRegularFile(path, mcop::kMaxTextFileBytes, "file");
}

// 32 hex digits from the kernel's random source.
std::string randomToken() {
  std::ifstream in("/dev/urandom", std::ios::binary);
  unsigned char b[16] = {};
  in.read(reinterpret_cast<char*>(b), sizeof b);
  if (!in) throw mcop::Error("cannot read /dev/urandom for the access token");
  static const char* hex = "0123456789abcdef";
  std::string t;
  for (unsigned char c : b) t += {hex[c >> 4], hex[c & 15]};
  return t;
}

class SandboxServer {
 public:
  int solverWorkers() const { return scheduler_->workers(); }
  bool solverLowPriority() const { return scheduler_->lowPriority(); }

  explicit SandboxServer(ServeOptions o)
      : o_(std::move(o)),
        scheduler_(std::make_shared<Scheduler>(
            o_.solvers > 0 ? o_.solvers : std::max(1, static_cast<int>(std::thread::hardware_concurrency())))) {
    loopback_ = o_.host == "127.0.0.1" || o_.host == "localhost" || o_.host == "::1" ||
                o_.host.rfind("127.", 0) == 0;
    if (!loopback_) token_ = o_.token.empty() ? randomToken() : o_.token;
    // The folders robot files may come from: assets, lessons, --allow, and (below) those of the
    // --problem file and of the robot files it names (the person starting the server chose them).
    for (const auto& d : {o_.assets, o_.lessons})
      if (!d.empty()) roots_.push_back(fs::weakly_canonical(d).string());
    for (const auto& d : o_.allow) roots_.push_back(fs::weakly_canonical(d).string());
    // and the package directories the URDF loader resolves package:// through (MCOP_PACKAGE_DIRS)
    if (const char* env = std::getenv("MCOP_PACKAGE_DIRS"))
      for (const auto& [name, dir] : mcop::parsePackageDirs(env)) {
        std::error_code ec;
        if (fs::is_directory(dir, ec)) roots_.push_back(fs::weakly_canonical(dir).string());
      }
    if (!o_.problem.empty()) {
      const fs::path p = fs::absolute(o_.problem);
      roots_.push_back(fs::weakly_canonical(p.parent_path()).string());
      try {
        const mp::ProblemSpec spec = mp::parseProblem(p.string());
        for (const auto& f : {spec.robot.urdf, spec.robot.srdf})
          if (!f.empty()) roots_.push_back(fs::weakly_canonical(fs::path(f).parent_path()).string());
      } catch (const mp::ProblemError&) {
        // reported with its key and line by the session below
      }
    }
    if (roots_.empty()) roots_.push_back("/nonexistent/no folder was given");  // nothing is under it
    if (!o_.problem.empty()) {
      const fs::path p = fs::absolute(o_.problem);
      problemLesson_ = problemLesson("problem", p.filename().string(), readFile(p.string()),
                                     p.parent_path().string(), p.string());
      // Parsed and built now, so a broken file is reported before the server starts.
      auto s = std::make_shared<Session>(newId(), SessionSource{problemLesson_, 1, "problem"},
                                         mp::ParameterValues{}, scheduler_, limits());
      sessions_[s->id()] = s;
      std::cout << "problem " << p.string() << " is session " << s->id() << '\n';
    }
    routes();
  }

  int bind() {
    // cpp-httplib listens with a backlog of 5 (CPPHTTPLIB_LISTEN_BACKLOG, compiled into Debian's
    // library): a class whose browsers connect at once overflowed it, and their connections
    // stalled in the kernel's SYN retries. The listening
    // socket is captured here and listen() called again with the system's largest backlog.
    int fd = -1;
    svr_.set_socket_options([&fd](socket_t sock) {
      httplib::default_socket_options(sock);
      fd = sock;
    });
    const int port = o_.port == 0 ? svr_.bind_to_any_port(o_.host)
                                  : (svr_.bind_to_port(o_.host, o_.port) ? o_.port : -1);
    if (port > 0 && fd >= 0) ::listen(fd, SOMAXCONN);
    port_ = port;
    return port;
  }

  /// The access token that requests off loopback must carry ("" on loopback).
  const std::string& token() const { return token_; }

  void listen() {
    reaper_ = std::thread([this] { reapLoop(); });
    svr_.listen_after_bind();
  }

  /// Ends the sessions (and so their streams) once, and stops the HTTP server; callable from any
  /// thread, as often as needed (a stop that comes before listen() has begun must be repeated).
  void stop() {
    if (!stopping_.exchange(true)) {
      std::map<std::string, std::shared_ptr<Session>> all;
      {
        std::lock_guard<std::mutex> lock(m_);
        all.swap(sessions_);
      }
      for (auto& [id, s] : all) s->shutdown();
      reapCv_.notify_all();
    }
    svr_.stop();
  }

  bool running() const { return svr_.is_running(); }

  ~SandboxServer() {
    stop();
    if (reaper_.joinable()) reaper_.join();
  }

 private:
  SessionLimits limits() const {
    SessionLimits l;
    l.maxKnots = o_.maxKnots;
    l.trajectoryBudget = o_.trajectoryBudget;
    l.roots = roots_;
    l.maxSessionBytes = o_.maxSessionBytes;
    return l;
  }

  std::string newId() { return "s" + std::to_string(++nextId_); }

  std::shared_ptr<Session> session(const std::string& id) {
    std::lock_guard<std::mutex> lock(m_);
    const auto it = sessions_.find(id);
    if (it == sessions_.end()) throw HttpError{404, "no session '" + id + "'", "session"};
    it->second->touch();
    return it->second;
  }

  mp::LessonCatalog catalog() {
    // Read afresh, so a lesson folder added while the server runs is picked up.
    return mp::listLessons(o_.lessons);
  }

  std::shared_ptr<const mp::Lesson> lesson(const std::string& id, std::string& kind) {
    if (problemLesson_ && id == problemLesson_->id) {
      kind = "problem";
      return problemLesson_;
    }
    auto cat = catalog();
    for (auto& L : cat.lessons)
      if (L.id == id) {
        kind = "lesson";
        return std::make_shared<const mp::Lesson>(std::move(L));
      }
    throw HttpError{404, "no lesson '" + id + "'", "lesson"};
  }

  // Wraps a handler: HttpError and library errors become JSON errors; nothing escapes.
  template <class F>
  httplib::Server::Handler wrap(F f) {
    return [this, f](const httplib::Request& req, httplib::Response& res) {
      const DeadlineServer::Untimed untimed(deadline_, req);  // the request is read: not timed now
      try {
        f(req, res);
      } catch (const HttpError& e) {
        sendError(res, e);
      } catch (const std::exception& e) {
        sendError(res, toHttpError(e));
      }
    };
  }

  // Who may talk to the server (sandbox/API.md, "Security"). On loopback: the Host header must be
  // this server's own address (a page whose DNS name was rebound to 127.0.0.1 sends its own name)
  // and an Origin, when present, this server's own origin (a page on another site posting here).
  // Off loopback: every /api/ request carries the access token (Authorization: Bearer, or
  // ?token= for an EventSource, which cannot set headers), and an Origin must match the Host.
  std::optional<HttpError> admission(const httplib::Request& req) const {
    const std::string host = req.get_header_value("Host");
    const std::string origin = req.get_header_value("Origin");
    if (loopback_) {
      std::string name = host, port;
      if (!host.empty() && host.front() == '[') {
        const auto close = host.find(']');
        name = host.substr(0, close == std::string::npos ? host.size() : close + 1);
        if (close != std::string::npos && close + 1 < host.size() && host[close + 1] == ':') port = host.substr(close + 2);
      } else if (const auto colon = host.rfind(':'); colon != std::string::npos) {
        name = host.substr(0, colon);
        port = host.substr(colon + 1);
      }
      const bool ownName = name == "127.0.0.1" || name == "localhost" || name == "[::1]";
      if (!ownName || (!port.empty() && port != std::to_string(port_.load())))
        return HttpError{403, "Host '" + host.substr(0, 100) + "' is not this server's address (127.0.0.1:" +
                                  std::to_string(port_.load()) + "); requests through another name are refused",
                         "Host"};
      if (!origin.empty()) {
        bool own = false;
        for (const char* n : {"127.0.0.1", "localhost", "[::1]"})
          own = own || origin == "http://" + std::string(n) + ":" + std::to_string(port_.load());
        if (!own)
          return HttpError{403, "Origin '" + origin.substr(0, 100) + "' is not this server's own origin", "Origin"};
      }
      return std::nullopt;
    }
    if (!origin.empty() && origin != "http://" + host)
      return HttpError{403, "Origin '" + origin.substr(0, 100) + "' is not this server's own origin", "Origin"};
    if (req.path.rfind("/api/", 0) != 0) return std::nullopt;  // the viewer's files are public
    std::string given;
    const std::string auth = req.get_header_value("Authorization");
    if (auth.rfind("Bearer ", 0) == 0) given = auth.substr(7);
    else if (req.has_param("token")) given = req.get_param_value("token");
    // compared in constant time
    bool same = given.size() == token_.size();
    unsigned char diff = 0;
    for (std::size_t i = 0; same && i < given.size(); ++i) diff |= static_cast<unsigned char>(given[i] ^ token_[i]);
    if (!same || diff != 0)
      return HttpError{401, given.empty() ? "this server is not on loopback: every API request needs its access token "
                                            "(Authorization: Bearer TOKEN, or ?token=TOKEN)"
                                          : "wrong access token",
                       "token"};
    return std::nullopt;
  }

  void routes() {
    // --threads workers, growing to kMaxHttpThreads while every worker is busy (slow clients that
    // trickle a request each hold one: they must not starve the others; elastic_pool.hpp).
    svr_.new_task_queue = [n = o_.threads] {
      return new ElasticPool(static_cast<std::size_t>(n), std::max<std::size_t>(static_cast<std::size_t>(n), kMaxHttpThreads),
                             std::chrono::seconds(5));
    };
    svr_.set_payload_max_length(1u << 20);
    svr_.set_keep_alive_timeout(2);
    svr_.set_read_timeout(10);
    svr_.set_write_timeout(5);
    for (const auto& [ext, mime] : std::vector<std::pair<std::string, std::string>>{
             {"mjs", "text/javascript"}, {"js", "text/javascript"}, {"woff2", "font/woff2"},
             {"woff", "font/woff"}, {"ttf", "font/ttf"}, {"stl", "model/stl"},
             {"dae", "model/vnd.collada+xml"}, {"obj", "model/obj"}, {"map", "application/json"}})
      svr_.set_file_extension_and_mimetype_mapping(ext, mime);

    // No compression: Debian's cpp-httplib would Brotli-compress every answer at its highest
    // quality (1.7 s for the viewer's bundle, tens of seconds for a humanoid's matrices), which
    // only costs time on the loopback this server is for. The request is httplib's own mutable
    // object, handed to us as const.
    svr_.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      const_cast<httplib::Request&>(req).headers.erase("Accept-Encoding");
      if (auto refusal = admission(req)) {
        sendJson(res, {{"error", refusal->message}, {"field", refusal->field}}, refusal->status);
        return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
    });
    // vite names the bundle's files by their content hash: they can be cached for good.
    svr_.set_file_request_handler([](const httplib::Request& req, httplib::Response& res) {
      res.set_header("Cache-Control", req.path.rfind("/assets/", 0) == 0
                                          ? "public, max-age=31536000, immutable"
                                          : "no-cache");
    });

    svr_.Get("/api/health", wrap([this](const httplib::Request&, httplib::Response& res) {
      std::size_t n;
      {
        std::lock_guard<std::mutex> lock(m_);
        n = sessions_.size();
      }
      const auto st = scheduler_->stats();
      sendJson(res, {{"status", "ok"}, {"version", MCOP_VERSION}, {"sessions", n},
                     {"streams", streams_.load()},
                     {"solvers", {{"workers", st.workers}, {"running", st.running}, {"waiting", st.waiting},
                                  {"paced", st.paced}, {"lowPriority", scheduler_->lowPriority()}}},
                     {"memory", memoryStats()},
                     {"connections", {{"requestDeadline", deadline_ ? json(deadline_->deadline().count() / 1000.0) : json(nullptr)},
                                      {"cut", deadline_ ? deadline_->cut() : 0}}}});
    }));

    // The shipped problem files (assets/problems), as text an inline problem can be opened from:
    // their robot paths, relative to assets/problems, are rewritten relative to assets/ (where
    // an inline problem's files resolve). The first comment line is the title.
    svr_.Get("/api/problems", wrap([this](const httplib::Request&, httplib::Response& res) {
      json list = json::array();
      const fs::path dir = fs::path(o_.assets) / "problems";
      std::error_code ec;
      std::vector<fs::path> files;
      if (!o_.assets.empty() && fs::is_directory(dir, ec))
        for (const auto& e : fs::directory_iterator(dir, ec))
          if (e.path().extension() == ".yaml" && e.is_regular_file(ec)) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        std::string yaml = readFile(f.string());
        for (std::size_t at; (at = yaml.find("../robots/")) != std::string::npos;) yaml.replace(at, 10, "robots/");
        std::string title = f.stem().string();
        if (yaml.rfind("# ", 0) == 0) title = yaml.substr(2, yaml.find('\n') - 2);
        list.push_back({{"name", f.filename().string()}, {"title", title}, {"yaml", yaml}});
      }
      sendJson(res, {{"problems", list}});
    }));

    svr_.Get("/api/lessons", wrap([this](const httplib::Request&, httplib::Response& res) {
      const auto cat = catalog();
      json lessons = json::array(), errors = json::array();
      for (const auto& L : cat.lessons)
        lessons.push_back({{"id", L.id}, {"title", L.title}, {"summary", L.summary},
                           {"steps", L.steps.size()}, {"kind", "lesson"}});
      if (problemLesson_)
        lessons.push_back({{"id", problemLesson_->id}, {"title", problemLesson_->title},
                           {"summary", problemLesson_->summary}, {"steps", 1}, {"kind", "problem"}});
      // paths relative to the lessons folder's parent ("lessons/09-typo/lesson.yaml"): a browser
      // has no use for the server's directory layout
      const std::string base = fs::path(o_.lessons).parent_path().string() + "/";
      const auto relative = [&base](std::string t) {
        for (std::size_t at; !base.empty() && base != "/" && (at = t.find(base)) != std::string::npos;)
          t.erase(at, base.size());
        return t;
      };
      for (const auto& e : cat.errors)
        errors.push_back({{"file", relative(e.file())}, {"key", e.key()}, {"line", e.line()},
                          {"message", relative(e.message())}});
      sendJson(res, {{"lessons", lessons}, {"errors", errors}});
    }));

    svr_.Get(R"(/api/lessons/([^/]+))", wrap([this](const httplib::Request& req, httplib::Response& res) {
      std::string kind;
      const auto L = lesson(req.matches[1], kind);
      json j = lessonJson(*L, kind);
      // The text before the first step section of lesson.md (its title and introduction).
      j["intro"] = "";
      if (kind == "lesson") {
        std::error_code ec;
        const fs::path md = fs::path(L->dir) / "lesson.md";
        if (fs::exists(md, ec)) {
          const std::string text = readFile(md.string());
          const auto cut = text.find("\n## ");
          j["intro"] = text.substr(0, cut == std::string::npos ? text.size() : cut + 1);
        }
      }
      sendJson(res, j);
    }));

    svr_.Get("/api/sessions", wrap([this](const httplib::Request&, httplib::Response& res) {
      json list = json::array();
      std::lock_guard<std::mutex> lock(m_);
      for (const auto& [id, s] : sessions_) list.push_back(s->summary(false));
      sendJson(res, {{"sessions", list}});
    }));

    svr_.Post("/api/sessions", wrap([this](const httplib::Request& req, httplib::Response& res) {
      const json body = parseBody(req);
      onlyFields(body, {"lesson", "step", "params", "problem", "box2d"});
      if (body.contains("box2d") && !body["box2d"].is_boolean())
        throw HttpError{400, "box2d must be true or false", "box2d"};
      std::shared_ptr<const mp::Lesson> L;
      std::string kind;
      if (body.contains("problem")) {
        if (!body["problem"].is_string())
          throw HttpError{400, "problem must be a string of YAML", "problem"};
        if (body.contains("lesson"))
          throw HttpError{400, "give either lesson or problem, not both", "problem"};
        L = problemLesson("inline", "Your problem", body["problem"].get<std::string>(), o_.assets,
                          "<posted problem>");
        kind = "inline";
      } else {
        if (!body.contains("lesson") || !body["lesson"].is_string())
          throw HttpError{400, "lesson (a lesson id string) is required", "lesson"};
        L = lesson(body["lesson"].get<std::string>(), kind);
      }
      int step = 1;
      if (body.contains("step")) {
        const json& s = body["step"];
        if (!s.is_number_integer() || s.get<long long>() < 1 ||
            s.get<long long>() > static_cast<long long>(L->steps.size()))
          throw HttpError{400, "step must be an integer from 1 to " + std::to_string(L->steps.size()),
                          "step"};
        step = s.get<int>();
      }
      const mp::ParameterValues values =
          parseParams(body, *L, L->steps[static_cast<std::size_t>(step - 1)]);
      // The cap counts the sessions being built too: the check and the reservation of a place
      // are one step under the lock, so concurrent creations cannot pass it together.
      std::string id;
      const std::string client = req.remote_addr;
      const bool capped = !loopback_ && o_.maxSessionsPerClient > 0;
      {
        std::lock_guard<std::mutex> lock(m_);
        if (static_cast<int>(sessions_.size()) + building_ >= o_.maxSessions)
          throw HttpError{429, "too many sessions (" + std::to_string(o_.maxSessions) +
                                   "): delete one or wait for idle ones to expire",
                          ""};
        if (capped) {
          int mine = buildingBy_[client];
          for (const auto& [sid, who] : owner_) mine += who == client;
          if (mine >= o_.maxSessionsPerClient)
            throw HttpError{429, "this client already has " + std::to_string(mine) + " sessions (at most " +
                                     std::to_string(o_.maxSessionsPerClient) +
                                     " per client, --max-sessions-per-client): delete one first",
                            ""};
        }
        ++building_;
        ++buildingBy_[client];
        id = newId();
      }
      struct Release {
        SandboxServer& srv;
        const std::string& client;
        ~Release() {
          std::lock_guard<std::mutex> lock(srv.m_);
          --srv.building_;
          if (--srv.buildingBy_[client] <= 0) srv.buildingBy_.erase(client);
        }
      } release{*this, client};
      auto s = std::make_shared<Session>(id, SessionSource{L, step, kind}, values, scheduler_, limits());
      if (body.contains("box2d") && body["box2d"].get<bool>())
        if (auto why = s->setBox2D(true)) throw HttpError{400, "box2d: " + *why, "box2d"};
      {
        std::lock_guard<std::mutex> lock(m_);
        sessions_[id] = s;
        owner_[id] = client;
      }
      json j = s->summary(true);
      sendJson(res, {{"id", id}, {"lesson", L->id}, {"step", step}, {"params", j["params"]},
                     {"state", j["state"]}},
               201);
    }));

    svr_.Get(R"(/api/sessions/([^/]+))", wrap([this](const httplib::Request& req, httplib::Response& res) {
      sendJson(res, session(req.matches[1])->summary(true));
    }));

    svr_.Delete(R"(/api/sessions/([^/]+))", wrap([this](const httplib::Request& req, httplib::Response& res) {
      const std::string id = req.matches[1];
      std::shared_ptr<Session> s;
      {
        std::lock_guard<std::mutex> lock(m_);
        const auto it = sessions_.find(id);
        if (it == sessions_.end()) throw HttpError{404, "no session '" + id + "'", "session"};
        s = it->second;
        sessions_.erase(it);
        owner_.erase(id);
      }
      s->shutdown();
      s.reset();
      releaseMemory();
      sendJson(res, {{"deleted", id}});
    }));

    // Before the commands' route, which would take "speed" or "box2d" for a command.
    svr_.Post(R"(/api/sessions/([^/]+)/speed)", wrap([this](const httplib::Request& req, httplib::Response& res) {
      auto s = session(req.matches[1]);
      const json body = parseBody(req);
      onlyFields(body, {"rate"});
      if (!body.contains("rate") || !body["rate"].is_number())
        throw HttpError{400, "rate (iterations per second, 0 for as fast as possible) is required", "rate"};
      const double rate = body["rate"].get<double>();
      if (!std::isfinite(rate) || rate < 0.0 || rate > 1000.0)
        throw HttpError{400, "rate must be 0 (as fast as possible) or in (0, 1000] iterations per second", "rate"};
      s->setRate(rate);
      sendJson(res, {{"rate", s->rate()}});
    }));

    svr_.Post(R"(/api/sessions/([^/]+)/box2d)", wrap([this](const httplib::Request& req, httplib::Response& res) {
      auto s = session(req.matches[1]);
      const json body = parseBody(req);
      onlyFields(body, {"enabled"});
      if (!body.contains("enabled") || !body["enabled"].is_boolean())
        throw HttpError{400, "enabled (true or false) is required", "enabled"};
      if (auto why = s->setBox2D(body["enabled"].get<bool>())) throw HttpError{400, *why, "box2d"};
      sendJson(res, {{"box2d", s->box2d()}});
    }));

    svr_.Post(R"(/api/sessions/([^/]+)/([^/]+))", wrap([this](const httplib::Request& req, httplib::Response& res) {
      auto s = session(req.matches[1]);
      const std::string name = req.matches[2];
      const auto c = parseCommand(name);
      if (!c)
        throw HttpError{404, "unknown command '" + name + "' (run, pause, iterate, backward, forward, reset)",
                        "command"};
      (void)parseBody(req);  // a body is optional, but must be JSON when given
      if (auto conflict = s->command(*c)) throw HttpError{409, conflict->message, "command"};
      sendJson(res, {{"accepted", name}, {"state", s->summary(false)["state"]}}, 202);
    }));

    svr_.Patch(R"(/api/sessions/([^/]+)/params)", wrap([this](const httplib::Request& req, httplib::Response& res) {
      auto s = session(req.matches[1]);
      const json body = parseBody(req);
      if (!body.contains("params")) throw HttpError{400, "params is required", "params"};
      onlyFields(body, {"params", "warm_start"});
      std::optional<bool> warm;
      if (body.contains("warm_start")) {
        if (!body["warm_start"].is_boolean())
          throw HttpError{400, "warm_start must be true or false", "warm_start"};
        warm = body["warm_start"].get<bool>();
      }
      const auto all = s->setParams(parseParams(body, s->lesson(), s->lessonStep()), warm);
      json p = json::object();
      for (const auto& [k, v] : all) p[k] = v;
      sendJson(res, {{"params", p}, {"state", "running"}});
    }));

    svr_.Get(R"(/api/sessions/([^/]+)/iterations/([^/]+))",
             wrap([this](const httplib::Request& req, httplib::Response& res) {
               auto s = session(req.matches[1]);
               const std::string n = req.matches[2];
               char* end = nullptr;
               const long v = std::strtol(n.c_str(), &end, 10);
               if (n.empty() || *end != '\0' || v < 0 || v > 1000000000)
                 throw HttpError{400, "iteration must be a non-negative integer, got '" + n + "'",
                                 "iteration"};
               std::optional<std::size_t> knot;
               if (req.has_param("knot")) {
                 const std::string k = req.get_param_value("knot");
                 char* kend = nullptr;
                 const long kv = std::strtol(k.c_str(), &kend, 10);
                 if (k.empty() || *kend != '\0' || kv < 0 || kv > 100000000)
                   throw HttpError{400, "knot must be a non-negative integer, got '" + k + "'", "knot"};
                 knot = static_cast<std::size_t>(kv);
               }
               std::vector<int> kept;
               auto j = s->matrices(static_cast<int>(v), kept, knot);
               if (!j) {
                 std::string ks;
                 for (int k : kept) ks += (ks.empty() ? "" : ", ") + std::to_string(k);
                 throw HttpError{404, "iteration " + n + " is not kept (kept: " +
                                          (ks.empty() ? "none" : ks) +
                                          "; the latest 8 within 32 MiB)",
                                 "iteration"};
               }
               if (knot && (*j)["knots"].empty())
                 throw HttpError{404, "iteration " + n + " has no knot " + std::to_string(*knot), "knot"};
               sendJson(res, *j);
             }));

    svr_.Get(R"(/api/sessions/([^/]+)/kkt)", wrap([this](const httplib::Request& req, httplib::Response& res) {
      auto s = session(req.matches[1]);
      if (!req.has_param("knot")) throw HttpError{400, "name the knot: /kkt?knot=K", "knot"};
      const std::string k = req.get_param_value("knot");
      char* end = nullptr;
      const long kv = std::strtol(k.c_str(), &end, 10);
      if (k.empty() || k.size() > 12 || *end != '\0' || kv < 0)
        throw HttpError{400, "knot must be a non-negative integer, got '" + k.substr(0, 32) + "'", "knot"};
      std::size_t knots = 0;
      auto j = s->kkt(static_cast<std::size_t>(kv), knots);
      if (!j)
        throw HttpError{404, "knot " + k + " is not a running knot of the current iterate (" + std::to_string(knots) +
                                 " running knots: 0 … " + std::to_string(knots ? knots - 1 : 0) + ")",
                        "knot"};
      sendJson(res, *j);
    }));

    svr_.Get(R"(/api/sessions/([^/]+)/trajectory\.csv)", wrap([this](const httplib::Request& req, httplib::Response& res) {
      auto s = session(req.matches[1]);
      res.set_header("Content-Disposition", "attachment; filename=\"trajectory.csv\"");
      res.set_content(s->trajectoryCsv(), "text/csv");
    }));

    svr_.Get(R"(/api/sessions/([^/]+)/trajectory\.json)", wrap([this](const httplib::Request& req, httplib::Response& res) {
      res.set_content(session(req.matches[1])->trajectoryJson(), "application/json");
    }));

    svr_.Get(R"(/api/sessions/([^/]+)/meshes/(\d+))", wrap([this](const httplib::Request& req, httplib::Response& res) {
      auto s = session(req.matches[1]);
      const std::string path = s->meshPath(std::stoul(req.matches[2]));
      if (path.empty()) throw HttpError{404, "visual element " + std::string(req.matches[2]) + " has no mesh file", "index"};
      const std::string ext = fs::path(path).extension().string();
      res.set_content(mcop::readRegularFile(path, mcop::kMaxMeshFileBytes, "mesh file"),
                      ext == ".dae" ? "model/vnd.collada+xml" : "application/octet-stream");
    }));

    svr_.Get(R"(/api/sessions/([^/]+)/events)", [this](const httplib::Request& req, httplib::Response& res) {
      try {
        events(req, res);
      } catch (const HttpError& e) {
        sendError(res, e);
      }
    });

    // Static files of the viewer (httplib refuses paths that leave the mount point).
    if (!o_.web.empty()) svr_.set_mount_point("/", o_.web);
    svr_.Get("/", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(
          "<!doctype html><title>mcop sandbox</title><p>The viewer bundle was not found" +
              std::string(o_.web.empty() ? "" : " in " + o_.web) +
              " (build the <code>web</code> target). The API is at <a href=\"/api/lessons\">/api/lessons</a>.",
          "text/html");
    });

    svr_.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
      if (!res.body.empty()) return;
      std::string msg = "HTTP " + std::to_string(res.status);
      if (res.status == 404) msg = "not found: " + req.path;
      if (res.status == 413) msg = "the body is over the payload limit (1 MiB)";
      if (res.status == 400) msg = "malformed HTTP request (a POST or PATCH needs a body, or Content-Length: 0)";
      sendJson(res, {{"error", msg}, {"field", res.status == 413 ? "body" : "path"}}, res.status);
    });
    svr_.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
      std::string msg = "internal error";
      try {
        if (ep) std::rethrow_exception(ep);
      } catch (const std::exception& e) {
        msg = e.what();
      } catch (...) {
      }
      sendJson(res, {{"error", msg}, {"field", ""}}, 500);
    });
    // One line per request (README: `--quiet` turns it off): time, method, path, status, size,
    // and an error's message. Echoed input is bounded.
    if (!o_.quiet)
      svr_.set_logger([](const httplib::Request& req, const httplib::Response& res) {
        const auto clip = [](std::string t, std::size_t n) {
          if (t.size() > n) t = t.substr(0, n) + "…";
          for (char& c : t)
            if (static_cast<unsigned char>(c) < 0x20) c = ' ';
          return t;
        };
        const std::time_t now = std::time(nullptr);
        std::tm tm{};
        localtime_r(&now, &tm);
        char when[16];
        std::strftime(when, sizeof when, "%H:%M:%S", &tm);
        std::string line = std::string(when) + " " + clip(req.method, 8) + " " + clip(req.path, 200) + " " +
                           std::to_string(res.status) + " " + std::to_string(res.body.size()) + "B";
        if (res.status >= 400) {
          const json j = json::parse(res.body, nullptr, false);
          if (j.is_object() && j.contains("error") && j["error"].is_string())
            line += " error: " + clip(j["error"].get<std::string>(), 300);
        }
        logLine(std::move(line));
      });
  }

  // The SSE stream: the whole log from the client's cursor, then new events as they come.
  void events(const httplib::Request& req, httplib::Response& res) {
    auto s = session(req.matches[1]);
    std::uint64_t cursor = 0;
    std::string last = req.get_header_value("Last-Event-ID");
    if (last.empty() && req.has_param("lastEventId")) last = req.get_param_value("lastEventId");
    if (!last.empty()) {
      char* end = nullptr;
      const unsigned long long v = std::strtoull(last.c_str(), &end, 10);
      if (*end != '\0' || last[0] == '-')
        throw HttpError{400, "Last-Event-ID must be an event id, got '" + last + "'", "Last-Event-ID"};
      cursor = v;
    }
    if (streams_.fetch_add(1) >= o_.maxStreams) {
      --streams_;
      throw HttpError{503, "too many open event streams (" + std::to_string(o_.maxStreams) + ")", ""};
    }
    // Releases the stream's slot when httplib is done with the provider (all copies gone).
    // An open stream's connection is not timed (request_deadline.hpp).
    struct Slot {
      SandboxServer* server;
      std::shared_ptr<Session> session;
      DeadlineServer::Untimed untimed;
      Slot(SandboxServer* sv, std::shared_ptr<Session> se, const httplib::Request& req)
          : server(sv), session(std::move(se)), untimed(sv->deadline_, req) {
        ++session->streams;
        session->hadStream = true;
      }
      ~Slot() {
        --session->streams;
        session->touch();
        --server->streams_;
      }
    };
    auto slot = std::make_shared<Slot>(this, s, req);
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Accel-Buffering", "no");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, slot, cursor, silent = 0, batch = std::vector<Event>(),
         lastFlush = std::chrono::steady_clock::time_point()](std::size_t,
                                                             httplib::DataSink& sink) mutable {
          if (stopping_) {
            sink.done();
            return true;
          }
          EventLog& log = slot->session->log();
          const bool open = log.readAfter(cursor, std::chrono::milliseconds(1000), batch);
          if (!open) {
            sink.done();
            return true;
          }
          if (batch.empty()) {
            if (++silent >= 10) {
              silent = 0;
              static const char kKeepalive[] = ": keepalive\n\n";
              if (!sink.write(kKeepalive, sizeof(kKeepalive) - 1)) return false;
            }
            return sink.is_writable();
          }
          silent = 0;
          // Coalesce: at most one write per kFlush per stream, so a fast solver wakes each
          // stream a few dozen times a second instead of once per event (an event waits at most
          // kFlush for its write).
          const auto now = std::chrono::steady_clock::now();
          if (now - lastFlush < kFlush) {
            std::this_thread::sleep_for(kFlush - (now - lastFlush));
            std::vector<Event> more;
            log.readAfter(batch.back().id, std::chrono::milliseconds(0), more, 4096);
            batch.insert(batch.end(), more.begin(), more.end());
          }
          // One write per event: httplib copies each write into a chunk, and events are small
          // (tens of kB) where one concatenated batch could be megabytes of fresh pages.
          for (const auto& e : batch)
            if (!sink.write(e.wire->data(), e.wire->size())) return false;
          cursor = batch.back().id;
          lastFlush = std::chrono::steady_clock::now();
          return true;
        });
  }

  // Expires sessions without an open stream and without a request for longer than the grace
  // period (once a stream was open: the tab closed) or the TTL (never a stream).
  void reapLoop() {
    std::unique_lock<std::mutex> lock(reapM_);
    while (!stopping_) {
      const double ms = std::clamp(std::min(o_.sessionTtl, o_.sessionGrace) * 250.0, 10.0, 1000.0);
      reapCv_.wait_for(lock, std::chrono::milliseconds(static_cast<int>(ms)));
      std::vector<std::shared_ptr<Session>> expired;
      {
        std::lock_guard<std::mutex> l(m_);
        for (auto it = sessions_.begin(); it != sessions_.end();) {
          const double limit = it->second->hadStream ? o_.sessionGrace : o_.sessionTtl;
          if (it->second->streams == 0 && it->second->idleSeconds() > limit) {
            expired.push_back(it->second);
            owner_.erase(it->first);
            it = sessions_.erase(it);
          } else {
            ++it;
          }
        }
      }
      for (auto& s : expired) s->shutdown();
      if (!expired.empty()) {
        expired.clear();
        releaseMemory();
      }
    }
  }

  ServeOptions o_;
  std::vector<std::string> roots_;  // folders robot and mesh files may be opened under
  bool loopback_ = true;            // bound to a loopback address (no token; Host checked)
  std::string token_;               // off loopback: the access token
  std::atomic<int> port_{0};
  std::shared_ptr<Scheduler> scheduler_;  // before the sessions: they end first
  std::unique_ptr<httplib::Server> http_ =
      makeHttpServer(std::chrono::milliseconds(static_cast<long long>(o_.requestDeadline * 1000.0)));
  httplib::Server& svr_ = *http_;
  DeadlineServer* deadline_ = dynamic_cast<DeadlineServer*>(http_.get());  // null: no deadline
  std::mutex m_;
  std::map<std::string, std::shared_ptr<Session>> sessions_;
  int building_ = 0;  // sessions being built (under m_): they count against --max-sessions
  std::map<std::string, std::string> owner_;  // session id → the client address that created it
  std::map<std::string, int> buildingBy_;     // sessions being built per client address
  std::shared_ptr<const mp::Lesson> problemLesson_;
  int nextId_ = 0;
  std::atomic<int> streams_{0};
  std::atomic<bool> stopping_{false};
  std::thread reaper_;
  std::mutex reapM_;
  std::condition_variable reapCv_;
};

const char* kServeUsage =
    "usage: sandbox serve [--host 127.0.0.1] [--port 8080|0] [--web DIR] [--lessons DIR]\n"
    "                     [--assets DIR] [--problem FILE] [--allow DIR]... [--token T]\n"
    "                     [--max-sessions 32]\n"
    "                     [--session-ttl 1800] [--session-grace 60] [--max-streams 48]\n"
    "                     [--threads 64] [--max-knots 5000] [--trajectory-budget 96]\n"
    "                     [--max-session-mb 1024] [--max-sessions-per-client 4]\n"
    "                     [--solvers N] [--request-deadline 30] [--quiet]\n"
    "\n"
    "Starts the HTTP server of the browser viewer (API: sandbox/API.md) and prints\n"
    "`listening on http://HOST:PORT` once it accepts connections. --port 0 picks a free port.\n"
    "--problem opens your problem file as a session beside the lessons. --solvers is the size of the\n"
    "solver pool (default: the number of cores; its threads run at a lower priority than the HTTP\n"
    "and stream threads, sessions take turns by iteration). By default the lessons,\n"
    "assets and the web bundle are found next to the executable (build tree or install prefix).\n"
    "Off loopback (--host 0.0.0.0, a classroom) one client address may hold at most\n"
    "--max-sessions-per-client sessions at once (0: no cap).\n"
    "A connection must deliver each request (headers and body) within --request-deadline\n"
    "seconds of waiting for it, or it is closed (slow clients cannot hold a worker; 0: none).\n"
    "It logs one line per request (and its error) on stdout; --quiet turns that off.\n"
    "Ctrl-C stops it.\n";

int serve(int argc, char** argv);

}  // namespace

int runServe(int argc, char** argv) {
  try {
    return serve(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "sandbox serve: " << e.what() << "\n\n" << kServeUsage;
    return 2;
  }
}

struct EmbeddedServer::Impl {
  std::unique_ptr<SandboxServer> server;
  std::thread thread;
  int port = 0;
};

EmbeddedServer::EmbeddedServer(const std::string& lessons, const std::string& assets, int solvers)
    : impl_(std::make_unique<Impl>()) {
  ServeOptions o;
  o.port = 0;
  o.lessons = lessons;
  o.assets = assets;
  o.solvers = solvers;
  o.quiet = true;
  signal(SIGPIPE, SIG_IGN);  // a client that goes away mid-answer is not a reason to die
  impl_->server = std::make_unique<SandboxServer>(o);
  impl_->port = impl_->server->bind();
  if (impl_->port <= 0) throw mcop::Error("EmbeddedServer: cannot listen on 127.0.0.1");
  SandboxServer* s = impl_->server.get();
  impl_->thread = std::thread([s] { s->listen(); });
  while (!s->running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

EmbeddedServer::~EmbeddedServer() {
  impl_->server->stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int EmbeddedServer::port() const { return impl_->port; }

namespace {

int serve(int argc, char** argv) {
  // glibc gives threads arenas of their own, up to 8 per core: the 64 to 1024 HTTP workers would
  // spread over 16 arenas, each keeping its own freed memory, and the resident size crept up for
  // thousands of requests without a leak (tests/server/soak_test.py). Four arenas serve two
  // solver threads and the HTTP workers; MALLOC_ARENA_MAX in the environment still decides.
#if defined(__GLIBC__) && defined(M_ARENA_MAX)
  if (!std::getenv("MALLOC_ARENA_MAX")) mallopt(M_ARENA_MAX, 4);
#endif
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << kServeUsage;
      return 0;
    }
  const Args args(argc, argv, 2,
                  {"--host", "--port", "--web", "--lessons", "--assets", "--problem", "--allow", "--token", "--max-sessions",
                   "--max-sessions-per-client",
                   "--session-ttl", "--session-grace", "--trajectory-budget", "--max-session-mb", "--max-streams", "--threads", "--max-knots", "--solvers", "--request-deadline"},
                  {"--quiet"});
  ServeOptions o;
  if (auto v = args.value("--host")) o.host = *v;
  if (auto v = args.value("--token")) {
    if (v->size() < 16 || v->find_first_of(" \t\r\n&?#/") != std::string::npos)
      throw UsageError("--token: at least 16 characters, without spaces or URL delimiters");
    o.token = *v;
  }
  if (auto v = args.value("--port")) o.port = parseInteger(*v, "--port", 0, 65535);
  if (auto v = args.value("--max-sessions")) o.maxSessions = parseInteger(*v, "--max-sessions", 1, 10000);
  if (auto v = args.value("--max-sessions-per-client"))
    o.maxSessionsPerClient = parseInteger(*v, "--max-sessions-per-client", 0, 10000);
  if (auto v = args.value("--session-ttl")) o.sessionTtl = parseNumber(*v, "--session-ttl", 0.01, 1e7);
  if (auto v = args.value("--max-session-mb"))
    o.maxSessionBytes = static_cast<std::size_t>(parseNumber(*v, "--max-session-mb", 16, 1e6)) << 20;
  if (auto v = args.value("--trajectory-budget"))
    o.trajectoryBudget = static_cast<std::size_t>(parseNumber(*v, "--trajectory-budget", 0.01, 1e6) * 1048576.0);
  if (auto v = args.value("--session-grace"))
    o.sessionGrace = parseNumber(*v, "--session-grace", 0.01, 1e7);
  if (auto v = args.value("--max-streams")) o.maxStreams = parseInteger(*v, "--max-streams", 1, 10000);
  if (auto v = args.value("--request-deadline")) {
    o.requestDeadline = parseNumber(*v, "--request-deadline", 0.0, 3600.0);
    if (o.requestDeadline > 0.0 && o.requestDeadline < 0.1)
      throw UsageError("--request-deadline: 0 (none) or at least 0.1 s, got " + *v);
  }
  if (auto v = args.value("--threads")) o.threads = parseInteger(*v, "--threads", 4, 4096);
  if (auto v = args.value("--max-knots")) o.maxKnots = parseInteger(*v, "--max-knots", 1, 100000);
  if (auto v = args.value("--solvers")) o.solvers = parseInteger(*v, "--solvers", 1, 256);
  o.quiet = args.has("--quiet");
  if (o.maxStreams > o.threads - 4)
    throw UsageError("--max-streams must leave at least 4 of the --threads for ordinary requests");
  auto dir = [&](const std::string& flag, const std::string& name,
                 const std::vector<fs::path>& extra) -> std::string {
    if (auto v = args.value(flag)) {
      std::error_code ec;
      if (!fs::is_directory(*v, ec)) throw UsageError(flag + ": no folder '" + *v + "'");
      return fs::weakly_canonical(*v).string();
    }
    return findResource(name, extra);
  };
  o.lessons = dir("--lessons", "lessons", {});
  o.assets = dir("--assets", "assets", {});
  o.web = dir("--web", "web", {fs::path(MCOP_BINARY_DIR) / "web"});
  // The source tree's web/ holds the sources, not a bundle: only a folder with index.html serves.
  if (!o.web.empty() && !fs::exists(fs::path(o.web) / "index.html")) o.web.clear();
  if (!o.web.empty() && fs::path(o.web) == fs::weakly_canonical(fs::path(MCOP_SOURCE_DIR) / "web") &&
      !fs::exists(fs::path(o.web) / "assets"))
    o.web.clear();
  if (auto v = args.value("--problem")) o.problem = *v;
  for (const auto& d : args.values("--allow")) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw UsageError("--allow: no folder '" + d + "'");
    o.allow.push_back(d);
  }
  if (parseOnly()) return 0;
  if (o.lessons.empty()) std::cerr << "sandbox serve: warning: no lessons folder found\n";
  if (o.web.empty())
    std::cerr << "sandbox serve: warning: no viewer bundle found (build the `web` target); the API works\n";

  // SIGINT / SIGTERM are handled by one thread (sigwait), never inside the server's threads.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  if (!o.quiet) startRequestLog();  // after the mask: its thread, like every other, ignores them
  signal(SIGPIPE, SIG_IGN);

  std::unique_ptr<SandboxServer> server;
  try {
    server = std::make_unique<SandboxServer>(o);
  } catch (const std::exception& e) {
    std::cerr << "sandbox serve: " << (o.problem.empty() ? "" : o.problem + ": ") << e.what() << '\n';
    return 2;
  }
  const int port = server->bind();
  if (port <= 0) {
    std::cerr << "sandbox serve: cannot listen on " << o.host << ":" << o.port
              << " (in use, or not an address of this machine)\n";
    return 1;
  }
  std::cout << "lessons " << (o.lessons.empty() ? "(none)" : o.lessons) << "\n"
            << "web " << (o.web.empty() ? "(none)" : o.web) << "\n"
            << "solvers " << server->solverWorkers() << " (lower priority: "
            << (server->solverLowPriority() ? "yes" : "no, the OS refused") << ")\n"
            << "listening on http://" << o.host << ":" << port << std::endl;
  if (!server->token().empty())
    std::cout << "not on loopback: open http://" << o.host << ":" << port << "/?token=" << server->token()
              << " (every API request needs the token)" << std::endl;
  std::atomic<bool> listening{true};
  std::thread signals([&server, &listening, set] {
    int sig = 0;
    sigwait(&set, &sig);
    // A signal may come before listen() has started: repeat the stop until it has returned.
    while (listening) {
      server->stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  server->listen();
  listening = false;
  server->stop();
  pthread_kill(signals.native_handle(), SIGTERM);  // wakes the signal thread if no signal came
  signals.join();
  server.reset();
  drainRequestLog(std::chrono::milliseconds(2000));
  std::cout << "stopped" << std::endl;
  return 0;
}

}  // namespace

}  // namespace sandbox
