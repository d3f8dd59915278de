// import_px4: a PX4 ULog (ulog_reader.hpp) -> ImportedFlight (imported_flight.hpp), on the tick
// grid of our control loop (400 Hz quad, 50 Hz rover) spanning the log's sensor_combined. Time
// base: the topics' own timestamps (µs since PX4's boot), unchanged.
//
// Mapped (multi-instance topics: instance 0 only):
//   sensor_combined gyro_rad[3], accelerometer_m_s2[3]      -> frame.imu every tick (zero-order hold)
//   vehicle_gps_position, else sensor_gps (lat/lon/alt or latitude_deg/longitude_deg/
//     altitude_msl_m, vel_n/e/d_m_s, satellites_used, fix_type >= 3, eph) -> frame.gps (NED)
//   vehicle_air_data baro_alt_meter                          -> frame.baro (zeroed on the estimate)
//   vehicle_magnetometer magnetometer_ga[3]                  -> frame.mag
//   distance_sensor current_distance (downward, orientation 25) -> frame.range
//   vehicle_local_position x,y,z,vx,vy,vz (linear interpolation) and vehicle_attitude q[4]
//     (normalised lerp, ZYX Euler) -> estimate; rates: vehicle_angular_velocity xyz[3], else the gyro
//   actuator_motors control[0..3] (0..1), else actuator_outputs output[0..3] (PWM, normalised with
//     PWM_MAIN_MINn/MAXn, PWM_MAIN_MIN/MAX, else 1000/2000) -> command; rover: throttle
//     actuator_motors control[0], steering actuator_servos control[0] (PWM: outputs 3 and 1)
//   parameters, vehicle_status, navigator_mission_item / mission_result -> events (px4_events.hpp);
//     home_position alt (AMSL) puts relative mission altitudes above the origin
// The local NED origin: vehicle_local_position's reference (ref_lat/ref_lon/ref_alt, when
// xy_global) so GPS and estimate share one frame, else the first 3-D GPS fix.
// Every topic not in this list is named in warnings with its message count.
// Samples off their topic's timeline (timeline.hpp: a damaged timestamp) are dropped from the
// sensor, estimate and output topics, and events more than a minute outside sensor_combined;
// each counted in the warnings.
// Host only. Throws UlogError if the log has no sensor_combined or its samples cover more than
// max_duration_s or span more than max_span_s.
#pragma once
#include <set>
#include <string>

#include "host_tools/importers/imported_flight.hpp"
#include "host_tools/importers/logged_vehicle.hpp"
#include "host_tools/importers/tick_grid.hpp"
#include "host_tools/importers/ulog_reader.hpp"

namespace rvp::importers {

struct Px4ImportOptions {
  ImportedVehicle vehicle = ImportedVehicle::kQuad;
  // Longest time the sensor_combined samples may cover (tick_grid.hpp covered_us: gaps cost no
  // ticks); a longer log is an error, usually damaged timestamps (6 h of a quad is ~1.7 GB of ticks).
  double max_duration_s = kMaxImportedFlightS;
  // Longest sensor_combined span, gaps included, left after the damaged timestamps
  // (timeline.hpp): the span a replay of the import covers (at most 6 h); longer is an error.
  double max_span_s = kMaxImportedFlightS;
};

// The topics import_px4 reads (UlogReadOptions::topics: others are only counted).
const std::set<std::string>& px4_imported_topics();

ImportedFlight import_px4(const UlogFile& log, const Px4ImportOptions& opt);

// What the log says its vehicle is: vehicle_status is_vtol / vehicle_type / system_type (what the
// vehicle ran as; the value most samples hold), else the MAV_TYPE parameter, else SYS_AUTOSTART's
// airframe group (multicopter 4000-12999, 14000-14999, 24000-24999; rover 50000-59999; not for a
// PX4 SITL log, whose simulated airframes are numbered otherwise); kUnknown if none says.
LoggedVehicle px4_logged_vehicle(const UlogFile& log);

}  // namespace rvp::importers
