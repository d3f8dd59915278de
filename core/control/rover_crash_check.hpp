// RoverCrashCheck: ArduRover-style crash check (behaviour of Rover's crash_check.cpp; own code).
// Only while armed, FS_CRASH_CHECK != 0 and in AUTO/GUIDED/RTL:
//  - |roll| or |pitch| > CRASH_ANGLE (deg; 0 disables this part) -> crash, immediately;
//  - blocked: ground speed < CRASH_BLK_SPD (m/s, 0.08) and |yaw rate| < CRASH_BLK_SPD (rad/s)
//    while |throttle| >= CRASH_BLK_THR (%, 5), continuously for CRASH_BLK_TIME (s, 2) -> crash.
// On a crash the autopilot switches to HOLD (ModeChange, reason crash) and, with
// FS_CRASH_CHECK = 2, disarms (Arm{false, crash}).
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/param_table.hpp"

namespace rvp::core {

class RoverCrashCheck {
 public:
  void load_params(const ParamTable& params) noexcept;
  void reset() noexcept { timer_s_ = 0.0f; tripped_ = false; }
  // Returns true on the tick it trips.
  bool update(bool armed, bool active_mode, float roll_rad, float pitch_rad, float speed_mps,
              float yaw_rate_radps, float throttle, float dt_s) noexcept;
  bool tripped() const noexcept { return tripped_; }
  float timer_s() const noexcept { return timer_s_; }
  int action() const noexcept { return action_; }  // FS_CRASH_CHECK: 0 off, 1 hold, 2 hold+disarm

 private:
  int action_ = 2;
  float angle_rad_ = 0.0f;
  float blk_speed_ = 0.08f;
  float blk_thr_ = 0.05f;
  float trigger_s_ = 2.0f;
  float timer_s_ = 0.0f;
  bool tripped_ = false;
};

}  // namespace rvp::core
