// PX4 events -> core::Event: parameter sets (px4_param_map.hpp), mode changes and arming from
// vehicle_status (px4_mode_map.hpp), mission items from navigator_mission_item / mission_result.
// Each function appends to f->events (unsorted; the importer sorts them) and says in f->warnings
// / f->unmapped_params what it could not map. Host only.
#pragma once
#include <cstdint>

#include "host_tools/importers/imported_flight.hpp"
#include "host_tools/importers/px4_geo_origin.hpp"
#include "host_tools/importers/ulog_reader.hpp"

namespace rvp::importers {

struct Px4EventContext {
  uint64_t first_tick_us = 0;  // where the initial state (parameters, mission) is set
  GeoOrigin origin;            // of the imported flight's NED frame
};

// Initial parameters that differ from our defaults become sets at first_tick_us (old value: our
// default); changes in the data section become sets at their time (old value: the previous one).
void import_px4_params(const UlogFile& log, const Px4EventContext& ctx, ImportedFlight* f);
// vehicle_status nav_state / arming_state changes (the first sample sets the initial mode).
void import_px4_status(const UlogFile& log, ImportedFlight* f);
// The mission as far as the log shows it (PX4 does not log the upload): one kMissionItem per item
// navigator_mission_item shows, at first_tick_us; kMissionCurrent at each change of the current
// item (mission_result.seq_current, else navigator_mission_item.sequence_current). z_m is above
// ctx.origin: a relative altitude gets home_position's height above it (none without that topic).
void import_px4_mission(const UlogFile& log, const Px4EventContext& ctx, ImportedFlight* f);

}  // namespace rvp::importers
