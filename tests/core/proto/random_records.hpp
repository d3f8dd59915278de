// Deterministic pseudo-random log records for encoder tests and the cross-target stream.
//
// Only integer arithmetic and bit patterns (no float maths), so the same seed gives the same
// records on x86-64, Cortex-A7 and Cortex-M4F. Values are biased towards the cases that break
// encoders: zero (omitted) fields, -0.0f, the float extremes (denormals, FLT_MIN/MAX, inf), the
// largest varints, negative sint32, full-length strings, empty and absent sub-messages.
// NaN is never produced (NaN never reaches the log; DESIGN.md §5).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/proto/log_records.hpp"

namespace rvp::test {

namespace pb = rvp::core::pb;

// splitmix64: small, full-period, good enough for test data.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(next() % n); }
  bool chance(uint32_t one_in) { return below(one_in) == 0U; }

 private:
  uint64_t state_;
};

inline float float_from_bits(uint32_t u) {
  float f = 0.0F;
  std::memcpy(&f, &u, sizeof(f));
  return f;
}

inline float random_float(Rng& r) {
  static constexpr uint32_t kSpecial[] = {
      0x00000000U,  // +0 (omitted when singular)
      0x80000000U,  // -0 (written)
      0x00000001U, 0x80000001U,  // smallest denormals
      0x007FFFFFU,               // largest denormal
      0x00800000U, 0x80800000U,  // FLT_MIN
      0x7F7FFFFFU, 0xFF7FFFFFU,  // FLT_MAX
      0x7F800000U, 0xFF800000U,  // +-inf
      0x3F800000U, 0xBF800000U,  // +-1
  };
  switch (r.below(8)) {
    case 0: return 0.0F;
    case 1: return float_from_bits(kSpecial[r.below(sizeof(kSpecial) / sizeof(kSpecial[0]))]);
    case 2: {
      uint32_t u = static_cast<uint32_t>(r.next());
      if ((u & 0x7F800000U) == 0x7F800000U && (u & 0x007FFFFFU) != 0U) {
        u &= 0xFF7FFFFFU;  // a NaN pattern: clear the top exponent bit -> finite
      }
      return float_from_bits(u);
    }
    default: {
      // Everyday magnitudes: +-(0..1e4) in steps of 1/1024 (exact int -> float conversion).
      const auto mag = static_cast<int32_t>(r.below(10240000U));
      const int32_t v = r.chance(2) ? -mag : mag;
      return static_cast<float>(v) / 1024.0F;
    }
  }
}

inline uint64_t random_u64(Rng& r) {
  switch (r.below(6)) {
    case 0: return 0U;
    case 1: return ~0ULL;                        // 10-byte varint
    case 2: return 1ULL << r.below(64);           // every varint length boundary
    case 3: return (1ULL << r.below(64)) - 1U;
    case 4: return r.next();
    default: return r.next() >> r.below(64);
  }
}

inline uint32_t random_u32(Rng& r) {
  switch (r.below(5)) {
    case 0: return 0U;
    case 1: return 0xFFFFFFFFU;
    case 2: return static_cast<uint32_t>(1ULL << r.below(32));
    case 3: return r.below(300);
    default: return static_cast<uint32_t>(r.next() >> r.below(32));
  }
}

inline int32_t random_i32(Rng& r) {
  switch (r.below(5)) {
    case 0: return 0;
    case 1: return INT32_MIN;
    case 2: return INT32_MAX;
    case 3: return -1;
    default: return static_cast<int32_t>(static_cast<uint32_t>(r.next()));
  }
}

template <class Enum>
Enum random_enum(Rng& r, uint8_t count) {
  // Mostly valid values; now and then an unknown one (proto3 enums are open) up to 255.
  if (r.chance(16)) {
    return static_cast<Enum>(static_cast<uint8_t>(r.below(256)));
  }
  return static_cast<Enum>(static_cast<uint8_t>(r.below(count)));
}

template <size_t N>
void random_string(Rng& r, pb::FixedString<N>& s) {
  char buf[N];
  size_t n = 0;
  switch (r.below(4)) {
    case 0: n = 0; break;
    case 1: n = N; break;  // full length
    default: n = r.below(static_cast<uint32_t>(N) + 1U); break;
  }
  for (size_t i = 0; i < n; ++i) {
    buf[i] = static_cast<char>(0x20U + r.below(0x7FU - 0x20U));  // printable ASCII
  }
  const Status st = s.assign(buf, n);
  (void)st;  // cannot fail: n <= N, printable
}

inline void random_vec3(Rng& r, float (&v)[3]) {
  const bool all_zero = r.chance(8);
  for (float& x : v) {
    x = all_zero ? 0.0F : random_float(r);
  }
}

inline void random_record(Rng& r, pb::BootRecord& b) {
  b = pb::BootRecord{};
  b.format_version = r.chance(2) ? pb::kLogFormatVersion : random_u32(r);
  b.vehicle = random_enum<pb::VehicleType>(r, 4);
  random_string(r, b.model_id);
  b.model_digest = random_u64(r);
  b.loop_rate_hz = r.chance(2) ? 400U : random_u32(r);
  b.state_rate_hz = random_float(r);
  random_string(r, b.firmware_build);
  b.boot_id = random_u64(r);
  b.t_us = random_u64(r);
}

inline void random_record(Rng& r, pb::StateRecord& s) {
  s = pb::StateRecord{};
  s.t_us = random_u64(r);
  random_vec3(r, s.pos_ned_m);
  random_vec3(r, s.vel_ned_mps);
  random_vec3(r, s.euler_rad);
  random_vec3(r, s.rates_body_radps);
}

inline void random_record(Rng& r, pb::DisturbanceRecord& d) {
  d = pb::DisturbanceRecord{};
  d.t_us = random_u64(r);
  random_vec3(r, d.lin_accel_ned_mps2);
  random_vec3(r, d.ang_accel_body_radps2);
  d.alpha = random_float(r);
  d.rate_hz = random_float(r);
  if (r.chance(3)) {
    d.pred_err_count = static_cast<uint8_t>(pb::kPredErrCount);
    for (float& e : d.pred_err) {
      e = random_float(r);
    }
  }
}

inline void random_record(Rng& r, pb::RawSensorsRecord& s) {
  s = pb::RawSensorsRecord{};
  s.t_us = random_u64(r);
  random_vec3(r, s.gyro_body_radps);
  random_vec3(r, s.accel_body_mps2);
  s.has_gps = r.chance(2);
  if (s.has_gps && !r.chance(8)) {  // 1 in 8 present GPS sub-messages stay all-default (empty)
    s.gps.fresh = r.chance(2);
    s.gps.fix = random_enum<pb::GpsFixType>(r, 7);
    s.gps.num_sats = random_u32(r);
    random_vec3(r, s.gps.pos_ned_m);
    random_vec3(r, s.gps.vel_ned_mps);
    s.gps.hacc_m = random_float(r);
  }
  s.has_baro = r.chance(2);
  if (s.has_baro) {
    s.baro.fresh = r.chance(2);
    s.baro.alt_m = random_float(r);
  }
  s.has_mag = r.chance(2);
  if (s.has_mag) {
    s.mag.fresh = r.chance(2);
    random_vec3(r, s.mag.field_body_ga);
  }
  s.has_range = r.chance(2);
  if (s.has_range) {
    s.range.fresh = r.chance(2);
    s.range.healthy = r.chance(2);
    s.range.dist_m = random_float(r);
  }
}

inline void random_record(Rng& r, pb::EventRecord& e) {
  e = pb::EventRecord{};
  e.t_us = random_u64(r);
  switch (r.below(9)) {
    case 0: e.kind = pb::EventKind::kNone; break;
    case 1:
    case 2:
      e.kind = pb::EventKind::kParamSet;
      e.param_set = pb::ParamSetEvent{};
      random_string(r, e.param_set.name);
      e.param_set.old_value = random_float(r);
      e.param_set.new_value = random_float(r);
      e.param_set.source = random_enum<pb::EventSource>(r, 6);
      break;
    case 3:
    case 4:
      e.kind = pb::EventKind::kModeChange;
      e.mode_change = pb::ModeChangeEvent{};
      e.mode_change.old_mode = random_u32(r);
      e.mode_change.new_mode = random_u32(r);
      random_string(r, e.mode_change.new_name);
      e.mode_change.reason = random_u32(r);
      e.mode_change.source = random_enum<pb::EventSource>(r, 6);
      break;
    case 5:
    case 6:
      e.kind = pb::EventKind::kMissionItem;
      e.mission_item = pb::MissionItemEvent{};
      e.mission_item.seq = random_u32(r);
      e.mission_item.command = random_u32(r);
      e.mission_item.frame = random_u32(r);
      e.mission_item.param1 = random_float(r);
      e.mission_item.param2 = random_float(r);
      e.mission_item.param3 = random_float(r);
      e.mission_item.param4 = random_float(r);
      e.mission_item.x = random_i32(r);
      e.mission_item.y = random_i32(r);
      e.mission_item.z = random_float(r);
      e.mission_item.total = random_u32(r);
      e.mission_item.started = r.chance(2);
      break;
    default:
      e.kind = pb::EventKind::kArm;
      e.arm = pb::ArmEvent{};
      if (!r.chance(8)) {  // sometimes an all-default (empty) Arm: armed = false, nothing else
        e.arm.armed = r.chance(2);
        e.arm.method = random_u32(r);
        e.arm.forced = r.chance(2);
        random_string(r, e.arm.reason);
        e.arm.source = random_enum<pb::EventSource>(r, 6);
      }
      break;
  }
}

inline void random_record(Rng& r, pb::GapRecord& g) {
  g = pb::GapRecord{};
  g.t_first_us = random_u64(r);
  g.t_last_us = random_u64(r);
  g.reason = random_enum<pb::GapReason>(r, 5);
  g.states = random_u32(r);
  g.disturbances = random_u32(r);
  g.raw_sensors = random_u32(r);
  g.events = random_u32(r);
  g.other = random_u32(r);
  g.bytes = random_u32(r);
}

}  // namespace rvp::test
