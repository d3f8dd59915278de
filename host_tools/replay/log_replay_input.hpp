// Log adapter: a decoded on-board log (host_tools/logfile LogFile) + the identified model ->
// ReplayInput. Host only.
//
// Events: parameter sets are always commands (the autopilot never sets parameters itself);
// mode changes and arm/disarm are commands when their source is SOURCE_GCS (core reason
// kCommand), otherwise the autopilot raised them (crash check, land complete...) and they go to
// autopilot_events; mission items with started = false at one t_us form one MissionUpload
// event; started = true (the active item changed) is the autopilot's own and is dropped.
// LIMIT: the log does not carry MissionItem::here; TAKEOFF, LAND and RTL items at (0, 0) are
// read as "here" (what build_mission and Mission::land_here() produce), others as positions.
// Raw sensors: records with the same t_us (a split RawSensors record) are merged.
// The accident spec is left empty (crash only); accident_spec_from() fills it from the scenario
// and accident.json when the investigator has them.
#pragma once
#include <string>

#include "core/logger/logger_model.hpp"
#include "host_tools/logfile/log_file.hpp"
#include "host_tools/replay/replay_input.hpp"
#include "scenario.pb.h"

namespace rvp::replay {

ReplayModel replay_model_from(const rvp::core::LoggerModel& m);

// Throws std::invalid_argument if the log has no Boot record with a loop rate or the model is for
// another vehicle.
ReplayInput replay_input_from_log(const rvp::logfile::LogFile& log, const rvp::core::LoggerModel& model);

// The scenario's accident definition, planned mission and obstacles (the map of the accident
// site). obstacles_from_scenario follows the field simulator's default sizes.
AccidentSpec accident_spec_from(const rvp::proto::Scenario& scenario);
std::vector<rvp::fieldsim::ObstacleShape> obstacles_from_scenario(const rvp::proto::Environment& env);

// Reads "accident", "kind", "t_s", "pos_ned_m" and "vehicle" of an accident.json written by
// `rvplayer fly` into spec; optional keys that are absent leave spec unchanged. Throws
// std::runtime_error naming the file, the line and the key if the file cannot be read or a
// present key's value is malformed, and naming the file if it is not a complete JSON object (cut
// short) or has no "accident" key (whether it happened: the one key every record needs).
void read_accident_json(const std::string& path, AccidentSpec* spec);
// The same on the file's text; `origin` names it in errors.
void parse_accident_json(const std::string& text, const std::string& origin, AccidentSpec* spec);

}  // namespace rvp::replay
