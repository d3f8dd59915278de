// QuadMixer implementation (priorities described in quad_mixer.hpp).
#include "core/control/quad_mixer.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {
namespace {

float range_of(const float v[QuadMixer::kMotors]) noexcept {
  float lo = v[0], hi = v[0];
  for (int i = 1; i < QuadMixer::kMotors; ++i) {
    lo = cm::fmin(lo, v[i]);
    hi = cm::fmax(hi, v[i]);
  }
  return hi - lo;
}

}  // namespace

float QuadMixer::actuator_from_thrust(float thrust) const noexcept {
  thrust = cm::constrain(thrust, 0.0f, 1.0f);
  const float e = config_.thrust_expo;
  float u = thrust;
  if (e > 1.0e-3f) {
    // Invert thrust = (1 - e) u + e u^2 for u in [0, 1].
    const float a = 1.0f - e;
    u = (-a + cm::sqrt(a * a + 4.0f * e * thrust)) / (2.0f * e);
  }
  return config_.spin_min + (config_.spin_max - config_.spin_min) * cm::constrain(u, 0.0f, 1.0f);
}

ActuatorCommand QuadMixer::idle(float spin_arm) noexcept {
  limits_ = MixerLimits{true, true, true, false};
  throttle_out_ = 0.0f;
  ActuatorCommand cmd{};
  for (int i = 0; i < kMotors; ++i) {
    thrust_[i] = 0.0f;
    cmd.motor[i] = cm::constrain(spin_arm, 0.0f, 1.0f);
  }
  return cmd;
}

ActuatorCommand QuadMixer::mix(float roll, float pitch, float yaw, float throttle) noexcept {
  limits_ = MixerLimits{};
  throttle = cm::constrain(throttle, 0.0f, 1.0f);
  float rp[kMotors], y[kMotors], s[kMotors];
  for (int i = 0; i < kMotors; ++i) {
    rp[i] = cm::constrain(roll, -1.0f, 1.0f) * kRollFactor[i] +
            cm::constrain(pitch, -1.0f, 1.0f) * kPitchFactor[i];
    y[i] = cm::constrain(yaw, -1.0f, 1.0f) * kYawFactor[i];
  }
  // 1. roll/pitch, reserving yaw headroom only when yaw is asked for.
  const float rp_range = range_of(rp);
  const float rp_room = 1.0f - cm::fmin(config_.yaw_headroom, cm::fabs(yaw));
  if (rp_range > rp_room) {
    const float k = rp_room / rp_range;
    for (float& v : rp) v *= k;
    limits_.roll_pitch = true;
  }
  // 2. yaw: largest fraction k in [0, 1] with range(rp + k y) <= 1 (fixed bisection).
  for (int i = 0; i < kMotors; ++i) s[i] = rp[i] + y[i];
  if (range_of(s) > 1.0f) {
    float lo = 0.0f, hi = 1.0f;
    for (int it = 0; it < 12; ++it) {
      const float mid = 0.5f * (lo + hi);
      for (int i = 0; i < kMotors; ++i) s[i] = rp[i] + mid * y[i];
      if (range_of(s) > 1.0f) hi = mid; else lo = mid;
    }
    for (int i = 0; i < kMotors; ++i) s[i] = rp[i] + lo * y[i];
    limits_.yaw = true;
  }
  // 3. collective: shift so that every motor lies in [0, 1].
  float smin = s[0], smax = s[0];
  for (int i = 1; i < kMotors; ++i) { smin = cm::fmin(smin, s[i]); smax = cm::fmax(smax, s[i]); }
  float thr = throttle;
  if (thr + smax > 1.0f) { thr = 1.0f - smax; limits_.throttle_upper = true; }
  if (thr + smin < 0.0f) { thr = -smin; limits_.throttle_lower = true; }
  if (throttle >= 0.999f) limits_.throttle_upper = true;
  if (throttle <= 0.001f) limits_.throttle_lower = true;
  throttle_out_ = thr;
  ActuatorCommand cmd{};
  for (int i = 0; i < kMotors; ++i) {
    thrust_[i] = cm::constrain(thr + s[i], 0.0f, 1.0f);
    cmd.motor[i] = actuator_from_thrust(thrust_[i]);
  }
  return cmd;
}

}  // namespace rvp::core
