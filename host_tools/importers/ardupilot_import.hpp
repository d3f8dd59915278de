// ArduPilot DataFlash log (.bin) -> ImportedFlight (imported_flight.hpp), so RVPlayer can analyse
// a flight of a real ArduCopter / ArduRover it did not log itself. Host only.
//
// What comes from where (instance 0 of each sensor, EKF core 0; time base TimeUS):
//   ticks       every 2500 us (quad, 400 Hz) / 20000 us (rover, 50 Hz) from the first to the
//               last IMU sample; each tick holds the latest IMU sample at or before it (a warning
//               says the IMU's logged rate when it is not the loop rate)
//   frame.imu   IMU GyrX/Y/Z, AccX/Y/Z
//   frame.gps   GPS Lat/Lng/Alt (NED from the origin), Spd/GCrs/VZ (NED velocity), NSats,
//               Status >= 3 = fix; hacc from GPA HAcc, else HDop (warned); fresh on arrival
//   frame.baro  BARO Alt; frame.mag MAG MagX/Y/Z (mGauss -> Gauss); frame.range RFND Dist,
//               Stat 4 = healthy (older RFND: Dist1, healthy if > 0); each fresh on the first
//               tick at or after its arrival
//   estimate    XKF1 (EKF3 core 0) or NKF1 (EKF2) PN/PE/PD, VN/VE/VD interpolated to the tick,
//               else POS + GPS velocity (warned); attitude ATT Roll/Pitch/Yaw (deg, interpolated);
//               body rates the tick's gyro. Rover: x, y, yaw, vx, vy and yaw rate only.
//   command     RCOU held to the tick. Quad: C1..C4 = motors 1..4 (ArduPilot's X order is ours),
//               (pwm - MOT_PWM_MIN) / (MOT_PWM_MAX - MOT_PWM_MIN) from the log's PARM; as in
//               ArduCopter, if those are not both > 0 with MAX > MIN, both ends are the throttle
//               channel's RCn_MIN/MAX (n = RCMAP_THROTTLE, 3), 1100/1900 with a warning if
//               missing. Rover: throttle C3 and steering C1 about SERVOn_TRIM,
//               scaled by SERVOn_MIN/MAX to -1..1 (1100/1500/1900 with a warning if unset).
//   events      ardupilot_events.hpp (PARM, MODE, EV/ARM, CMD/MISE)
//   origin      ORGN Type 0 (the EKF origin), else the first GPS 3D fix (warned)
//   vehicle     --rover, else the firmware string of MSG/VER ("ArduRover"/"APMrover2" = rover);
//               ArdupilotImport::logged_vehicle says what that string names (the CLI refuses an
//               import whose vehicle it contradicts)
// Every message type read but not used is counted in ArdupilotImport::streams.unmapped.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "host_tools/importers/ardupilot_events.hpp"
#include "host_tools/importers/ardupilot_streams.hpp"
#include "host_tools/importers/dataflash_reader.hpp"
#include "host_tools/importers/imported_flight.hpp"
#include "host_tools/importers/logged_vehicle.hpp"
#include "host_tools/importers/tick_grid.hpp"

namespace rvp::importers {

struct ArdupilotImportOptions {
  bool rover = false;  // import as a rover whatever the firmware string says
  // Longest IMU span imported (a tick is ~200 bytes: 6 h of a quad is ~1.7 GB); a longer one is an
  // error, usually a damaged TimeUS.
  double max_duration_s = kMaxImportedFlightS;
  // Longest IMU span, gaps included, left after the damaged timestamps (timeline.hpp): the span a
  // replay of the import covers (at most 6 h); a longer one is an error saying so.
  double max_span_s = kMaxImportedFlightS;
};

struct ArdupilotImport {
  ImportedFlight flight;
  dataflash::ReadStats read;
  ArdupilotStreams streams;  // the collected samples (counts per type in mapped/unmapped)
  std::vector<std::pair<std::string, float>> boot_params;  // the initial table (boot dump)
  std::vector<std::string> boot_unmapped;                  // its names our ParamTable lacks
  size_t boot_set = 0;  // its values that differ from our defaults: kParamSet at the first tick
  std::vector<std::string> calibration;  // sensor-calibration PARMs, already in the logged readings
  LoggedVehicle logged_vehicle;          // what the firmware string says the vehicle is
};

// Samples whose TimeUS is off their stream's timeline (timeline.hpp: a damaged time), then those
// going back within their stream, are dropped; so are events more than a minute outside the IMU
// samples (each counted in the warnings). Throws dataflash::DataflashError for a file that is not
// DataFlash, std::runtime_error ("FILE: ...") for one without what a flight needs (IMU samples),
// covering > max_duration_s or spanning > max_span_s.
ArdupilotImport import_ardupilot(const std::vector<uint8_t>& bytes, const std::string& name,
                                 const ArdupilotImportOptions& opt);
ArdupilotImport import_ardupilot_file(const std::string& path, const ArdupilotImportOptions& opt);

// import_report.txt: counts per message type, mapped / unmapped parameters, warnings.
std::string ardupilot_import_report(const ArdupilotImport& imp);

}  // namespace rvp::importers
