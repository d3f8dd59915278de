#include "core/model/command_lag.hpp"

#include "core/math/exp_log.hpp"

namespace rvp::core::model {

CommandLag::CommandLag(const float (&tau_s)[4], float dt_s) noexcept {
  for (int i = 0; i < 4; ++i) {
    gain_[i] = tau_s[i] > 0.0f ? 1.0f - math::exp(-dt_s / tau_s[i]) : 1.0f;
  }
}

ActuatorCommand CommandLag::push(const ActuatorCommand& u) noexcept {
  if (!primed_) {
    z_ = u;
    primed_ = true;
    return z_;
  }
  for (int i = 0; i < 4; ++i) z_.motor[i] = z_.motor[i] + gain_[i] * (u.motor[i] - z_.motor[i]);
  return z_;
}

CommandLag quad_command_lag(const QuadCoefficients& c, float dt_s) noexcept {
  const float tau[4] = {c.motor_lag_s, c.motor_lag_s, c.motor_lag_s, c.motor_lag_s};
  return CommandLag(tau, dt_s);
}

CommandLag rover_command_lag(const RoverCoefficients& c, float dt_s) noexcept {
  const float tau[4] = {c.throttle_lag_s, c.steer_lag_s, 0.0f, 0.0f};
  return CommandLag(tau, dt_s);
}

}  // namespace rvp::core::model
