#pragma once
// The Box2D replays of a solved problem as the sandbox shows them: the JSON of `--box2d --json`
// and of the server's `box2d` event (sandbox/API.md), and the table `--box2d` prints on stderr.
#include <iosfwd>
#include <nlohmann/json.hpp>

#include "mcop/box2d/problem_replay.hpp"

namespace sandbox {

/// One replay's figures: max/final joint error (rad), max translation error (m), max frame error
/// (m), per coordinate and per frame, force and impulse errors (null when nothing was compared),
/// notes. With `curves`, also the deviation curves {coordinates, units, t, values}.
nlohmann::json replayJson(const mcop::box2d::ReplayResult& r, bool curves = false);
/// {"dt", "open_loop", "closed_loop", "warnings"}.
nlohmann::json box2dJson(const mcop::box2d::ProblemReplay& r, bool curves = false);
/// The deviations as a few lines of text (for stderr).
void printBox2D(std::ostream& os, const mcop::box2d::ProblemReplay& r);

}  // namespace sandbox
