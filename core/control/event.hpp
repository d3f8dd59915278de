// Event: one discrete event of the autopilot (parameter set, mode change, mission item upload or
// activation, arm/disarm). The on-board logger records every one of them losslessly (DESIGN.md
// §3); the replayer re-applies them at t_us. EventSink is the callback the autopilot calls,
// synchronously, in the control context, for every event - including those the autopilot raises
// itself (crash-check disarm, land-complete disarm, failsafe mode changes).
//
// Numbering follows ArduPilot so logs compare with DataFlash: modes are the vehicle's mode
// numbers (Copter AUTO=3, Rover HOLD=4, ...), mission commands are MAV_CMD values.
#pragma once

#include <cstdint>

namespace rvp::core {

enum class EventKind : uint8_t {
  kParamSet = 1,
  kModeChange = 2,
  kMissionItem = 3,     // an item of an uploaded mission (load_mission emits one per item)
  kArm = 4,
  kMissionCurrent = 5,  // the mission item at `seq` became the active one
};

// Why a mode changed or the vehicle armed/disarmed.
enum class EventReason : uint8_t {
  kCommand = 0,          // an external command (GCS, scenario, replay)
  kCrashCheck = 1,       // crash check tripped (copter attitude/accel, rover angle or blocked)
  kLandComplete = 2,     // land detector declared landed at the end of LAND/RTL
  kMissionComplete = 3,
  kThrustLoss = 4,
  kGpsGlitch = 5,
};

struct ParamSetEvent {
  char name[17];  // NUL-terminated ArduPilot name
  float old_value;
  float new_value;
};

struct ModeChangeEvent {
  uint8_t old_mode;
  uint8_t new_mode;
  EventReason reason;
};

struct MissionItemEvent {
  uint16_t seq;
  uint16_t count;  // items in the mission this item belongs to (kMissionItem); 0 for kMissionCurrent
  uint16_t cmd;    // MAV_CMD number
  float x_m;       // north
  float y_m;       // east
  float z_m;       // altitude above home, up
  float param;     // e.g. loiter time s
};

struct ArmEvent {
  bool armed;
  EventReason reason;
};

struct Event {
  uint64_t t_us;
  EventKind kind;
  union {
    ParamSetEvent param_set;
    ModeChangeEvent mode_change;
    MissionItemEvent mission;  // kMissionItem and kMissionCurrent
    ArmEvent arm;
  };
};

// Receives every event. Implementations must be O(1), non-blocking and noexcept (called from the
// 400 Hz control context); the Event reference is valid only during the call.
class EventSink {
 public:
  virtual void on_event(const Event& event) noexcept = 0;

 protected:
  ~EventSink() = default;
};

}  // namespace rvp::core
