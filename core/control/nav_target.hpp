// NavTarget: the navigation/position-controller target of the current tick, plus the leg being
// flown, so that cross-track error and replay can be computed outside the autopilot.
#pragma once

#include <cstdint>

namespace rvp::core {

struct NavTarget {
  bool valid = false;             // false while disarmed / landed idle
  float pos_ned_m[3] = {0.0f, 0.0f, 0.0f};
  float vel_ned_mps[3] = {0.0f, 0.0f, 0.0f};
  float accel_ned_mps2[3] = {0.0f, 0.0f, 0.0f};  // feed-forward + velocity-loop output
  float yaw_rad = 0.0f;
  float leg_origin_ned_m[3] = {0.0f, 0.0f, 0.0f};  // current straight leg (origin == dest if none)
  float leg_dest_ned_m[3] = {0.0f, 0.0f, 0.0f};
};

// Lean-angle / attitude target (copter) or steering target (rover) of the current tick.
struct AttitudeTarget {
  float euler_rad[3] = {0.0f, 0.0f, 0.0f};       // roll, pitch, yaw (rover: yaw only)
  float rates_body_radps[3] = {0.0f, 0.0f, 0.0f};  // rate-loop targets (rover: yaw rate)
  float throttle = 0.0f;                          // copter collective thrust 0..1, rover -1..1
  float speed_mps = 0.0f;                         // rover desired ground speed
};

struct MissionProgress {
  uint16_t current_index = 0;  // index of the active item (== count when finished)
  uint16_t count = 0;
  bool complete = false;
};

}  // namespace rvp::core
