#pragma once
// The request log of `sandbox serve`: one line per request on stdout, written by a thread of its
// own so that an HTTP thread never waits for the terminal (or for a pipe nobody reads). Lines
// beyond a bounded queue are dropped and counted. One log per process, alive until it exits (a
// writer stuck on a full pipe must not keep the server from stopping, nor touch freed memory).
#include <chrono>
#include <string>

namespace sandbox {

/// Turn the log on (sandbox serve without --quiet); off, line() does nothing.
void startRequestLog();
/// Queue one line (without its newline).
void logLine(std::string text);
/// Wait until the queued lines are written, at most `timeout`.
void drainRequestLog(std::chrono::milliseconds timeout);

}  // namespace sandbox
