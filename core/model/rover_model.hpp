// RoverModel: the on-board dynamics model of a skid-free ground rover (paper Eq. 1 without d),
// over the planar part of VehicleState: position (N, E), NED velocity, yaw and yaw rate.
// In the body frame (v_f forward, v_l lateral, r yaw rate):
//
//   v̇_f = k_thr·throttle − c_f·v_f
//   v̇_l = −c_l·v_l
//   ṙ   = k_str·v_f·steering − c_r·r          (yaw acceleration grows with speed, as a bicycle's)
//
// and the NED velocity derivative follows from rotating the body accelerations and adding the
// frame-rotation terms. Simpler than the field simulator's plant on purpose (no tyre slip model,
// no steering rate limit, no rolling-friction sign term). Throttle and steering are fed through
// CommandLag (command_lag.hpp) with throttle_lag_s / steer_lag_s, not raw.
//
// float32 only, no libm, -ffp-contract=off: bit-identical on every target.
// Complexity O(1) per call / Allocates no / Callable from the control context.
#pragma once

#include <array>
#include <cstddef>

#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"

namespace rvp::core::model {

struct RoverCoefficients {
  float throttle_accel_mps2 = 0.0f;  // k_thr
  float drag_per_s = 0.0f;           // c_f
  float lateral_damping_per_s = 0.0f;  // c_l
  float steer_yaw_accel_radpm = 0.0f;  // k_str: rad/s² per (m/s of forward speed · unit steering)
  float yaw_damping_per_s = 0.0f;      // c_r
  float throttle_lag_s = 0.0f;  // CommandLag time constant of motor[0] (0 = one-tick delay only)
  float steer_lag_s = 0.0f;     // CommandLag time constant of motor[1]

  static constexpr std::size_t kCount = 7;
  static constexpr std::array<const char*, kCount> kNames = {
      "throttle_accel_mps2", "drag_per_s",     "lateral_damping_per_s", "steer_yaw_accel_radpm",
      "yaw_damping_per_s",   "throttle_lag_s", "steer_lag_s"};
  std::array<float, kCount> to_array() const noexcept;
  static RoverCoefficients from_array(const std::array<float, kCount>& a) noexcept;
};

// Body-frame velocities of a state (v_f, v_l).
struct RoverBodyVelocity {
  float forward_mps;
  float lateral_mps;
};
RoverBodyVelocity rover_body_velocity(const VehicleState& s) noexcept;

// ṡ in a VehicleState (pos holds ṗ, vel holds v̇_ned, euler[2] holds ψ̇, rates[2] holds ṙ; the
// out-of-plane entries are zero).
VehicleState rover_derivative(const RoverCoefficients& c, const VehicleState& s,
                              const ActuatorCommand& u) noexcept;

// One explicit-Euler step of dt_s; yaw wrapped to (−π, π]; out-of-plane states stay zero.
VehicleState rover_step(const RoverCoefficients& c, const VehicleState& s, const ActuatorCommand& u,
                        float dt_s) noexcept;

}  // namespace rvp::core::model
