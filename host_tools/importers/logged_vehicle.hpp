// What a log says of its own vehicle (ArduPilot: the firmware string of MSG/VER; PX4:
// vehicle_status, MAV_TYPE, SYS_AUTOSTART), so that an import as another vehicle than the one
// that flew is refused by the CLI instead of written: a quad's four motors read as a rover's
// throttle and steering (or the reverse) make a log whose replay and diagnosis mean nothing, and
// nothing downstream can tell. Header only: the importers' fuzz targets build them from a list of
// their sources. Host only.
#pragma once
#include <string>

#include "host_tools/importers/imported_flight.hpp"

namespace rvp::importers {

enum class LoggedKind {
  kUnknown,      // the log does not say (no firmware string, no vehicle type, a simulator airframe)
  kMulticopter,  // what our quad import is for
  kRover,        // what our rover import is for (ground rovers and boats: both drive as rovers)
  kOther,        // a plane, VTOL, helicopter, submarine, ...: neither
};

struct LoggedVehicle {
  LoggedKind kind = LoggedKind::kUnknown;
  std::string is;      // "a multicopter", "a rover", "a fixed-wing", ...
  std::string source;  // where the log says so: "firmware 'ArduCopter V4.5.7'", "SYS_AUTOSTART 4001 ..."
};

inline const char* imported_vehicle_text(ImportedVehicle v) { return v == ImportedVehicle::kRover ? "rover" : "quad"; }

// "" when importing as `as` agrees with the log or the log does not say; else what the log says
// against it, e.g. "the log says it is a multicopter (SYS_AUTOSTART 4001, ...), not a rover".
inline std::string logged_vehicle_conflict(const LoggedVehicle& v, ImportedVehicle as) {
  if (v.kind == LoggedKind::kUnknown) return "";
  const LoggedKind wanted = as == ImportedVehicle::kRover ? LoggedKind::kRover : LoggedKind::kMulticopter;
  if (v.kind == wanted) return "";
  return "the log says it is " + v.is + " (" + v.source + "), not a " + imported_vehicle_text(as);
}

}  // namespace rvp::importers
