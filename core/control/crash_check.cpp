// CrashCheck implementation (see crash_check.hpp).
#include "core/control/crash_check.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {

void CrashCheck::load_params(const ParamTable& t) noexcept {
  enabled_ = t.get(ParamId::FS_CRASH_CHECK) > 0.5f;
  angle_rad_ = t.get(ParamId::FS_CRASH_ANGLE) * cm::kDegToRad;
  accel_max_mps2_ = t.get(ParamId::FS_CRASH_ACCEL);
  trigger_s_ = t.get(ParamId::FS_CRASH_TIME);
}

bool CrashCheck::update(bool armed, bool landed, bool auto_mode, float att_error_rad,
                        float accel_ef_filt_mps2, float dt_s) noexcept {
  if (tripped_) return false;
  if (!enabled_ || !armed || landed || !auto_mode) { timer_s_ = 0.0f; return false; }
  if (accel_ef_filt_mps2 >= accel_max_mps2_ || !(att_error_rad > angle_rad_)) {
    timer_s_ = 0.0f;
    return false;
  }
  timer_s_ += dt_s;
  if (timer_s_ >= trigger_s_) { tripped_ = true; return true; }
  return false;
}

}  // namespace rvp::core
