// QuadMixer: X-quad mixer with ArduPilot motor order (1 front-right CCW, 2 back-left CCW,
// 3 front-left CW, 4 back-right CW; see sensor_frame.hpp) and AP_MotorsMatrix-like saturation
// priorities (own implementation):
//   1. roll/pitch are kept whole if they fit in [0, 1], else scaled down (limit.roll_pitch);
//   2. yaw gets what is left, at least MOT_YAW_HEADROOM/1000 of authority (limit.yaw);
//   3. collective thrust is shifted (limit.throttle_lower/upper) so that every motor is in [0,1].
// Inputs: roll, pitch, yaw normalised torques (-1..1, + = right roll / nose up / yaw right),
// throttle = collective thrust fraction 0..1. Output per motor: actuator fraction
//   cmd = MOT_SPIN_MIN + (MOT_SPIN_MAX - MOT_SPIN_MIN) * u,
// where u inverts the thrust curve thrust = (1 - e) u + e u^2, e = MOT_THST_EXPO. A plant that
// wants hover throttle to mean the same as in ArduPilot uses that curve (fieldsim's business).
// Complexity O(1) (fixed 4 motors, fixed 12 bisection steps) / Allocates no.
#pragma once

#include "core/control/sensor_frame.hpp"

namespace rvp::core {

struct MixerConfig {
  float spin_min = 0.15f;
  float spin_max = 0.95f;
  float thrust_expo = 0.65f;
  float yaw_headroom = 0.2f;  // fraction of full range reserved for yaw
};

struct MixerLimits {
  bool roll_pitch = false;
  bool yaw = false;
  bool throttle_lower = false;
  bool throttle_upper = false;
};

class QuadMixer {
 public:
  static constexpr int kMotors = 4;
  // Roll, pitch and yaw factors per motor (ArduPilot X frame, normalised to 0.5).
  static constexpr float kRollFactor[kMotors] = {-0.5f, 0.5f, 0.5f, -0.5f};
  static constexpr float kPitchFactor[kMotors] = {0.5f, -0.5f, 0.5f, -0.5f};
  static constexpr float kYawFactor[kMotors] = {0.5f, 0.5f, -0.5f, -0.5f};

  void set_config(const MixerConfig& c) noexcept { config_ = c; }
  const MixerConfig& config() const noexcept { return config_; }

  // Armed, flying: mixes and applies the thrust curve. Complexity O(1).
  ActuatorCommand mix(float roll, float pitch, float yaw, float throttle) noexcept;
  // Armed on the ground (spin_arm) or disarmed (0).
  ActuatorCommand idle(float spin_arm) noexcept;

  const MixerLimits& limits() const noexcept { return limits_; }
  // Thrust fraction per motor before the thrust curve (0..1), and the collective actually used.
  const float* thrust() const noexcept { return thrust_; }
  float throttle_out() const noexcept { return throttle_out_; }
  // Actuator fraction after the curve, as sent.
  float actuator_from_thrust(float thrust) const noexcept;

 private:
  MixerConfig config_;
  MixerLimits limits_;
  float thrust_[kMotors] = {0.0f, 0.0f, 0.0f, 0.0f};
  float throttle_out_ = 0.0f;
};

}  // namespace rvp::core
