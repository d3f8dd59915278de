#include "core/logger/observed_rates.hpp"

namespace rvp::core {

ObservedRates::ObservedRates(float dt_s) noexcept : dt_s_(dt_s) {
  const float g = dt_s / kObservedRateTau_s;
  gain_ = g < 1.0f ? g : 1.0f;
}

VehicleState ObservedRates::observe(const VehicleState& s, const float* rate_deriv_m,
                                    const HeldDisturbance& held) noexcept {
  if (!started_) {
    for (int i = 0; i < 3; ++i) {
      w_[i] = s.rates_body_radps[i];
    }
    started_ = true;
    return s;
  }
  for (int i = 0; i < 3; ++i) {
    // Same operation order as the shadow's Euler step (step_deviation.cpp euler_step).
    float p = w_[i] + dt_s_ * rate_deriv_m[i];
    p += dt_s_ * held.ang_accel_body_radps2[i];
    w_[i] = p + gain_ * (s.rates_body_radps[i] - p);
  }
  return apply(s);
}

}  // namespace rvp::core
