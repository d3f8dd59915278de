// QuadModel: the on-board dynamics model of an X-quadrotor, paper Eq. (1) without d:
//
//   ṡ = F(s) + G(s)·u,   s = (p_ned, v_ned, φ θ ψ, p q r),  u = four normalised motor commands.
//
//   ṗ = v
//   v̇ = g·e_z − R(φ,θ,ψ)·e_z · k_T·Σ τ(uᵢ)  − D_xy·(vₙ, vₑ, 0) − D_z·(0, 0, v_d)
//   (φ̇, θ̇, ψ̇) = W(φ, θ)·(p, q, r)                       (ZYX Euler kinematics)
//   ṗ = k_roll ·Σ rollᵢ·τ(uᵢ)  − c_rp·p
//   q̇ = k_pitch·Σ pitchᵢ·τ(uᵢ) − c_rp·q
//   ṙ = k_yaw  ·Σ yawᵢ·τ(uᵢ)   − c_y ·r
//
// with the thrust curve τ(u) = (1 − e)·u + e·u² (e = thrust_expo, ArduPilot's MOT_THST_EXPO
// form; e = 1 is a pure square law). u is the motor command as the motors currently follow it:
// the model is fed the output of CommandLag (command_lag.hpp) with motor_lag_s, not the raw
// command — see command_lag.hpp for what the logger and the replayer must feed.
//
// It is deliberately simpler than the field simulator's plant (no motor lag, no battery sag, no
// rotor-induced drag, no gyroscopic coupling, no ground): mismatch with the real vehicle shows up
// as the disturbance the logger records. Every coefficient is a lumped, identifiable quantity
// (thrust over mass, torque over inertia) so that system identification from flight traces alone
// determines it; mass and thrust coefficient separately are not observable from accelerations.
//
// Geometry factors follow ArduPilot's X frame, motors 1 FR (CCW), 2 BL (CCW), 3 FL (CW), 4 BR (CW);
// positive roll = right side down, positive pitch = nose up, positive yaw = clockwise from above.
//
// float32 only, no libm (core/math), -ffp-contract=off: bit-identical on every target.
// Complexity O(1) per call / Allocates no / Callable from the control context.
#pragma once

#include <array>
#include <cstddef>

#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"

namespace rvp::core::model {

// Coefficient order is the on-disk order of proto VehicleModel.coefficients for a quad.
struct QuadCoefficients {
  float thrust_mps2 = 0.0f;          // k_T: specific thrust of one motor at u = 1
  float drag_xy_per_s = 0.0f;        // D_xy: linear horizontal drag over mass
  float drag_z_per_s = 0.0f;         // D_z: linear vertical drag over mass
  float roll_accel_radps2 = 0.0f;    // k_roll: roll acceleration per unit of Σ rollᵢ·uᵢ²
  float pitch_accel_radps2 = 0.0f;   // k_pitch
  float yaw_accel_radps2 = 0.0f;     // k_yaw
  float rate_damping_rp_per_s = 0.0f;  // c_rp: roll/pitch rate damping
  float rate_damping_y_per_s = 0.0f;   // c_y: yaw rate damping
  float thrust_expo = 1.0f;  // e of the thrust curve τ(u); 1 = square law (the default keeps u²)
  float motor_lag_s = 0.0f;  // time constant of CommandLag on every motor (0 = one-tick delay only)

  static constexpr std::size_t kCount = 10;
  static constexpr std::array<const char*, kCount> kNames = {
      "thrust_mps2",        "drag_xy_per_s",    "drag_z_per_s",          "roll_accel_radps2",
      "pitch_accel_radps2", "yaw_accel_radps2", "rate_damping_rp_per_s", "rate_damping_y_per_s",
      "thrust_expo",        "motor_lag_s"};
  std::array<float, kCount> to_array() const noexcept;
  static QuadCoefficients from_array(const std::array<float, kCount>& a) noexcept;
};

// Per-motor geometry factors (ArduPilot X frame, motor order 1..4).
inline constexpr float kQuadRollFactor[4] = {-1.0f, 1.0f, 1.0f, -1.0f};
inline constexpr float kQuadPitchFactor[4] = {1.0f, -1.0f, 1.0f, -1.0f};
inline constexpr float kQuadYawFactor[4] = {1.0f, 1.0f, -1.0f, -1.0f};
inline constexpr float kGravityMps2 = 9.80665f;

// The regressors the model is linear in, for one state and command: identification fits the
// coefficients to measured accelerations with these, and the model evaluates through them, so
// the two can never disagree.
struct QuadRegressors {
  float thrust_ned[3];  // −R·e_z·Σ τ(uᵢ)  (multiplies k_T)
  float sum_roll;       // Σ rollᵢ·τ(uᵢ)
  float sum_pitch;
  float sum_yaw;
};
// thrust_expo is the e of τ(u); the regressors are linear in τ, so those of e are exactly
// (1 − e)·regressors(0) + e·regressors(1) — what sysid uses to fit e by linear least squares.
QuadRegressors quad_regressors(const VehicleState& s, const ActuatorCommand& u,
                               float thrust_expo = 1.0f) noexcept;

// ṡ (stored in a VehicleState: pos_ned_m holds ṗ, vel holds v̇, euler holds Euler rates, rates
// holds body angular accelerations). Pitch is clamped to ±89° in the kinematics so the Euler
// singularity cannot produce inf.
VehicleState quad_derivative(const QuadCoefficients& c, const VehicleState& s,
                             const ActuatorCommand& u) noexcept;

// One explicit-Euler step of dt_s; yaw wrapped to (−π, π].
VehicleState quad_step(const QuadCoefficients& c, const VehicleState& s, const ActuatorCommand& u,
                       float dt_s) noexcept;

}  // namespace rvp::core::model
