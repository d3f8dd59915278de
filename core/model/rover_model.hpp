// RoverModel: the on-board dynamics model of a skid-free ground rover (paper Eq. 1 without d),
// over the planar part of VehicleState: position (N, E), NED velocity, yaw and yaw rate.
// In the body frame (v_f forward, v_l lateral, r yaw rate):
//
//   v̇_f = k_thr·throttle − c_f·v_f
//   v̇_l = −c_l·v_l
//   ṙ   = (k_str·v_f·steering − c_r·r) / v̄ − c_u·|v_f|·r + c_s·κ·min(κ², c_r / (3·|c_s|)),
//         v̄ = √(v_f² + v₀²),  v₀ = kRoverModelMinSpeed_mps,  κ = r / v̄
//
// The yaw equation is a single-track (bicycle) model whose side slip is eliminated as
// quasi-steady: the steering moment is speed-independent once moving (k_str), the tyres' yaw
// damping falls as 1/v (c_r) and the slip the turn needs adds the c_u·v term. The c_s term is
// the first (cubic) correction of saturating tyres: the rear axle's slip from turning grows with
// the curvature κ, and past the linear range its force, and with it the damping, fades; κ² is held
// where the cubic's slope would cancel c_r (κ² = c_r / 3|c_s|), so the term never turns damping
// into excitation. Its steady turn is r ≈ (k_str/c_r)·v·steering / (1 + (c_u/c_r)·v²) for small
// κ: the kinematic bicycle v·δ/L at low speed, understeering at speed.
//
// v̄ is a soft floor, not max(|v_f|, v₀): the estimator's forward speed is noisy (sd 0.02-0.06 m/s
// on the profile drives), and the stiff 1/v damping passes that noise straight into ṙ; the soft
// form lowers that sensitivity (d(1/v̄)/dv by 28 % at 1 m/s) and makes the steering moment fade
// smoothly to 0 at standstill (a stopped rover does not turn; it stays bounded). Held-out
// yaw-acceleration R² on the acceptance drives (exploratory fits at a 0.02 s steering lag, with
// the derivative filtering of model_evaluation.hpp, before the vehicle calibrated its sensors):
// hard floor 0.942, soft 0.944, soft + c_s 0.955; the identified model 0.954 (was 0.934), 0.964
// with the calibrated sensors. A lateral-slip state (dynamic bicycle on the state's v_l) was
// measured and not adopted: the estimated v_l error (heading error, 5 Hz GPS sawtooth; rms
// 0.05-0.14 m/s uncalibrated, 0.02-0.03 m/s calibrated) is as large as the real slip, so its
// fitted gain stays small and R² does not rise (-0.001 calibrated); even the TRUE v_l adds <= 0.001.
//
// The NED velocity derivative follows from rotating the body accelerations and adding the
// frame-rotation terms. Simpler than the field simulator's plant on purpose (no tyre force
// saturation beyond the cubic, no lateral-slip state, no steering rate limit, no rolling-friction
// sign term, no front/rear axle split). Throttle and steering are fed through CommandLag
// (command_lag.hpp) with throttle_lag_s / steer_lag_s, not raw.
//
// float32 only, no libm, -ffp-contract=off: bit-identical on every target.
// Complexity O(1) per call / Allocates no / Callable from the control context.
#pragma once

#include <array>
#include <cstddef>

#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"

namespace rvp::core::model {

// v₀ of the yaw equation's soft speed v̄ = √(v_f² + v₀²): the model's domain is a moving rover
// (sysid fits forward speeds above this); below it the yaw dynamics stay bounded.
inline constexpr float kRoverModelMinSpeed_mps = 0.5f;

struct RoverCoefficients {
  float throttle_accel_mps2 = 0.0f;  // k_thr
  float drag_per_s = 0.0f;           // c_f
  float lateral_damping_per_s = 0.0f;  // c_l
  float steer_yaw_accel_radps2 = 0.0f;  // k_str: yaw acceleration per unit steering (moving)
  float yaw_damping_mps2 = 0.0f;        // c_r: yaw-rate damping is c_r / v̄ per second
  float understeer_damping_per_m = 0.0f;  // c_u: yaw-rate damping c_u·|v_f| per second
  float damping_fade_m3ps2 = 0.0f;        // c_s: yaw acceleration c_s·κ³ (κ = r/v̄), saturating tyres
  float throttle_lag_s = 0.0f;  // CommandLag time constant of motor[0] (0 = one-tick delay only)
  float steer_lag_s = 0.0f;     // CommandLag time constant of motor[1]

  static constexpr std::size_t kCount = 9;
  static constexpr std::array<const char*, kCount> kNames = {
      "throttle_accel_mps2", "drag_per_s",     "lateral_damping_per_s",    "steer_yaw_accel_radps2",
      "yaw_damping_mps2",    "understeer_damping_per_m", "damping_fade_m3ps2", "throttle_lag_s",
      "steer_lag_s"};
  std::array<float, kCount> to_array() const noexcept;
  static RoverCoefficients from_array(const std::array<float, kCount>& a) noexcept;
};

// Body-frame velocities of a state (v_f, v_l).
struct RoverBodyVelocity {
  float forward_mps;
  float lateral_mps;
};
RoverBodyVelocity rover_body_velocity(const VehicleState& s) noexcept;

// v̄ = √(v_f² + v₀²), the yaw equation's speed.
float rover_speed_bar(float forward_mps) noexcept;

// The yaw equation's ṙ for forward speed, (lagged, clamped) steering and yaw rate.
float rover_yaw_accel(const RoverCoefficients& c, float forward_mps, float steering, float r_radps) noexcept;

// ṡ in a VehicleState (pos holds ṗ, vel holds v̇_ned, euler[2] holds ψ̇, rates[2] holds ṙ; the
// out-of-plane entries are zero).
VehicleState rover_derivative(const RoverCoefficients& c, const VehicleState& s,
                              const ActuatorCommand& u) noexcept;

// One explicit-Euler step of dt_s; yaw wrapped to (−π, π]; out-of-plane states stay zero.
VehicleState rover_step(const RoverCoefficients& c, const VehicleState& s, const ActuatorCommand& u,
                        float dt_s) noexcept;

}  // namespace rvp::core::model
