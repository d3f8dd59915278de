// CrashCheck: ArduCopter-style crash detector (behaviour of crash_check.cpp; own code). While
// armed, not landed and in a mode that flies itself, if the angle between target and actual
// thrust vectors exceeds FS_CRASH_ANGLE (deg, default 30) while the 1 Hz-filtered earth-frame
// acceleration (gravity removed) is below FS_CRASH_ACCEL (m/s/s, default 3) continuously for
// FS_CRASH_TIME (s, default 2), it trips (the autopilot disarms with an Arm{false, crash} event).
// FS_CRASH_CHECK = 0 disables it. A threshold of 180 deg can never be exceeded: never trips.
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/param_table.hpp"

namespace rvp::core {

class CrashCheck {
 public:
  void load_params(const ParamTable& params) noexcept;
  void reset() noexcept { timer_s_ = 0.0f; tripped_ = false; }

  // Returns true on the tick it trips (once; latched until reset()).
  bool update(bool armed, bool landed, bool auto_mode, float att_error_rad,
              float accel_ef_filt_mps2, float dt_s) noexcept;

  bool tripped() const noexcept { return tripped_; }
  float timer_s() const noexcept { return timer_s_; }

 private:
  bool enabled_ = true;
  float angle_rad_ = 0.5236f;
  float accel_max_mps2_ = 3.0f;
  float trigger_s_ = 2.0f;
  float timer_s_ = 0.0f;
  bool tripped_ = false;
};

}  // namespace rvp::core
