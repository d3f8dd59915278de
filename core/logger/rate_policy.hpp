// RatePolicy: the adaptive logging rate of paper Eq. 4-5 and the phase accumulator that turns a
// rate into "log this tick or not".
//
//   alpha(t) = max_i E^i(t) / E_max^i   if every E^i(t) <= E_max^i       (Eq. 5)
//            = 1                         otherwise (any state beyond its normal maximum)
//   f(t+1)   = alpha(t) * f_m                                             (Eq. 4)
//
// States with E_max^i <= 0 are not used by the vehicle's model and are ignored. alpha is clamped
// to [alpha_min, 1] (alpha_min defaults to 0: a perfectly predicted flight logs no disturbance;
// the regular State records still come at the base rate).
//
// Phase accumulator: each tick adds alpha; a sample is due when the sum reaches 1 (then 1 is
// subtracted). So at alpha = 1 every tick is logged, at alpha = 0.25 exactly every 4th tick
// (0.25 and its multiples up to 1 are exact in binary32), and over any window the number of
// samples differs from sum(alpha) by less than one. The tick whose deviation raises alpha is
// itself logged when its addition crosses 1 — Eq. 4's f(t+1) then holds from the next tick on.
//
// float32 only. Complexity O(kLoggedStateCount) per tick. Allocates no. Callable from: the
// control context (one owner).
#pragma once
#include <cstdint>

#include "core/logger/logger_model.hpp"

namespace rvp::core {

// The default base rate of State records (2 Hz, paper §III-B) in millihertz — also the anchor
// rate sysid profiles E_max with (step_deviation.hpp ShadowPrediction).
inline constexpr uint32_t kDefaultStateRateMhz = 2000;

// Eq. 5. `e` and `e_max` have kLoggedStateCount entries; non-finite e counts as "beyond E_max".
// Complexity O(12). Allocates no. Callable from any context.
float adaptive_alpha(const float* e, const float* e_max) noexcept;

class PhaseAccumulator {
 public:
  // Adds alpha (clamped to [0, 1]); true when a sample is due on this tick.
  // Complexity O(1). Allocates no. Callable from: its owner's context.
  bool step(float alpha) noexcept;
  void reset() noexcept { phase_ = 0.0f; }
  float phase() const noexcept { return phase_; }

 private:
  float phase_ = 0.0f;
};

// Regular-rate schedule in integer arithmetic (no drift): due on the first tick and then exactly
// rate_mhz / (loop_rate_hz * 1000) of the ticks, evenly spaced (every loop_rate/rate ticks when
// that divides). rate_mhz = base rate in millihertz (2 Hz = 2000).
class FixedRateSchedule {
 public:
  FixedRateSchedule(uint32_t loop_rate_hz, uint32_t rate_mhz) noexcept;
  bool step() noexcept;  // Complexity O(1). Allocates no.

 private:
  uint32_t period_mhz_;  // loop rate in mHz
  uint32_t rate_mhz_;
  uint32_t acc_mhz_;
};

}  // namespace rvp::core
