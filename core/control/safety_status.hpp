// SafetyStatus: what the autopilot's safety checks currently say (read-only snapshot for the
// logger, the simulator's outcome report and tests). Timers are seconds the condition has held.
#pragma once

namespace rvp::core {

struct SafetyStatus {
  bool crash_detected = false;  // crash check tripped (latched until the next arm)
  float crash_timer_s = 0.0f;
  bool landed = true;           // land / ground-contact detector (copter), stationary (rover)
  float land_timer_s = 0.0f;
  bool thrust_loss = false;     // motors saturated high while descending with small attitude error
  float thrust_loss_timer_s = 0.0f;
  bool gps_glitch = false;      // estimator rejected the last GPS position
  bool motors_saturated = false;
  float att_error_rad = 0.0f;   // angle between target and actual thrust vectors (copter)
  float accel_ef_filt_mps2 = 0.0f;  // 1 Hz filtered earth-frame accel magnitude, gravity removed
};

}  // namespace rvp::core
