// Loads what `rvplayer replay` and `rvplayer diagnose` both start from: the on-board log + the
// identified model -> ReplayInput, with the accident definition from the scenario (if given) and
// accident.json (given, or LOG's directory's accident.json if there is one). Host only.
// Throws std::exception (invalid_argument / runtime_error) on a bad log, model, scenario or JSON.
#pragma once
#include <string>

#include "host_tools/replay/replay_input.hpp"

namespace rvp::cli {

struct LogInputPaths {
  std::string log, model, scenario, accident;  // scenario and accident may be empty
};

rvp::replay::ReplayInput load_log_replay_input(const LogInputPaths& paths);

}  // namespace rvp::cli
