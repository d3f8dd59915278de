// A field-simulator flight written as a PX4 ULog, the importer's end-to-end fixture: the flight's
// sensor frames, estimates, motor commands and events become the topics a PX4 vehicle logs
// (sensor_combined every tick, sensor_gps / vehicle_air_data / vehicle_magnetometer /
// distance_sensor when fresh, vehicle_local_position at 50 Hz, vehicle_attitude at 100 Hz,
// actuator_motors every tick, vehicle_status / navigator_mission_item / mission_result at the
// autopilot's events) with PX4's timestamps `boot_us` later. Header only; test support.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/control/event.hpp"
#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/fieldsim/flight_tap.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"
#include "tests/host_tools/importers/logged_calibration.hpp"
#include "tests/host_tools/importers/ulog_writer.hpp"

namespace rvp::test {

struct RecordedTick {
  core::SensorFrame frame;
  core::VehicleState estimate;
  core::ActuatorCommand cmd;
};

// Keeps everything the vehicle saw (a FlightTap, like the on-board logger).
class RecordingTap final : public fieldsim::FlightTap {
 public:
  void on_tick(const fieldsim::TickRecord& r) override { ticks.push_back({*r.frame, *r.estimate, *r.cmd}); }
  void on_event(const core::Event& e) noexcept override { events.push_back(e); }
  std::vector<RecordedTick> ticks;
  std::vector<core::Event> events;
};

inline RecordingTap fly_recorded(const std::string& scenario_path) {
  const proto::Scenario sc = fieldsim::load_scenario_file(scenario_path);
  RecordingTap tap;
  fieldsim::FlyOptions opt;
  opt.tap = &tap;
  (void)fieldsim::fly(sc, opt);
  return tap;
}

// PX4 SITL's home (Zurich), the geodetic origin the fixture's NED is converted from.
inline constexpr double kOriginLatDeg = 47.397742;
inline constexpr double kOriginLonDeg = 8.545594;
inline constexpr double kOriginAltM = 488.0;
// The barometer's offset from the true altitude (the day's pressure), which the importer removes.
inline constexpr double kBaroOffsetM = 3.7;

inline void ned_to_geodetic(const float ned[3], double* lat_deg, double* lon_deg, double* alt_m) {
  constexpr double kR = 6378137.0, kDeg = 3.14159265358979323846 / 180.0;
  *lat_deg = kOriginLatDeg + static_cast<double>(ned[0]) / kR / kDeg;
  *lon_deg = kOriginLonDeg + static_cast<double>(ned[1]) / (kR * std::cos(kOriginLatDeg * kDeg)) / kDeg;
  *alt_m = kOriginAltM - static_cast<double>(ned[2]);
}

// Our copter mode -> PX4 nav_state (the inverse of px4_mode_map's quad column).
inline uint8_t px4_nav_state_of(uint8_t copter_mode) {
  switch (copter_mode) {
    case 3: return 3;    // AUTO -> AUTO_MISSION
    case 5: return 4;    // LOITER -> AUTO_LOITER
    case 6: return 5;    // RTL -> AUTO_RTL
    case 9: return 18;   // LAND -> AUTO_LAND
    case 4: return 14;   // GUIDED -> OFFBOARD
    case 2: return 1;    // ALT_HOLD -> ALTCTL
    default: return 15;  // STABILIZE -> STAB
  }
}

class FlightUlogWriter {
 public:
  enum : uint16_t { kImu = 0, kGps, kBaro, kMag, kRange, kLpos, kAtt, kMotors, kStatus, kItem, kResult };
  static constexpr uint64_t kBootUs = 5000000;  // PX4 starts logging a few seconds after boot

  UlogWriter w{kBootUs - 1000};
  // The flight's calibration so far: sensor_combined and vehicle_magnetometer carry the readings
  // corrected by it, as PX4 logs them (the calibration itself has no PX4 parameter in our map).
  LoggedCalibration calibration;

  FlightUlogWriter() {
    w.flag_bits();
    w.info("char[7] sys_name", "PX4 rv");
    w.format("sensor_combined:uint64_t timestamp;float[3] gyro_rad;uint32_t gyro_integral_dt;"
             "int32_t accelerometer_timestamp_relative;float[3] accelerometer_m_s2;uint32_t accelerometer_integral_dt;"
             "uint8_t accelerometer_clipping;uint8_t[3] _padding0;");
    w.format("sensor_gps:uint64_t timestamp;double latitude_deg;double longitude_deg;double altitude_msl_m;float eph;"
             "float vel_n_m_s;float vel_e_m_s;float vel_d_m_s;uint8_t fix_type;uint8_t satellites_used;uint8_t[6] _padding0;");
    w.format("vehicle_air_data:uint64_t timestamp;float baro_alt_meter;float baro_pressure_pa;");
    w.format("vehicle_magnetometer:uint64_t timestamp;float[3] magnetometer_ga;");
    w.format("distance_sensor:uint64_t timestamp;float min_distance;float max_distance;float current_distance;"
             "int8_t signal_quality;uint8_t orientation;uint8_t[2] _padding0;");
    w.format("vehicle_local_position:uint64_t timestamp;float x;float y;float z;float vx;float vy;float vz;"
             "double ref_lat;double ref_lon;float ref_alt;bool xy_global;uint8_t[3] _padding0;");
    w.format("vehicle_attitude:uint64_t timestamp;float[4] q;");
    w.format("actuator_motors:uint64_t timestamp;uint64_t timestamp_sample;float[12] control;uint16_t reversible_flags;"
             "uint8_t[6] _padding0;");
    w.format("vehicle_status:uint64_t timestamp;uint8_t nav_state;uint8_t arming_state;uint8_t[6] _padding0;");
    w.format("navigator_mission_item:uint64_t timestamp;uint32_t instance_count;uint16_t sequence_current;"
             "uint16_t nav_cmd;float latitude;float longitude;float time_inside;float acceptance_radius;"
             "float loiter_radius;float yaw;float altitude;uint8_t frame;uint8_t origin;bool loiter_exit_xtrack;"
             "bool force_heading;bool altitude_is_relative;bool autocontinue;bool vtol_back_transition;uint8_t[1] _padding0;");
    w.format("mission_result:uint64_t timestamp;int32_t seq_reached;uint16_t seq_current;uint16_t seq_total;bool valid;"
             "uint8_t[3] _padding0;");
    w.param_float("MPC_XY_CRUISE", 5.0f);      // = our WPNAV_SPEED default: nothing to set
    w.param_float("MPC_XY_VEL_P_ACC", 1.8f);   // PX4's default, not ours (2.0)
    w.param_int("SYS_AUTOSTART", 4001);        // no counterpart
    const char* names[] = {"sensor_combined", "sensor_gps", "vehicle_air_data", "vehicle_magnetometer",
                           "distance_sensor", "vehicle_local_position", "vehicle_attitude", "actuator_motors",
                           "vehicle_status", "navigator_mission_item", "mission_result"};
    for (uint16_t i = 0; i <= kResult; ++i) w.add_logged(0, i, names[i]);
  }

  void tick(uint64_t k, const RecordedTick& t) {
    const uint64_t ts = kBootUs + t.frame.t_us;
    if (k % 400 == 0) w.sync();  // PX4's logger writes one about every second: a reader resyncs there
    UlogPayload imu;
    imu.u64(ts);
    for (float g : t.frame.imu.gyro_body_radps) imu.f32(g);
    imu.put<uint32_t>(2500).put<int32_t>(0);
    for (int i = 0; i < 3; ++i) imu.f32(calibration.corrected_accel_mps2(t.frame.imu, i));  // PX4 logs it calibrated
    imu.put<uint32_t>(2500).u8(0);  // trailing padding left out, as PX4 does
    w.data(kImu, imu);
    if (t.frame.gps.fresh) gps(ts, t.frame.gps);
    if (t.frame.baro.fresh) {
      w.data(kBaro, UlogPayload().u64(ts).f32(static_cast<float>(static_cast<double>(t.frame.baro.alt_m) + kOriginAltM + kBaroOffsetM)).f32(95000.0f));
    }
    if (t.frame.mag.fresh) {
      UlogPayload m;
      m.u64(ts);
      for (int i = 0; i < 3; ++i) m.f32(calibration.corrected_field_ga(t.frame.mag, i));
      w.data(kMag, m);
    }
    if (t.frame.range.fresh) {
      w.data(kRange, UlogPayload().u64(ts).f32(0.1f).f32(40.0f).f32(t.frame.range.dist_m)
                         .put<int8_t>(t.frame.range.healthy ? int8_t{100} : int8_t{0}).u8(25).zeros(2));
    }
    if (k % 8 == 0) local_position(ts, t.estimate);
    if (k % 4 == 0) attitude(ts, t.estimate);
    UlogPayload m;
    m.u64(ts).u64(ts);
    for (int i = 0; i < 12; ++i) m.f32(i < 4 ? t.cmd.motor[i] : std::nanf(""));
    m.u16(0).zeros(6);
    w.data(kMotors, m);
  }

  void status(uint64_t ts, uint8_t copter_mode, bool armed) {
    w.data(kStatus, UlogPayload().u64(ts).u8(px4_nav_state_of(copter_mode)).u8(armed ? 2 : 1).zeros(6));
  }

  void current_item(uint64_t ts, const core::MissionItemEvent& m, uint16_t total) {
    const float ned[3] = {m.x_m, m.y_m, 0.0f};
    double lat = 0, lon = 0, alt = 0;
    ned_to_geodetic(ned, &lat, &lon, &alt);
    UlogPayload p;
    p.u64(ts).put<uint32_t>(1).u16(m.seq).u16(m.cmd).f32(static_cast<float>(lat)).f32(static_cast<float>(lon));
    p.f32(m.param).f32(2.0f).f32(0.0f).f32(0.0f).f32(m.z_m).u8(6).u8(0).u8(0).u8(0).u8(1).u8(1).u8(0).zeros(1);
    w.data(kItem, p);
    w.data(kResult, UlogPayload().u64(ts).put<int32_t>(m.seq > 0 ? m.seq - 1 : -1).u16(m.seq).u16(total).u8(1).zeros(3));
  }

 private:
  void gps(uint64_t ts, const core::GpsSample& g) {
    double lat = 0, lon = 0, alt = 0;
    ned_to_geodetic(g.pos_ned_m, &lat, &lon, &alt);
    UlogPayload p;
    p.u64(ts).put<double>(lat).put<double>(lon).put<double>(alt).f32(g.hacc_m);
    p.f32(g.vel_ned_mps[0]).f32(g.vel_ned_mps[1]).f32(g.vel_ned_mps[2]).u8(g.has_fix ? 3 : 0).u8(g.num_sats).zeros(6);
    w.data(kGps, p);
  }

  void local_position(uint64_t ts, const core::VehicleState& e) {
    UlogPayload p;
    p.u64(ts);
    for (float v : e.pos_ned_m) p.f32(v);
    for (float v : e.vel_ned_mps) p.f32(v);
    p.put<double>(kOriginLatDeg).put<double>(kOriginLonDeg).f32(static_cast<float>(kOriginAltM)).u8(1).zeros(3);
    w.data(kLpos, p);
  }

  void attitude(uint64_t ts, const core::VehicleState& e) {
    const double cr = std::cos(e.euler_rad[0] / 2), sr = std::sin(e.euler_rad[0] / 2);
    const double cp = std::cos(e.euler_rad[1] / 2), sp = std::sin(e.euler_rad[1] / 2);
    const double cy = std::cos(e.euler_rad[2] / 2), sy = std::sin(e.euler_rad[2] / 2);
    UlogPayload p;
    p.u64(ts);
    p.f32(static_cast<float>(cr * cp * cy + sr * sp * sy)).f32(static_cast<float>(sr * cp * cy - cr * sp * sy));
    p.f32(static_cast<float>(cr * sp * cy + sr * cp * sy)).f32(static_cast<float>(cr * cp * sy - sr * sp * cy));
    w.data(kAtt, p);
  }
};

// The whole flight as a ULog: the ticks, and the autopilot's mode, arming and current-item events
// as vehicle_status / navigator_mission_item / mission_result samples at their time.
inline std::vector<uint8_t> flight_to_ulog(const RecordingTap& flight, FlightUlogWriter* out = nullptr) {
  FlightUlogWriter fw;
  uint8_t mode = 0;
  bool armed = false;
  uint16_t total = 0;
  size_t next = 0;
  for (const core::Event& e : flight.events) total = e.kind == core::EventKind::kMissionItem ? e.mission.count : total;
  for (size_t k = 0; k < flight.ticks.size(); ++k) {
    const RecordedTick& t = flight.ticks[k];
    bool status_due = k == 0;
    while (next < flight.events.size() && flight.events[next].t_us <= t.frame.t_us) {
      const core::Event& e = flight.events[next++];
      if (e.kind == core::EventKind::kParamSet) fw.calibration.note(e.param_set.name, e.param_set.new_value);
      if (e.kind == core::EventKind::kModeChange) mode = e.mode_change.new_mode;
      if (e.kind == core::EventKind::kArm) armed = e.arm.armed;
      status_due = status_due || e.kind == core::EventKind::kModeChange || e.kind == core::EventKind::kArm;
      if (e.kind == core::EventKind::kMissionCurrent && e.mission.seq < total) {
        fw.current_item(FlightUlogWriter::kBootUs + e.t_us, e.mission, total);
      }
    }
    if (status_due) fw.status(FlightUlogWriter::kBootUs + t.frame.t_us, mode, armed);
    fw.tick(k, t);
  }
  if (out != nullptr) *out = fw;
  return fw.w.bytes;
}

}  // namespace rvp::test
