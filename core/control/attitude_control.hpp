// AttitudeControl: copter angle loop + rate loop (after AC_AttitudeControl_Multi; own code).
//  input_euler(): the desired roll/pitch/yaw is shaped into an attitude target that moves with
//    a square-root controller (ATC_INPUT_TC) and angular-acceleration limits ATC_ACCEL_R/P/Y_MAX;
//    the target's Euler rates are the feed-forward (ATC_RATE_FF_ENAB).
//  The angle P loop (ATC_ANG_*_P, accel-limited square-root law) turns the attitude error
//    (quaternion, body frame) into body-rate targets; rate_controller() runs the rate PIDs
//    (ATC_RAT_*) and returns normalised roll/pitch/yaw torques for the mixer.
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/param_table.hpp"
#include "core/control/pid.hpp"
#include "core/control/quad_mixer.hpp"
#include "core/control/vehicle_state.hpp"

namespace rvp::core {

struct Torques {
  float roll = 0.0f, pitch = 0.0f, yaw = 0.0f;
};

class AttitudeControl {
 public:
  void load_params(const ParamTable& params) noexcept;

  // Target := current attitude, rates zero, integrators cleared.
  void reset(const VehicleState& s) noexcept;
  void reset_rate_i() noexcept;
  // While landed: integrators decay, target follows the measured attitude.
  void relax(const VehicleState& s, float dt_s) noexcept;

  // Desired attitude (rad). Yaw is an angle target (slew-limited by ATC_SLEW_YAW).
  void input_euler(float roll_rad, float pitch_rad, float yaw_rad, const VehicleState& s,
                   float dt_s) noexcept;

  // Rate loop. `limits` are the mixer's flags from the previous tick (integrator anti-windup).
  Torques rate_controller(const VehicleState& s, const MixerLimits& limits, float dt_s) noexcept;

  const float* target_euler_rad() const noexcept { return target_euler_; }
  const float* rate_target_body_radps() const noexcept { return rate_target_; }
  // Angle between the target and actual thrust (body z) vectors, rad (crash check input).
  float thrust_error_angle_rad() const noexcept { return thrust_error_angle_; }
  // Cosine of the measured tilt (for angle boost).
  const Pid& rate_pid(int axis) const noexcept { return rate_pid_[axis]; }

 private:
  float shape_axis(float error_rad, float accel_max, float prev_rate, float dt_s) const noexcept;

  Pid rate_pid_[3];
  float ang_p_[3] = {4.5f, 4.5f, 4.5f};
  float accel_max_[3] = {19.2f, 19.2f, 4.7f};  // rad/s/s
  float input_tc_s_ = 0.15f;
  float slew_yaw_radps_ = 1.05f;
  bool rate_ff_ = true;
  float target_euler_[3] = {0.0f, 0.0f, 0.0f};
  float target_euler_rate_[3] = {0.0f, 0.0f, 0.0f};
  float rate_target_[3] = {0.0f, 0.0f, 0.0f};
  float thrust_error_angle_ = 0.0f;
};

}  // namespace rvp::core
