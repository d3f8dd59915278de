// Px4ModeMap: PX4's vehicle_status.nav_state -> our mode numbers (ArduCopter / ArduRover
// numbering, core/control/copter_mode.hpp), and arming_state -> armed. A nav_state with no mode
// of ours (ACRO, ORBIT, FOLLOW_TARGET, TERMINATION, ...) maps to nothing; the importer warns.
//
//   nav_state                    quad                    rover
//   0 MANUAL                     STABILIZE 0 (1)         MANUAL 0
//   1 ALTCTL                     ALT_HOLD 2              -
//   2 POSCTL                     LOITER 5 (2)            -
//   3 AUTO_MISSION               AUTO 3                  AUTO 10
//   4 AUTO_LOITER (Hold)         LOITER 5                HOLD 4
//   5 AUTO_RTL                   RTL 6                   RTL 11
//   12 DESCEND                   LAND 9 (3)              -
//   14 OFFBOARD                  GUIDED 4                GUIDED 15
//   15 STAB                      STABILIZE 0             -
//   17 AUTO_TAKEOFF              GUIDED 4 (4)            -
//   18 AUTO_LAND, 20 PRECLAND    LAND 9                  -
// (1) PX4's multicopter "Manual" is attitude-stabilised, ArduCopter's STABILIZE.
// (2) GPS position hold on sticks; ArduCopter's LOITER is the nearest of our modes.
// (3) a landing without position control (no GPS): ArduCopter lands in LAND then too.
// (4) ArduCopter takes off by command in GUIDED (or as a mission item in AUTO).
// arming_state: 2 = ARMED in every PX4 version (1 = STANDBY / DISARMED, 0 = INIT, ...).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "host_tools/importers/imported_flight.hpp"

namespace rvp::importers {

std::optional<uint8_t> map_px4_nav_state(int nav_state, ImportedVehicle vehicle);
// "AUTO_MISSION" etc., "nav_state N" if unknown.
std::string px4_nav_state_name(int nav_state);
inline bool px4_armed(int arming_state) { return arming_state == 2; }

}  // namespace rvp::importers
