// Record builders: core/control types -> core/proto record structs (proto/log.proto), and the
// finiteness checks that keep NaN/inf out of the log.
//
// Event mapping (core::Event -> pb::EventRecord), lossless for everything the autopilot emits:
//   ParamSet       -> param_set {name, old_value, new_value, source UNKNOWN}
//   ModeChange     -> mode_change {old_mode, new_mode, new_name (vehicle's mode name), reason =
//                     numeric core::EventReason (kCommand 0, kCrashCheck 1, kLandComplete 2,
//                     kMissionComplete 3, kThrustLoss 4, kGpsGlitch 5), source from the reason}
//   MissionItem    -> mission_item {seq, command = MAV_CMD, frame 1 (LOCAL_NED), x/y = N/E m *
//                     1e4 rounded, z = -altitude m (local down), param1, total = count,
//                     started false}
//   MissionCurrent -> the same with started true (total 0)
//   Arm            -> arm {armed, method 0, forced false, reason text of core::EventReason,
//                     source from the reason}
// Source from reason: kCommand -> GCS; kCrashCheck, kThrustLoss, kGpsGlitch -> FAILSAFE;
// kLandComplete, kMissionComplete -> MISSION.
// Non-finite floats in events are replaced by 0 (NaN) or +-FLT_MAX (inf) and reported.
//
// Complexity O(1) (bounded strings). Allocates no. Callable from any context.
#pragma once
#include <cstdint>

#include "core/control/event.hpp"
#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "core/proto/log_records.hpp"

namespace rvp::core {

// True when every float of the value is finite (bit test; no libm).
bool all_finite(const VehicleState& s) noexcept;
bool all_finite(const ActuatorCommand& u) noexcept;
bool all_finite(const SensorFrame& f) noexcept;
bool is_finite(float x) noexcept;

pb::StateRecord make_state_record(uint64_t t_us, const VehicleState& s) noexcept;

// Which slow sensors a RawSensors record carries (those with a new reading since the last one).
struct RawSensorsParts {
  bool gps;
  bool baro;
  bool mag;
  bool range;
};
pb::RawSensorsRecord make_raw_sensors_record(uint64_t t_us, const SensorFrame& f,
                                             const RawSensorsParts& parts) noexcept;

// Returns the number of non-finite floats that were sanitised (0 normally).
// `vehicle` selects the mode names.
uint32_t make_event_record(const Event& e, pb::VehicleType vehicle, pb::EventRecord* out) noexcept;

// Name of a mode number for the vehicle ("AUTO", "LOITER", ...); "UNKNOWN" otherwise.
const char* mode_name(pb::VehicleType vehicle, uint8_t mode) noexcept;

}  // namespace rvp::core
