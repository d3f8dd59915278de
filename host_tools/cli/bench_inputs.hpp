// What the benchmarks (`rvplayer eval`, `rvplayer log size-bench`) read besides their options:
// the built-in scenario directory and the identified models, both checked before anything is
// flown, so a wrong input is an error message and not a table of numbers about something else.
// Host only; throws std::runtime_error (exit 1 in main) naming the file or directory.
#pragma once
#include <string>

#include "core/logger/logger_model.hpp"
#include "scenario.pb.h"

namespace rvp::cli {

// The source tree's scenarios/ (RVP_SOURCE_SCENARIO_DIR, set by CMake) when it exists, so the
// benchmarks find their scenarios from any working directory; ./scenarios otherwise (a binary
// whose tree has moved, run from a checkout).
std::string default_scenario_dir();

// Reads dir/name. When dir or the file is missing, throws naming both and `option`, the option
// that picks another directory (a bare "cannot open" said nothing of --scenarios).
rvp::proto::Scenario load_builtin_scenario(const std::string& dir, const std::string& name, const std::string& option);

// load_model_file, refusing a model of the other vehicle than `option` (--quad-model or
// --rover-model) asks for: a swapped pair used to run and print plausible-looking numbers.
rvp::core::LoggerModel load_model_for(const std::string& option, const std::string& path, bool quad);

// Refuses to fly `sc` with a model of the other vehicle, as `rvplayer fly --model` does.
void check_model_flies(const rvp::core::LoggerModel& model, const std::string& model_path,
                       const rvp::proto::Scenario& sc, const std::string& scenario_path);

}  // namespace rvp::cli
