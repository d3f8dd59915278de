// ArduPilot DataFlash discrete messages -> core::Event (parameter sets, mode changes, mission
// items, arming), in time order (equal times: file order).
//
//   PARM       the boot dump (the run of PARM messages at the start of the log, ending at the
//              first name that repeats or a PARM more than 5 s after the one before it) is the
//              initial table: returned in boot_params, and each value our ParamTable knows that
//              differs from our default (bit comparison) is a kParamSet at the first tick (the
//              first IMU sample; old value our default), as the PX4 importer does with its initial
//              parameters. Every later PARM is a kParamSet (old value: the value the replayer
//              holds for that name, else our table's default; no earlier than the first tick)
//              when our ParamTable knows the name, else a line of unmapped_params. A value
//              outside our table's range is imported as logged, with a warning (the replayer
//              refuses it and keeps the old value), as the PX4 importer does. Sensor calibration
//              (COMPASS_OFS_*, INS_ACCOFFS_*) is no event: ArduPilot logs IMU and MAG already
//              corrected by it; each such PARM is a line of `calibration`.
//   MODE       ModeNum (Mode in old logs) -> kModeChange. Our mode numbers ARE ArduPilot's
//              (core/control/copter_mode.hpp): Copter 0 STABILIZE, 2 ALT_HOLD, 3 AUTO, 4 GUIDED,
//              5 LOITER, 6 RTL, 9 LAND; Rover 0 MANUAL, 4 HOLD, 10 AUTO, 11 RTL, 15 GUIDED.
//              Others (e.g. Copter 16 POSHOLD) are not events: a warning each. Rsn 7 GPS_GLITCH,
//              8 MISSION_END, 19 CRASH_FAILSAFE map to our reasons, any other to kCommand.
//   EV / ARM   EV Id 10 ARMED / 11 DISARMED, ARM ArmState -> kArm on every change of state (a
//              log with both says each change twice; one event).
//   CMD / MISE CMD is an uploaded mission item, MISE an executed one (kMissionCurrent); a CMD
//              repeating an uploaded item while armed is an execution too (older firmware logged
//              CMD at both). ArduPilot's item 0 is home: not an event; our seq = CNum - 1.
//              Position NED from the import's origin, altitude above the origin (home's altitude
//              from item 0 or ORGN added for relative frames).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/control/event.hpp"
#include "core/control/param_table.hpp"
#include "host_tools/importers/ardupilot_local_frame.hpp"
#include "host_tools/importers/ardupilot_streams.hpp"

namespace rvp::importers {

struct ArdupilotEvents {
  std::vector<rvp::core::Event> events;
  std::vector<std::string> unmapped_params;            // "NAME=value at t s"
  std::vector<std::pair<std::string, float>> boot_params;
  std::vector<std::string> boot_unmapped;              // names in the boot dump our table lacks
  size_t boot_set = 0;                                 // boot values set at the first tick
  std::vector<std::string> calibration;                // "NAME=value at t s", not replayed
  std::vector<std::string> warnings;
};

ArdupilotEvents import_ardupilot_events(const ArdupilotStreams& s, rvp::core::Vehicle vehicle,
                                        const LocalFrame& origin);

}  // namespace rvp::importers
