// Replay outputs for `rvplayer replay --out DIR`: the replayed trace (replay.csv), the recorded
// state records (recorded.csv), the outcome (outcome.json: policy, accident, reproduction,
// pre-accident error, applied events) and an SVG plot of recorded vs. replayed position and
// attitude (replay.svg). Deterministic text (fixed formatting). Host only; throws
// std::runtime_error on I/O errors.
#pragma once
#include <string>

#include "host_tools/replay/replay_input.hpp"
#include "host_tools/replay/replay_outcome.hpp"

namespace rvp::replay {

void write_trace_csv(const ReplayOutcome& o, const std::string& path);
void write_recorded_csv(const ReplayInput& in, const std::string& path);
std::string outcome_json(const ReplayInput& in, const ReplayOutcome& o);
std::string replay_svg(const ReplayInput& in, const ReplayOutcome& o);
// All four into dir (created if needed).
void write_replay_outputs(const ReplayInput& in, const ReplayOutcome& o, const std::string& dir);
// One line: accident / reproduction / pre-accident error.
std::string outcome_line(const ReplayOutcome& o);

}  // namespace rvp::replay
