// RoverCrashCheck implementation (see rover_crash_check.hpp).
#include "core/control/rover_crash_check.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {

void RoverCrashCheck::load_params(const ParamTable& t) noexcept {
  action_ = static_cast<int>(t.get(ParamId::FS_CRASH_CHECK) + 0.5f);
  angle_rad_ = t.get(ParamId::CRASH_ANGLE) * cm::kDegToRad;
  blk_speed_ = t.get(ParamId::CRASH_BLK_SPD);
  blk_thr_ = t.get(ParamId::CRASH_BLK_THR) * 0.01f;
  trigger_s_ = t.get(ParamId::CRASH_BLK_TIME);
}

bool RoverCrashCheck::update(bool armed, bool active_mode, float roll_rad, float pitch_rad,
                             float speed_mps, float yaw_rate_radps, float throttle,
                             float dt_s) noexcept {
  if (tripped_) return false;
  if (action_ == 0 || !armed || !active_mode) { timer_s_ = 0.0f; return false; }
  if (angle_rad_ > 0.0f && (cm::fabs(roll_rad) > angle_rad_ || cm::fabs(pitch_rad) > angle_rad_)) {
    tripped_ = true;
    return true;
  }
  const bool moving = speed_mps >= blk_speed_ || cm::fabs(yaw_rate_radps) >= blk_speed_;
  if (moving || cm::fabs(throttle) < blk_thr_) { timer_s_ = 0.0f; return false; }
  timer_s_ += dt_s;
  if (timer_s_ >= trigger_s_) { tripped_ = true; return true; }
  return false;
}

}  // namespace rvp::core
