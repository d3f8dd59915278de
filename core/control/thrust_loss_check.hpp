// ThrustLossCheck: ArduCopter-style thrust-loss detector (behaviour of thrust_loss_check; own
// code). Trips when, for TLOSS_TIME, the collective thrust is at or above TLOSS_THR (fraction of
// full), the attitude error is below TLOSS_ANGLE (so the saturation is not an attitude fight) and
// the vehicle is descending. The autopilot reports it (SafetyStatus) and stops favouring yaw.
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/param_table.hpp"

namespace rvp::core {

class ThrustLossCheck {
 public:
  void load_params(const ParamTable& params) noexcept;
  void reset() noexcept { timer_s_ = 0.0f; detected_ = false; }
  bool update(bool armed, bool landed, float throttle, float att_error_rad, float vel_down_mps,
              float dt_s) noexcept;
  bool detected() const noexcept { return detected_; }
  float timer_s() const noexcept { return timer_s_; }

 private:
  float thr_ = 0.9f;
  float angle_rad_ = 0.2618f;
  float trigger_s_ = 1.0f;
  float timer_s_ = 0.0f;
  bool detected_ = false;
};

}  // namespace rvp::core
