#include "core/logger/record_builder.hpp"

#include <cfloat>

#include "core/control/copter_mode.hpp"
#include "core/math/basic.hpp"

namespace rvp::core {
namespace {

bool finite3(const float* v) noexcept { return is_finite(v[0]) && is_finite(v[1]) && is_finite(v[2]); }

void copy3(float* dst, const float* src) noexcept {
  dst[0] = src[0];
  dst[1] = src[1];
  dst[2] = src[2];
}

// NaN -> 0, +-inf -> +-FLT_MAX; counts replacements.
float sanitize(float x, uint32_t* fixed) noexcept {
  if (is_finite(x)) {
    return x;
  }
  ++*fixed;
  if (math::is_nan(x)) {
    return 0.0f;
  }
  return math::sign_bit(x) ? -FLT_MAX : FLT_MAX;
}

// m * 1e4 rounded half away from zero, saturated to int32 (MISSION_ITEM_INT local x/y).
int32_t to_local_e4(float m) noexcept {
  const float v = m * 1.0e4f;
  if (v >= 2147483520.0f) {
    return INT32_MAX;
  }
  if (v <= -2147483520.0f) {
    return INT32_MIN;
  }
  return static_cast<int32_t>(v >= 0.0f ? v + 0.5f : v - 0.5f);
}

pb::EventSource source_of(EventReason r) noexcept {
  switch (r) {
    case EventReason::kCommand: return pb::EventSource::kGcs;
    case EventReason::kCrashCheck:
    case EventReason::kThrustLoss:
    case EventReason::kGpsGlitch: return pb::EventSource::kFailsafe;
    case EventReason::kLandComplete:
    case EventReason::kMissionComplete: return pb::EventSource::kMission;
  }
  return pb::EventSource::kUnknown;
}

const char* reason_text(EventReason r) noexcept {
  switch (r) {
    case EventReason::kCommand: return "command";
    case EventReason::kCrashCheck: return "crash check";
    case EventReason::kLandComplete: return "land complete";
    case EventReason::kMissionComplete: return "mission complete";
    case EventReason::kThrustLoss: return "thrust loss";
    case EventReason::kGpsGlitch: return "gps glitch";
  }
  return "unknown";
}

}  // namespace

bool is_finite(float x) noexcept { return math::is_finite(x); }

bool all_finite(const VehicleState& s) noexcept {
  return finite3(s.pos_ned_m) && finite3(s.vel_ned_mps) && finite3(s.euler_rad) && finite3(s.rates_body_radps);
}

bool all_finite(const ActuatorCommand& u) noexcept {
  return is_finite(u.motor[0]) && is_finite(u.motor[1]) && is_finite(u.motor[2]) && is_finite(u.motor[3]);
}

bool all_finite(const SensorFrame& f) noexcept {
  return finite3(f.imu.gyro_body_radps) && finite3(f.imu.accel_body_mps2) && finite3(f.gps.pos_ned_m) &&
         finite3(f.gps.vel_ned_mps) && is_finite(f.gps.hacc_m) && is_finite(f.baro.alt_m) &&
         finite3(f.mag.field_body_ga) && is_finite(f.range.dist_m);
}

pb::StateRecord make_state_record(uint64_t t_us, const VehicleState& s) noexcept {
  pb::StateRecord r{};
  r.t_us = t_us;
  copy3(r.pos_ned_m, s.pos_ned_m);
  copy3(r.vel_ned_mps, s.vel_ned_mps);
  copy3(r.euler_rad, s.euler_rad);
  copy3(r.rates_body_radps, s.rates_body_radps);
  return r;
}

pb::RawSensorsRecord make_raw_sensors_record(uint64_t t_us, const SensorFrame& f,
                                             const RawSensorsParts& parts) noexcept {
  pb::RawSensorsRecord r{};
  r.t_us = t_us;
  copy3(r.gyro_body_radps, f.imu.gyro_body_radps);
  copy3(r.accel_body_mps2, f.imu.accel_body_mps2);
  if (parts.gps) {
    r.has_gps = true;
    r.gps.fresh = true;
    r.gps.fix = f.gps.has_fix ? pb::GpsFixType::kFix3d : pb::GpsFixType::kNoFix;
    r.gps.num_sats = f.gps.num_sats;
    copy3(r.gps.pos_ned_m, f.gps.pos_ned_m);
    copy3(r.gps.vel_ned_mps, f.gps.vel_ned_mps);
    r.gps.hacc_m = f.gps.hacc_m;
  }
  if (parts.baro) {
    r.has_baro = true;
    r.baro.fresh = true;
    r.baro.alt_m = f.baro.alt_m;
  }
  if (parts.mag) {
    r.has_mag = true;
    r.mag.fresh = true;
    copy3(r.mag.field_body_ga, f.mag.field_body_ga);
  }
  if (parts.range) {
    r.has_range = true;
    r.range.fresh = true;
    r.range.healthy = f.range.healthy;
    r.range.dist_m = f.range.dist_m;
  }
  return r;
}

const char* mode_name(pb::VehicleType vehicle, uint8_t mode) noexcept {
  if (vehicle == pb::VehicleType::kRover) {
    switch (static_cast<RoverMode>(mode)) {
      case RoverMode::kManual: return "MANUAL";
      case RoverMode::kHold: return "HOLD";
      case RoverMode::kAuto: return "AUTO";
      case RoverMode::kRtl: return "RTL";
      case RoverMode::kGuided: return "GUIDED";
    }
    return "UNKNOWN";
  }
  switch (static_cast<CopterMode>(mode)) {
    case CopterMode::kStabilize: return "STABILIZE";
    case CopterMode::kAltHold: return "ALT_HOLD";
    case CopterMode::kAuto: return "AUTO";
    case CopterMode::kGuided: return "GUIDED";
    case CopterMode::kLoiter: return "LOITER";
    case CopterMode::kRtl: return "RTL";
    case CopterMode::kLand: return "LAND";
  }
  return "UNKNOWN";
}

uint32_t make_event_record(const Event& e, pb::VehicleType vehicle, pb::EventRecord* out) noexcept {
  uint32_t fixed = 0;
  pb::EventRecord r{};
  r.t_us = e.t_us;
  switch (e.kind) {
    case EventKind::kParamSet: {
      r.kind = pb::EventKind::kParamSet;
      r.param_set = pb::ParamSetEvent{};
      // Names are ArduPilot identifiers (<= 16 printable chars); anything else logs empty.
      (void)r.param_set.name.assign(e.param_set.name);
      r.param_set.old_value = sanitize(e.param_set.old_value, &fixed);
      r.param_set.new_value = sanitize(e.param_set.new_value, &fixed);
      r.param_set.source = pb::EventSource::kUnknown;
      break;
    }
    case EventKind::kModeChange: {
      r.kind = pb::EventKind::kModeChange;
      r.mode_change = pb::ModeChangeEvent{};
      r.mode_change.old_mode = e.mode_change.old_mode;
      r.mode_change.new_mode = e.mode_change.new_mode;
      (void)r.mode_change.new_name.assign(mode_name(vehicle, e.mode_change.new_mode));
      r.mode_change.reason = static_cast<uint32_t>(e.mode_change.reason);
      r.mode_change.source = source_of(e.mode_change.reason);
      break;
    }
    case EventKind::kMissionItem:
    case EventKind::kMissionCurrent: {
      r.kind = pb::EventKind::kMissionItem;
      r.mission_item = pb::MissionItemEvent{};
      pb::MissionItemEvent& m = r.mission_item;
      m.seq = e.mission.seq;
      m.command = e.mission.cmd;
      m.frame = 1;  // MAV_FRAME_LOCAL_NED
      m.param1 = sanitize(e.mission.param, &fixed);
      m.x = to_local_e4(sanitize(e.mission.x_m, &fixed));
      m.y = to_local_e4(sanitize(e.mission.y_m, &fixed));
      m.z = -sanitize(e.mission.z_m, &fixed);
      m.total = e.mission.count;
      m.started = e.kind == EventKind::kMissionCurrent;
      break;
    }
    case EventKind::kArm: {
      r.kind = pb::EventKind::kArm;
      r.arm = pb::ArmEvent{};
      r.arm.armed = e.arm.armed;
      (void)r.arm.reason.assign(reason_text(e.arm.reason));
      r.arm.source = source_of(e.arm.reason);
      break;
    }
  }
  *out = r;
  return fixed;
}

}  // namespace rvp::core
