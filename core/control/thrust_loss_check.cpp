// ThrustLossCheck implementation (see thrust_loss_check.hpp).
#include "core/control/thrust_loss_check.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {

void ThrustLossCheck::load_params(const ParamTable& t) noexcept {
  thr_ = t.get(ParamId::TLOSS_THR);
  angle_rad_ = t.get(ParamId::TLOSS_ANGLE) * cm::kDegToRad;
  trigger_s_ = t.get(ParamId::TLOSS_TIME);
}

bool ThrustLossCheck::update(bool armed, bool landed, float throttle, float att_error_rad,
                             float vel_down_mps, float dt_s) noexcept {
  if (!armed || landed || throttle < thr_ || att_error_rad > angle_rad_ || vel_down_mps <= 0.0f) {
    timer_s_ = 0.0f;
    detected_ = false;
    return false;
  }
  timer_s_ += dt_s;
  if (timer_s_ >= trigger_s_) detected_ = true;
  return detected_;
}

}  // namespace rvp::core
