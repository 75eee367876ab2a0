// bench_server — the cost of streaming (issue 6): a session's solve time with 0 and with 4
// connected SSE clients, and the delay from an iteration's end to its event reaching a client.
//
// The program starts `sandbox serve --port 0` (the executable CMake built beside it), creates one
// session per benchmark iteration, connects N clients that read the whole stream, sends `run` and
// waits for the `checks` event. The solve time is the server's own: the `stamp` of the final
// status event minus the stamp of the `running` status (steady clock, µs), so the polling of the
// benchmark itself does not count; `server_cpu_ms` is the CPU time all the server's threads
// used from `run` until every client has read the last event (robust on a busy machine). Latency: for each `iteration` event a client receives,
// now − stamp (both CLOCK_MONOTONIC, one machine), reported as p50/p95 counters (µs).
//
//   build/bin/bench_server [--benchmark_repetitions=3] [--benchmark_filter=Classroom]
//   (MCOP_BENCH_SOLVERS=N passes --solvers N to the server; MCOP_BENCH_SANDBOX=PATH runs that
//   sandbox executable instead of the one built beside this program)
#include <httplib.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <sstream>
#include <string_view>
#include <thread>
#include <vector>

#ifndef MCOP_SANDBOX_BIN
#define MCOP_SANDBOX_BIN "sandbox"
#endif
#ifndef MCOP_SOURCE_DIR
#define MCOP_SOURCE_DIR "."
#endif

extern char** environ;

namespace {

using nlohmann::json;

std::int64_t nowMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The server process, started once for the whole program.
struct ServerProcess {
  pid_t pid = -1;
  int port = 0;
  ServerProcess() {
    // MCOP_BENCH_SANDBOX=PATH runs another sandbox executable (an A/B of two builds)
    const std::string bin = std::getenv("MCOP_BENCH_SANDBOX") ? std::getenv("MCOP_BENCH_SANDBOX") : MCOP_SANDBOX_BIN;
    const std::string lessons = std::string(MCOP_SOURCE_DIR) + "/lessons";
    const std::string problem = std::string(MCOP_SOURCE_DIR) + "/assets/problems/quadruped_touchdown.yaml";
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    std::vector<std::string> args = {bin, "serve", "--port", "0", "--lessons", lessons,
                                     "--problem", problem, "--max-sessions", "1000"};
    if (const char* solvers = std::getenv("MCOP_BENCH_SOLVERS")) {
      args.push_back("--solvers");
      args.push_back(solvers);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("cannot start " + bin);
    close(fds[1]);
    FILE* out = fdopen(fds[0], "r");
    char line[512];
    while (fgets(line, sizeof line, out)) {
      if (std::sscanf(line, "listening on http://127.0.0.1:%d", &port) == 1) break;
    }
    if (port == 0) throw std::runtime_error("the server did not start");
    // keep reading stdout in the background so the server never blocks on a full pipe
    std::thread([out] {
      char buf[512];
      while (fgets(buf, sizeof buf, out)) {
      }
      fclose(out);
    }).detach();
  }
  ~ServerProcess() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
  }
};

ServerProcess& server() {
  static ServerProcess s;
  return s;
}

// A light SSE client: reads the session's stream and calls onEvent(type, data) for each event
// (data unparsed) until it returns false. `now` is the client's clock when the chunk holding the
// event arrived. Returns the HTTP status (0: no answer).
using EventFn = std::function<bool(std::string_view type, std::string_view data, std::int64_t now)>;
int readStream(const std::string& sid, const EventFn& onEvent, std::atomic<bool>* connected = nullptr) {
  httplib::Client cli("127.0.0.1", server().port);
  cli.set_read_timeout(300, 0);
  std::string buf;
  auto res = cli.Get(("/api/sessions/" + sid + "/events").c_str(), [&](const char* data, size_t n) {
    const std::int64_t now = nowMicros();
    if (connected) *connected = true;
    buf.append(data, n);
    std::size_t pos = 0;
    bool more = true;
    while (more) {
      const auto end = buf.find("\n\n", pos);
      if (end == std::string::npos) break;
      const auto ev = buf.find("event: ", pos), da = buf.find("data: ", pos);
      if (ev < end && da < end) {
        const std::string_view type(buf.data() + ev + 7, buf.find('\n', ev) - ev - 7);
        more = onEvent(type, std::string_view(buf.data() + da + 6, end - da - 6), now);
      }
      pos = end + 2;
    }
    buf.erase(0, pos);
    return more;
  });
  return res ? res->status : 0;
}

/// The `stamp` of an event's data (µs, the server's steady clock).
std::int64_t stampOf(std::string_view data) {
  const auto st = data.find("\"stamp\":");
  return st == std::string_view::npos ? 0 : std::atoll(data.data() + st + 8);
}

// Reads a session's stream until `checks`; collects the latency of every `iteration` event and
// the stamps of the status events.
struct StreamReader {
  std::vector<std::int64_t> latencies;
  std::int64_t runningStamp = 0, doneStamp = 0;
  std::atomic<bool> finished{false};
  std::thread thread;

  void start(const std::string& sid) {
    thread = std::thread([this, sid] {
      readStream(sid, [&](std::string_view type, std::string_view data, std::int64_t now) {
        if (type == "iteration") {
          latencies.push_back(now - stampOf(data));
        } else if (type == "status") {
          const json j = json::parse(data);
          if (j["state"] == "running" && runningStamp == 0) runningStamp = j["stamp"];
          if (j["state"] != "running" && j["state"] != "idle") doneStamp = j["stamp"];
        } else if (type == "checks") {
          return false;
        }
        return true;
      });
      finished = true;
    });
  }
};

// CPU time (ns) the server has used so far: utime + stime of /proc/PID/stat, which counts the
// threads that have ended too (a per-thread sum would lose a deleted session's thread).
double serverCpuNs() {
  std::ifstream in("/proc/" + std::to_string(server().pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));  // after "(comm) "
  std::string f;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> f; ++i)
    if (i == 14 || i == 15) ticks += std::stod(f);  // utime, stime
  return ticks * 1e9 / static_cast<double>(sysconf(_SC_CLK_TCK));
}

void solveWithClients(benchmark::State& state, const std::string& lesson) {
  const int clients = static_cast<int>(state.range(0));
  httplib::Client cli("127.0.0.1", server().port);
  std::vector<std::int64_t> latencies;
  double cpuNs = 0.0;
  for (auto _ : state) {
    auto res = cli.Post("/api/sessions", json({{"lesson", lesson}}).dump(), "application/json");
    if (!res || res->status != 201) {
      state.SkipWithError("cannot create a session");
      return;
    }
    const std::string sid = json::parse(res->body)["id"];
    std::vector<std::unique_ptr<StreamReader>> readers;
    for (int c = 0; c < clients; ++c) {
      readers.push_back(std::make_unique<StreamReader>());
      readers.back()->start(sid);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the streams have sent the log
    const double cpu0 = serverCpuNs();
    cli.Post(("/api/sessions/" + sid + "/run").c_str(), "", "application/json");
    // Wait for the end (cheap polling; the measured time is the server's own).
    for (;;) {
      auto s = cli.Get(("/api/sessions/" + sid).c_str());
      const std::string st = json::parse(s->body)["state"];
      if (st != "running") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (auto& r : readers) r->thread.join();
    cpuNs += serverCpuNs() - cpu0;
    // The solve's own duration from its status events (read afterwards: the whole log).
    StreamReader log;
    log.start(sid);
    log.thread.join();
    for (auto& r : readers) {
      latencies.insert(latencies.end(), r->latencies.begin(), r->latencies.end());
    }
    state.SetIterationTime(static_cast<double>(log.doneStamp - log.runningStamp) * 1e-6);
    cli.Delete(("/api/sessions/" + sid).c_str());
  }
  state.counters["server_cpu_ms"] = cpuNs * 1e-6 / static_cast<double>(state.iterations());
  if (!latencies.empty()) {
    std::sort(latencies.begin(), latencies.end());
    state.counters["lat_p50_us"] = static_cast<double>(latencies[latencies.size() / 2]);
    state.counters["lat_p95_us"] = static_cast<double>(latencies[latencies.size() * 95 / 100]);
    state.counters["lat_max_us"] = static_cast<double>(latencies.back());
  }
}

// ---- a classroom: N learners at once (issue 17) --------------------------------------------
// Each learner (its own threads, as a browser tab would be) posts
// assets/problems/quadruped_touchdown.yaml as an inline problem, opens the session's stream,
// presses run and reads until its `checks` event. Reported per round: wall time from the first
// run to the last learner's checks (the manual time), each learner's time from its run to its
// checks (p50, max, and max / mean: fair share), the latency of `iteration` events (client steady
// clock − the event's stamp: p50 / p95 / max), 5xx answers, the server's CPU time.
std::string inlineQuadruped() {
  std::ifstream in(std::string(MCOP_SOURCE_DIR) + "/assets/problems/quadruped_touchdown.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string y = ss.str();
  // an inline problem's files resolve against the assets folder
  for (std::size_t p; (p = y.find("../robots/")) != std::string::npos;) y.replace(p, 10, "robots/");
  return y;
}

struct Learner {
  std::vector<std::int64_t> latencies;
  std::int64_t runAt = 0, doneAt = 0;
  int errors5xx = 0;
  bool ok = false;
};

void learn(Learner& L, const std::string& problem, std::atomic<int>& ready, const std::atomic<bool>& go) {
  httplib::Client cli("127.0.0.1", server().port);
  cli.set_read_timeout(300, 0);
  auto res = cli.Post("/api/sessions", json({{"problem", problem}}).dump(), "application/json");
  if (!res || res->status != 201) {
    if (res && res->status >= 500) ++L.errors5xx;
    ++ready;
    return;
  }
  const std::string sid = json::parse(res->body)["id"];
  std::atomic<bool> streaming{false}, ended{false};
  std::thread reader([&] {
    const int status = readStream(
        sid,
        [&](std::string_view type, std::string_view data, std::int64_t now) {
          if (type == "iteration") L.latencies.push_back(now - stampOf(data));
          if (type == "checks" && L.runAt) {
            L.doneAt = now;
            L.ok = true;
            return false;
          }
          return true;
        },
        &streaming);
    if (status >= 500) ++L.errors5xx;
    ended = true;
  });
  while (!streaming && !ended) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ++ready;
  while (!go) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  L.runAt = nowMicros();
  auto r = cli.Post(("/api/sessions/" + sid + "/run").c_str(), "{}", "application/json");
  if (!r || r->status >= 500) ++L.errors5xx;
  reader.join();
  cli.Delete(("/api/sessions/" + sid).c_str());
}

void BM_Classroom(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string problem = inlineQuadruped();
  std::vector<std::int64_t> lat, times;
  int errors = 0, failed = 0;
  double cpuNs = 0.0, fair = 0.0;
  for (auto _ : state) {
    std::vector<Learner> learners(static_cast<std::size_t>(n));
    std::atomic<int> ready{0};
    std::atomic<bool> go{false};
    std::vector<std::thread> threads;
    for (auto& L : learners) threads.emplace_back([&, p = &L] { learn(*p, problem, ready, go); });
    while (ready < n) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const double cpu0 = serverCpuNs();
    const std::int64_t t0 = nowMicros();
    go = true;
    for (auto& t : threads) t.join();
    std::int64_t last = t0;
    double sum = 0.0, worst = 0.0;
    int done = 0;
    for (auto& L : learners) {
      errors += L.errors5xx;
      if (!L.ok) {
        ++failed;
        continue;
      }
      last = std::max(last, L.doneAt);
      const double t = static_cast<double>(L.doneAt - L.runAt);
      times.push_back(L.doneAt - L.runAt);
      sum += t;
      worst = std::max(worst, t);
      ++done;
      lat.insert(lat.end(), L.latencies.begin(), L.latencies.end());
    }
    cpuNs += serverCpuNs() - cpu0;
    fair = std::max(fair, done ? worst / (sum / done) : 0.0);
    state.SetIterationTime(static_cast<double>(last - t0) * 1e-6);
  }
  const double rounds = static_cast<double>(state.iterations());
  state.counters["server_cpu_ms"] = cpuNs * 1e-6 / rounds;
  state.counters["errors_5xx"] = errors;
  state.counters["not_final"] = failed;
  state.counters["max_over_mean"] = fair;
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    state.counters["client_p50_ms"] = static_cast<double>(times[times.size() / 2]) * 1e-3;
    state.counters["client_max_ms"] = static_cast<double>(times.back()) * 1e-3;
  }
  if (!lat.empty()) {
    std::sort(lat.begin(), lat.end());
    state.counters["lat_p50_ms"] = static_cast<double>(lat[lat.size() / 2]) * 1e-3;
    state.counters["lat_p95_ms"] = static_cast<double>(lat[lat.size() * 95 / 100]) * 1e-3;
    state.counters["lat_max_ms"] = static_cast<double>(lat.back()) * 1e-3;
  }
}

void BM_SolvePendulum(benchmark::State& state) { solveWithClients(state, "02-backward-pass"); }
void BM_SolveQuadruped(benchmark::State& state) { solveWithClients(state, "problem"); }

BENCHMARK(BM_SolvePendulum)->Arg(0)->Arg(4)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SolveQuadruped)->Arg(0)->Arg(4)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Classroom)->Arg(1)->Arg(10)->Arg(30)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
