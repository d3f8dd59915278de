// Plain C++ mirrors of proto/log.proto (format version 1), the input of log_encoder.hpp.
//
// One struct per message, same field names and units; field comments are in log.proto and not
// repeated here. Every struct is trivially copyable (records are passed through the ring buffer
// by value) and value-initialises to the proto3 defaults (`StateRecord r{};` is an all-default
// message; a default-initialised one holds indeterminate values, as any C struct). Strings are
// FixedString<N> (printable ASCII, capacity as noted). 3-vectors are float[3] and always encoded
// with 3 elements; sub-messages that may be absent have a `has_` flag. EventRecord is a tagged
// union (`kind` selects the member). Enum values equal the .proto numbers. Sizes are pinned with
// static_assert at the end.
//
// Allocates no. Callable from any context.
#pragma once
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/proto/fixed_string.hpp"

namespace rvp::core::pb {

inline constexpr uint32_t kLogFormatVersion = 1;

// String capacities (chars).
inline constexpr size_t kModelIdChars = 32;
inline constexpr size_t kFirmwareBuildChars = 48;
inline constexpr size_t kParamNameChars = 16;  // ArduPilot AP_MAX_NAME_SIZE
inline constexpr size_t kModeNameChars = 16;
inline constexpr size_t kArmReasonChars = 32;
inline constexpr size_t kPredErrCount = 12;

// LogRecord.record oneof field numbers.
enum class RecordKind : uint8_t {
  kNone = 0,
  kBoot = 1,
  kState = 2,
  kDisturbance = 3,
  kRawSensors = 4,
  kEvent = 5,
  kGap = 6,
};

enum class VehicleType : uint8_t { kUnknown = 0, kQuad = 1, kRover = 2, kCar = 3 };

enum class GpsFixType : uint8_t {
  kNoGps = 0,
  kNoFix = 1,
  kFix2d = 2,
  kFix3d = 3,
  kDgps = 4,
  kRtkFloat = 5,
  kRtkFixed = 6,
};

enum class EventSource : uint8_t {
  kUnknown = 0,
  kGcs = 1,
  kRc = 2,
  kMission = 3,
  kFailsafe = 4,
  kInternal = 5,
};

enum class GapReason : uint8_t {
  kUnknown = 0,
  kRingFull = 1,
  kStorageStall = 2,
  kCardFull = 3,
  kStorageError = 4,
};

struct BootRecord {
  uint32_t format_version;
  VehicleType vehicle;
  FixedString<kModelIdChars> model_id;
  uint64_t model_digest;
  uint32_t loop_rate_hz;
  float state_rate_hz;
  FixedString<kFirmwareBuildChars> firmware_build;
  uint64_t boot_id;
  uint64_t t_us;
};

struct StateRecord {
  uint64_t t_us;
  float pos_ned_m[3];
  float vel_ned_mps[3];
  float euler_rad[3];
  float rates_body_radps[3];
};

struct DisturbanceRecord {
  uint64_t t_us;
  float lin_accel_ned_mps2[3];
  float ang_accel_body_radps2[3];
  float alpha;
  float rate_hz;
  uint8_t pred_err_count;  // 0 (field not written) or kPredErrCount
  float pred_err[kPredErrCount];
};

struct GpsReading {
  bool fresh;
  GpsFixType fix;
  uint32_t num_sats;
  float pos_ned_m[3];
  float vel_ned_mps[3];
  float hacc_m;
};

struct BaroReading {
  bool fresh;
  float alt_m;
};

struct MagReading {
  bool fresh;
  float field_body_ga[3];
};

struct RangefinderReading {
  bool fresh;
  bool healthy;
  float dist_m;
};

struct RawSensorsRecord {
  uint64_t t_us;
  float gyro_body_radps[3];
  float accel_body_mps2[3];
  bool has_gps;
  GpsReading gps;
  bool has_baro;
  BaroReading baro;
  bool has_mag;
  MagReading mag;
  bool has_range;
  RangefinderReading range;
};

struct ParamSetEvent {  // PARM
  FixedString<kParamNameChars> name;
  float old_value;
  float new_value;
  EventSource source;
};

struct ModeChangeEvent {  // MODE
  uint32_t old_mode;
  uint32_t new_mode;
  FixedString<kModeNameChars> new_name;
  uint32_t reason;
  EventSource source;
};

struct MissionItemEvent {  // CMD
  uint32_t seq;
  uint32_t command;
  uint32_t frame;
  float param1;
  float param2;
  float param3;
  float param4;
  int32_t x;
  int32_t y;
  float z;
  uint32_t total;
  bool started;
};

struct ArmEvent {  // ARM
  bool armed;
  uint32_t method;
  bool forced;
  FixedString<kArmReasonChars> reason;
  EventSource source;
};

enum class EventKind : uint8_t {  // Event.kind oneof field numbers
  kNone = 0,
  kParamSet = 2,
  kModeChange = 3,
  kMissionItem = 4,
  kArm = 5,
};

struct EventRecord {
  uint64_t t_us;
  EventKind kind;  // selects the active union member; kNone writes no kind
  union {
    ParamSetEvent param_set;
    ModeChangeEvent mode_change;
    MissionItemEvent mission_item;
    ArmEvent arm;
  };
};

struct GapRecord {
  uint64_t t_first_us;
  uint64_t t_last_us;
  GapReason reason;
  uint32_t states;
  uint32_t disturbances;
  uint32_t raw_sensors;
  uint32_t events;
  uint32_t other;
  uint32_t bytes;
};

// Footprints (ring-buffer slot sizing): upper bounds, checked on every target.
static_assert(sizeof(BootRecord) <= 128, "BootRecord footprint");
static_assert(sizeof(StateRecord) <= 56, "StateRecord footprint");
static_assert(sizeof(DisturbanceRecord) <= 96, "DisturbanceRecord footprint");
static_assert(sizeof(RawSensorsRecord) <= 128, "RawSensorsRecord footprint");
static_assert(sizeof(EventRecord) <= 64, "EventRecord footprint");
static_assert(sizeof(GapRecord) <= 48, "GapRecord footprint");
static_assert(std::is_trivially_copyable_v<BootRecord>, "records travel by value");
static_assert(std::is_trivially_copyable_v<StateRecord>, "records travel by value");
static_assert(std::is_trivially_copyable_v<DisturbanceRecord>, "records travel by value");
static_assert(std::is_trivially_copyable_v<RawSensorsRecord>, "records travel by value");
static_assert(std::is_trivially_copyable_v<EventRecord>, "records travel by value");
static_assert(std::is_trivially_copyable_v<GapRecord>, "records travel by value");
static_assert(std::is_trivially_default_constructible_v<EventRecord>, "no hidden constructors");

}  // namespace rvp::core::pb
