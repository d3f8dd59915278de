#include "core/logger/rate_policy.hpp"

#include "core/logger/record_builder.hpp"

namespace rvp::core {

float adaptive_alpha(const float* e, const float* e_max) noexcept {
  float alpha = 0.0f;
  for (uint32_t i = 0; i < kLoggedStateCount; ++i) {
    if (!(e_max[i] > 0.0f)) {
      continue;  // state unused by this vehicle's model
    }
    if (!is_finite(e[i]) || e[i] > e_max[i]) {
      return 1.0f;  // Eq. 5, "otherwise" branch
    }
    const float ratio = e[i] / e_max[i];
    if (ratio > alpha) {
      alpha = ratio;
    }
  }
  return alpha;
}

bool PhaseAccumulator::step(float alpha) noexcept {
  // Clamp also maps NaN to 0 (comparisons false), though callers never pass one.
  const float a = alpha > 1.0f ? 1.0f : (alpha > 0.0f ? alpha : 0.0f);
  phase_ += a;
  if (phase_ >= 1.0f) {
    phase_ -= 1.0f;
    return true;
  }
  return false;
}

FixedRateSchedule::FixedRateSchedule(uint32_t loop_rate_hz, uint32_t rate_mhz) noexcept
    : period_mhz_(loop_rate_hz * 1000u),
      rate_mhz_(rate_mhz > loop_rate_hz * 1000u ? loop_rate_hz * 1000u : rate_mhz),
      acc_mhz_(loop_rate_hz * 1000u - (rate_mhz > loop_rate_hz * 1000u ? loop_rate_hz * 1000u : rate_mhz)) {}

bool FixedRateSchedule::step() noexcept {
  // Starts one step short of the threshold so the first tick is due (the replayer's initial state).
  if (rate_mhz_ == 0u) {
    return false;
  }
  acc_mhz_ += rate_mhz_;
  if (acc_mhz_ >= period_mhz_) {
    acc_mhz_ -= period_mhz_;
    return true;
  }
  return false;
}

}  // namespace rvp::core
