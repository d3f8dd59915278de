// LandDetector implementation (see land_detector.hpp).
#include "core/control/land_detector.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {

void LandDetector::load_params(const ParamTable& t) noexcept {
  vz_max_ = t.get(ParamId::LAND_DET_VZ);
  thr_frac_ = t.get(ParamId::LAND_DET_THR);
  acc_max_ = t.get(ParamId::LAND_DET_ACC);
  trigger_s_ = t.get(ParamId::LAND_DET_TIME);
}

bool LandDetector::update(float vel_down_mps, float throttle, float hover_throttle,
                          bool throttle_lower_limit, float accel_ef_filt_mps2, float dt_s) noexcept {
  const bool low_thrust = throttle_lower_limit || throttle < thr_frac_ * hover_throttle;
  const bool still = cm::fabs(vel_down_mps) < vz_max_ && accel_ef_filt_mps2 < acc_max_;
  if (low_thrust && still) {
    timer_s_ += dt_s;
    if (timer_s_ >= trigger_s_) landed_ = true;
  } else {
    timer_s_ = 0.0f;
  }
  return landed_;
}

}  // namespace rvp::core
