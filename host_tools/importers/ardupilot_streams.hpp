// ArdupilotStreams: the DataFlash messages the ArduPilot importer maps, collected per stream in
// file order with their TimeUS (first pass of the import; ardupilot_import.hpp builds the ticks
// and events from them). Only instance 0 of a multi-instance sensor and core 0 of the EKF are
// kept (the ones ArduPilot's own vehicle code flies on by default); the rest are counted.
//
// offset: of the message in the file (orders events of equal time as they were written).
// Units are converted here, once: degrees stay degrees (converted where used), lat/lng in
// degrees, MAG milligauss -> gauss, TimeMS (very old logs) -> microseconds; in those logs a
// GPS/GPS2 TimeMS is the GPS time of week and its boot time is T (ms), which is used instead.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "host_tools/importers/dataflash_reader.hpp"

namespace rvp::importers {

struct ApImu { uint64_t t_us; float gyro_radps[3]; float accel_mps2[3]; };
struct ApGps { uint64_t t_us; int status; int num_sats; double lat_deg, lng_deg, alt_m; float speed_mps, course_deg, vz_down_mps, hdop; };
struct ApScalar { uint64_t t_us; float value; bool healthy; };
struct ApVec3 { uint64_t t_us; float v[3]; };
struct ApKf { uint64_t t_us; float pos_ned_m[3]; float vel_ned_mps[3]; };
struct ApPos { uint64_t t_us; double lat_deg, lng_deg, alt_m; };
struct ApPwm { uint64_t t_us; float pwm[4]; };
struct ApParm { uint64_t t_us; uint64_t offset; std::string name; float value; };
struct ApMode { uint64_t t_us; uint64_t offset; int mode; int reason; };
struct ApArm { uint64_t t_us; uint64_t offset; bool armed; };
struct ApCmd { uint64_t t_us; uint64_t offset; bool executed; int total, num, id; float param1; double lat_deg, lng_deg; float alt_m; int frame; };
struct ApOrigin { bool known = false; double lat_deg = 0, lng_deg = 0, alt_m = 0; };

struct ArdupilotStreams {
  std::vector<ApImu> imu;
  std::vector<ApGps> gps;
  std::vector<ApScalar> baro_alt_m, range_m;
  std::vector<ApVec3> mag_ga, att_deg, gpa_hacc;  // gpa_hacc: v[0] = HAcc m
  std::vector<ApKf> kf;       // XKF1 core 0, else NKF1
  std::string kf_source;      // "XKF1", "NKF1" or ""
  std::vector<ApPos> pos;     // POS: the fallback estimate
  std::vector<ApPwm> rcou;    // C1..C4 (RCOU C1..C4; 0 where the log has fewer)
  std::vector<ApParm> parm;
  std::vector<ApMode> mode;
  std::vector<ApArm> arm;
  std::vector<ApCmd> cmd;
  ApOrigin ekf_origin;        // ORGN Type 0
  ApOrigin home;              // ORGN Type 1
  std::string firmware;       // the first MSG/VER text naming ArduCopter/ArduRover/ArduPlane/...
  std::map<std::string, uint64_t> mapped;    // messages used, per type name
  std::map<std::string, uint64_t> unmapped;  // decoded but not used (other types, other instances)
  uint64_t messages_without_time = 0;        // timed by the message before them
};

// Reads `bytes` (file name `name` for errors) and collects the streams. Throws DataflashError.
ArdupilotStreams collect_ardupilot_streams(const std::vector<uint8_t>& bytes, const std::string& name,
                                           dataflash::ReadStats* stats);

}  // namespace rvp::importers
