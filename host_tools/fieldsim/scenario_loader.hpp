// Scenario loading: protobuf text format (proto/scenario.proto) into rvp::proto::Scenario, with
// errors a person can act on. Host only; throws ScenarioError (host_tools may throw internally;
// the CLI converts it to a message and an exit code).
//
// Errors name the file, line, column and, where the parser knows it, the field; semantic checks
// after parsing (vehicle set, duration > 0, mission non-empty, sensors and vectors well formed,
// events in time order not required) name the field path, e.g. "event[3].short_spoof.duration_s".
#pragma once
#include <stdexcept>
#include <string>

#include "scenario.pb.h"

namespace rvp::fieldsim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses `text` (named `source_name` in messages). Throws ScenarioError.
rvp::proto::Scenario parse_scenario_text(const std::string& text, const std::string& source_name);

// Reads and parses a file. Throws ScenarioError (also when the file cannot be read).
rvp::proto::Scenario load_scenario_file(const std::string& path);

// Semantic checks; throws ScenarioError naming `source_name` and the field path.
void validate_scenario(const rvp::proto::Scenario& s, const std::string& source_name);

}  // namespace rvp::fieldsim
