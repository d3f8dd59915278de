// Test support: a flight of our own field simulator written as the DataFlash log an ArduPilot
// vehicle would have written of it (dataflash_writer.hpp), with ArduPilot's message layouts
// (IMU, GPS, GPA, BARO, MAG, RFND, XKF1, ATT, RCOU, PARM, MODE, EV, ARM, CMD, MISE, MSG, ORGN).
//   - the boot dump: every parameter of our table at its default plus a few ArduPilot ones ours
//     lacks, then the flight's parameter sets as later PARMs;
//   - IMU and RCOU every tick, XKF1 and ATT every 4th tick (100 Hz: the importer interpolates),
//     GPS/GPA/BARO/MAG/RFND on the ticks they were fresh;
//   - positions as lat/lng about kOriginLat/Lng (flat-earth, the inverse of the importer's);
//   - arming both as EV and ARM (the importer must make one event of each change).
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/control/event.hpp"
#include "core/control/param_table.hpp"
#include "host_tools/fieldsim/flight_tap.hpp"
#include "host_tools/importers/imported_flight.hpp"
#include "tests/host_tools/importers/dataflash_writer.hpp"
#include "tests/host_tools/importers/logged_calibration.hpp"

namespace rvp::test {

// Records what the vehicle saw (the on-board logger's inputs), events with the tick they preceded.
class FlightRecording final : public rvp::fieldsim::FlightTap {
 public:
  struct TimedEvent {
    size_t before_tick;
    rvp::core::Event e;
  };
  void on_event(const rvp::core::Event& e) noexcept override { events.push_back({ticks.size(), e}); }
  void on_tick(const rvp::fieldsim::TickRecord& r) override { ticks.push_back({*r.frame, *r.estimate, *r.cmd}); }
  std::vector<TimedEvent> events;
  std::vector<rvp::importers::ImportedTick> ticks;
};

inline constexpr double kOriginLatDeg = 47.397742;
inline constexpr double kOriginLngDeg = 8.545594;
inline constexpr double kOriginAltM = 488.0;

namespace df_ids {
enum : uint8_t { kImu = 30, kGps, kGpa, kBaro, kMag, kRfnd, kXkf1, kAtt, kRcou, kParm, kMode, kEv, kArm, kCmd, kMise, kMsg, kOrgn };
}

inline void define_ardupilot_formats(DataflashWriter& w) {
  using namespace df_ids;
  w.define(kParm, "PARM", "QNff", "TimeUS,Name,Value,Default");
  w.define(kMsg, "MSG", "QZ", "TimeUS,Message");
  w.define(kImu, "IMU", "QBffffffIIfBBHH", "TimeUS,I,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,EG,EA,T,GH,AH,GHz,AHz");
  w.define(kGps, "GPS", "QBBIHBcLLeffffB", "TimeUS,I,Status,GMS,GWk,NSats,HDop,Lat,Lng,Alt,Spd,GCrs,VZ,Yaw,U");
  w.define(kGpa, "GPA", "QBCCCCfBIHH", "TimeUS,I,VDop,HAcc,VAcc,SAcc,YAcc,VV,SMS,Delta,Und");
  w.define(kBaro, "BARO", "QBfffcfIffB", "TimeUS,I,Alt,AltAMSL,Press,Temp,CRt,SMS,Offset,GndTemp,Health");
  w.define(kMag, "MAG", "QBhhhhhhhhhBI", "TimeUS,I,MagX,MagY,MagZ,OfsX,OfsY,OfsZ,MOX,MOY,MOZ,Health,S");
  w.define(kRfnd, "RFND", "QBfBB", "TimeUS,Instance,Dist,Stat,Orient");
  w.define(kXkf1, "XKF1", "QBccCfffffffccce", "TimeUS,C,Roll,Pitch,Yaw,VN,VE,VD,dPD,PN,PE,PD,GX,GY,GZ,OH");
  w.define(kAtt, "ATT", "QccccCCCCB", "TimeUS,DesRoll,Roll,DesPitch,Pitch,DesYaw,Yaw,ErrRP,ErrYaw,AEKF");
  w.define(kRcou, "RCOU", "QHHHHHHHHHHHHHH", "TimeUS,C1,C2,C3,C4,C5,C6,C7,C8,C9,C10,C11,C12,C13,C14");
  w.define(kMode, "MODE", "QMBB", "TimeUS,Mode,ModeNum,Rsn");
  w.define(kEv, "EV", "QB", "TimeUS,Id");
  w.define(kArm, "ARM", "QBIBB", "TimeUS,ArmState,ArmChecks,Forced,Method");
  w.define(kCmd, "CMD", "QHHHffffLLfB", "TimeUS,CTot,CNum,CId,Prm1,Prm2,Prm3,Prm4,Lat,Lng,Alt,Frame");
  w.define(kMise, "MISE", "QHHHffffLLfB", "TimeUS,CTot,CNum,CId,Prm1,Prm2,Prm3,Prm4,Lat,Lng,Alt,Frame");
  w.define(kOrgn, "ORGN", "QBLLe", "TimeUS,Type,Lat,Lng,Alt");
}

// NED metres from the origin -> latitude/longitude degrees (flat-earth on WGS-84's a).
inline void ned_to_latlng(double n_m, double e_m, double* lat_deg, double* lng_deg) {
  constexpr double kR = 6378137.0;
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  *lat_deg = kOriginLatDeg + n_m / kR * kDeg;
  *lng_deg = kOriginLngDeg + e_m / (kR * std::cos(kOriginLatDeg / kDeg)) * kDeg;
}

class FlightToDataflash {
 public:
  FlightToDataflash(const FlightRecording& rec, rvp::core::Vehicle vehicle) : rec_(rec), vehicle_(vehicle) {}

  std::vector<uint8_t> write() {
    define_ardupilot_formats(w_);
    boot();
    size_t next_event = 0;
    for (size_t k = 0; k < rec_.ticks.size(); ++k) {
      while (next_event < rec_.events.size() && rec_.events[next_event].before_tick <= k) event(rec_.events[next_event++].e);
      tick(k, rec_.ticks[k]);
    }
    while (next_event < rec_.events.size()) event(rec_.events[next_event++].e);
    return w_.bytes();
  }

  bool rover() const { return vehicle_ == rvp::core::Vehicle::kRover; }

 private:
  void boot() {
    using namespace df_ids;
    w_.write(kMsg, {uint64_t{0}, rover() ? "ArduRover V4.5.7 (fixture)" : "ArduCopter V4.5.7 (fixture)"});
    const rvp::core::ParamTable table(vehicle_);
    for (size_t i = 0; i < rvp::core::kParamCount; ++i) {
      const auto id = static_cast<rvp::core::ParamId>(i);
      if (table.applies(id)) w_.write(kParm, {uint64_t{0}, rvp::core::ParamTable::info(id).name, double(table.get(id)), 0.0});
    }
    for (const char* n : {"LOG_BITMASK", "SERIAL0_BAUD"}) w_.write(kParm, {uint64_t{0}, n, 1.0, 0.0});
    if (rover()) {
      for (const char* ch : {"SERVO1_", "SERVO3_"}) {
        w_.write(kParm, {uint64_t{0}, std::string(ch) + "MIN", 1100.0, 0.0});
        w_.write(kParm, {uint64_t{0}, std::string(ch) + "TRIM", 1500.0, 0.0});
        w_.write(kParm, {uint64_t{0}, std::string(ch) + "MAX", 1900.0, 0.0});
      }
    } else {
      w_.write(kParm, {uint64_t{0}, "MOT_PWM_MIN", 1000.0, 0.0});
      w_.write(kParm, {uint64_t{0}, "MOT_PWM_MAX", 2000.0, 0.0});
    }
    for (int type = 0; type < 2; ++type) w_.write(kOrgn, {uint64_t{0}, type, kOriginLatDeg, kOriginLngDeg, kOriginAltM});
  }

  static int ap_mode_reason(rvp::core::EventReason r) {
    if (r == rvp::core::EventReason::kGpsGlitch) return 7;
    if (r == rvp::core::EventReason::kMissionComplete) return 8;
    if (r == rvp::core::EventReason::kCrashCheck) return 19;
    return 2;  // GCS_COMMAND
  }

  void mission(uint8_t type, uint64_t t, const rvp::core::MissionItemEvent& m) {
    double lat = 0, lng = 0;
    ned_to_latlng(m.x_m, m.y_m, &lat, &lng);
    w_.write(type, {t, int(m.count) + 1, int(m.seq) + 1, int(m.cmd), double(m.param), 0.0, 0.0, 0.0, lat, lng,
                    double(m.z_m), 3});
  }

  void event(const rvp::core::Event& e) {
    using namespace df_ids;
    using K = rvp::core::EventKind;
    const uint64_t t = e.t_us;
    if (e.kind == K::kParamSet) {
      w_.write(kParm, {t, e.param_set.name, double(e.param_set.new_value), 0.0});
      calibration_.note(e.param_set.name, e.param_set.new_value);
    }
    if (e.kind == K::kModeChange) {
      w_.write(kMode, {t, int(e.mode_change.new_mode), int(e.mode_change.new_mode), ap_mode_reason(e.mode_change.reason)});
    }
    if (e.kind == K::kArm) {
      w_.write(kEv, {t, e.arm.armed ? 10 : 11});
      w_.write(kArm, {t, e.arm.armed ? 1 : 0, 0, 0, 0});
    }
    if (e.kind == K::kMissionItem) {
      if (e.mission.seq == 0) w_.write(kCmd, {t, int(e.mission.count) + 1, 0, 16, 0.0, 0.0, 0.0, 0.0, kOriginLatDeg, kOriginLngDeg, kOriginAltM, 0});
      mission(kCmd, t, e.mission);
    }
    if (e.kind == K::kMissionCurrent && e.mission.seq != 0xFFFF) mission(kMise, t, e.mission);
  }

  static double deg(float rad) { return static_cast<double>(rad) * 180.0 / 3.14159265358979323846; }

  void sensors(uint64_t t, const rvp::core::SensorFrame& f) {
    using namespace df_ids;
    if (f.gps.fresh) {
      double lat = 0, lng = 0;
      ned_to_latlng(f.gps.pos_ned_m[0], f.gps.pos_ned_m[1], &lat, &lng);
      const double vn = f.gps.vel_ned_mps[0], ve = f.gps.vel_ned_mps[1];
      const double crs = std::fmod(deg(static_cast<float>(std::atan2(ve, vn))) + 360.0, 360.0);
      w_.write(kGps, {t, 0, f.gps.has_fix ? 3 : 1, 0, 0, int(f.gps.num_sats), double(f.gps.hacc_m), lat, lng,
                      kOriginAltM - double(f.gps.pos_ned_m[2]), std::hypot(vn, ve), crs, double(f.gps.vel_ned_mps[2]), 0.0, 1});
      w_.write(kGpa, {t, 0, 1.0, double(f.gps.hacc_m), 1.0, 0.3, 0.0, 1, 0, 200, 0});
    }
    if (f.baro.fresh) w_.write(kBaro, {t, 0, double(f.baro.alt_m), 0.0, 101325.0, 20.0, 0.0, 0, 0.0, 20.0, 1});
    if (f.mag.fresh) {
      // MagX..: the field as ArduPilot logs it, its offsets (OfsX..) already applied.
      const auto mg = [&](int k) { return double(calibration_.corrected_field_ga(f.mag, k)) * 1000.0; };
      const auto ofs = [&](int k) { return double(calibration_.mag_ofs_mgauss[k]); };
      w_.write(kMag, {t, 0, mg(0), mg(1), mg(2), ofs(0), ofs(1), ofs(2), 0, 0, 0, 1, 0});
    }
    if (f.range.fresh) w_.write(kRfnd, {t, 0, double(f.range.dist_m), f.range.healthy ? 4 : 1, 25});
  }

  void tick(size_t k, const rvp::importers::ImportedTick& tk) {
    using namespace df_ids;
    const uint64_t t = tk.frame.t_us;
    const auto& imu = tk.frame.imu;
    // AccX..: ArduPilot logs the accelerometer with INS_ACCOFFS already subtracted.
    const auto acc = [&](int k) { return double(calibration_.corrected_accel_mps2(imu, k)); };
    w_.write(kImu, {t, 0, double(imu.gyro_body_radps[0]), double(imu.gyro_body_radps[1]), double(imu.gyro_body_radps[2]),
                    acc(0), acc(1), acc(2), 0, 0, 25.0, 1, 1, 400, 400});
    sensors(t, tk.frame);
    if (k % 4 == 0) {
      const auto& s = tk.estimate;
      const double yaw = std::fmod(deg(s.euler_rad[2]) + 360.0, 360.0);
      w_.write(kXkf1, {t, 0, deg(s.euler_rad[0]), deg(s.euler_rad[1]), yaw, double(s.vel_ned_mps[0]), double(s.vel_ned_mps[1]),
                       double(s.vel_ned_mps[2]), 0.0, double(s.pos_ned_m[0]), double(s.pos_ned_m[1]), double(s.pos_ned_m[2]),
                       0.0, 0.0, 0.0, 0.0});
      w_.write(kAtt, {t, 0.0, deg(s.euler_rad[0]), 0.0, deg(s.euler_rad[1]), 0.0, yaw, 0.0, 0.0, 0});
    }
    std::vector<DfValue> rc = {t};
    for (int c = 0; c < 14; ++c) rc.emplace_back(pwm(tk.command, c));
    w_.write(kRcou, rc);
  }

  double pwm(const rvp::core::ActuatorCommand& cmd, int channel) const {
    if (!rover()) return channel < 4 ? 1000.0 + 1000.0 * double(cmd.motor[channel]) : 0.0;
    if (channel == 0) return 1500.0 + 400.0 * double(cmd.motor[1]);  // steering
    if (channel == 2) return 1500.0 + 400.0 * double(cmd.motor[0]);  // throttle
    return 0.0;
  }

  const FlightRecording& rec_;
  rvp::core::Vehicle vehicle_;
  DataflashWriter w_;
  LoggedCalibration calibration_;
};

}  // namespace rvp::test
