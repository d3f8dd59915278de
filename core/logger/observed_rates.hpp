// ObservedRates: the body rates the logger's shadow prediction is anchored at and compared with
// (step_deviation.hpp ShadowPrediction) — a model-aided first-order estimate of the rates instead
// of the raw gyro, shared by the on-board logger (DisturbanceObserver) and sysid's E_max profiling
// (host_tools/sysid/model_evaluation.cpp), so E and E_max stay the same quantity.
//
//   predict:  p(t)   = w~(t-1) + dt * (w_dot_m(s~(t-1), z(t)) + d_held)     (the shadow's own step)
//   correct:  w~(t)  = p(t) + g * (w(t) - p(t)),     g = dt / tau  (clamped to 1),  w~(t0) = w(t0)
//
// WHY: the estimator's body rates are gyro readings minus bias, so per-tick gyro white noise n is
// in every rate. The shadow anchored at a raw w(t_a) and compared with a raw w(t) deviates by
// |n(t) - n(t_a)| plus the drift it is meant to measure; at ~0.003 rad/s gyro noise against a
// profiled rate E_max of ~0.02 rad/s that alone kept alpha at ~0.3-0.4 (~150 Disturbance
// samples/s at 400 Hz in ANY flight, calm or windy) — noise the replayer cannot and need not
// reproduce. With the filter the shadow-vs-observed rate difference is the sum of the filter's
// corrections since the anchor: white noise contributes only ~sqrt(2 g / (2 - g)) of its
// amplitude, while an unpredicted angular acceleration a (a disturbance change, a gyro spoof, model
// error) still accumulates as the measured drift, a * (t - t_a), reaching it after ~tau (the
// filter's lag on an unpredicted change; there is no lag on what model + held disturbance
// predict). Attitude, which the shadow integrates from these rates, no longer inherits the
// anchor's gyro noise either.
// tau = 25 ms: shorter than the shortest disturbance change we need to catch (gusts and attacks
// act over >= 0.1 s), long enough to average ~10 ticks of 400 Hz gyro noise; at the rover's 50 Hz
// g = 0.8 (nearly raw: its yaw rate is not noise-limited at that rate).
// The disturbance estimate d^ itself (Eq. 3) still uses the raw rates: its mean since the last
// sample telescopes to the measured rate change, which is what the replayer must re-apply.
// float32, core/math only: bit-identical on every target. Complexity O(3). Allocates no.
// Callable from: its owner's context.
#pragma once

#include "core/control/vehicle_state.hpp"
#include "core/logger/step_deviation.hpp"

namespace rvp::core {

inline constexpr float kObservedRateTau_s = 0.025f;

class ObservedRates {
 public:
  explicit ObservedRates(float dt_s) noexcept;
  void reset() noexcept { started_ = false; }
  // s(t) with its body rates replaced by w~(t). rate_deriv_m: the model's angular acceleration at
  // the previous observed state with this tick's lagged command (unused on the first tick after
  // construction or reset(), where w~ = w). held: the disturbance the replayer holds.
  VehicleState observe(const VehicleState& s, const float* rate_deriv_m, const HeldDisturbance& held) noexcept;
  // s with its body rates replaced by the current w~ (the last observe()'s): the observed state of
  // that tick, rebuilt from the raw one instead of stored.
  VehicleState apply(const VehicleState& s) const noexcept {
    VehicleState o = s;
    for (int i = 0; i < 3; ++i) {
      o.rates_body_radps[i] = w_[i];
    }
    return o;
  }
  float gain() const noexcept { return gain_; }

 private:
  float dt_s_;
  float gain_;
  bool started_ = false;
  float w_[3] = {};
};

}  // namespace rvp::core
