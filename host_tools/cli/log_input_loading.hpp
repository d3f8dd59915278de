// Loads what `rvplayer replay` and `rvplayer diagnose` both start from: the on-board log + the
// identified model -> ReplayInput, with the accident definition from the scenario (if given) and
// accident.json (given, or LOG's directory's accident.json if there is one). Host only.
// Throws std::exception (invalid_argument / runtime_error) on a bad log, model, scenario or JSON.
#pragma once
#include <ostream>
#include <string>

#include "host_tools/logfile/log_file.hpp"
#include "host_tools/replay/replay_input.hpp"

namespace rvp::cli {

struct LogInputPaths {
  std::string log, model, scenario, accident;  // scenario and accident may be empty
  rvp::logfile::LoadOptions load;              // which power-up of the card (--boot)
};

// When the card holds more than one power-up, says on `note` which one is replayed and how to
// pick another (nothing otherwise).
rvp::replay::ReplayInput load_log_replay_input(const LogInputPaths& paths, std::ostream& note);

// The recorded accident is a crash into an obstacle (or a person) and no scenario gives the
// site's map of them: the replay cannot meet the obstacle, and the log reads as if the vehicle
// had gone on unharmed. replay warns, diagnose refuses.
bool lacks_site_map(const LogInputPaths& paths, const rvp::replay::ReplayInput& in);

// "--boot ID": the power-up to read (rvplayer log / replay / diagnose). Throws UsageError.
rvp::logfile::LoadOptions parse_boot_option(const std::string& option, const std::string& value);

// One line per power-up when the card holds more than one, and which one was read.
void print_power_ups(const rvp::logfile::LogFile& log, std::ostream& out);

}  // namespace rvp::cli
