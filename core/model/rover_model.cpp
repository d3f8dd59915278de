#include "core/model/rover_model.hpp"

#include "core/math/basic.hpp"
#include "core/math/trig.hpp"

namespace rvp::core::model {

std::array<float, RoverCoefficients::kCount> RoverCoefficients::to_array() const noexcept {
  return {throttle_accel_mps2, drag_per_s,       lateral_damping_per_s,    steer_yaw_accel_radps2,
          yaw_damping_mps2,    understeer_damping_per_m, damping_fade_m3ps2, throttle_lag_s, steer_lag_s};
}

RoverCoefficients RoverCoefficients::from_array(const std::array<float, kCount>& a) noexcept {
  RoverCoefficients c;
  c.throttle_accel_mps2 = a[0];
  c.drag_per_s = a[1];
  c.lateral_damping_per_s = a[2];
  c.steer_yaw_accel_radps2 = a[3];
  c.yaw_damping_mps2 = a[4];
  c.understeer_damping_per_m = a[5];
  c.damping_fade_m3ps2 = a[6];
  c.throttle_lag_s = a[7];
  c.steer_lag_s = a[8];
  return c;
}

RoverBodyVelocity rover_body_velocity(const VehicleState& s) noexcept {
  const math::SinCos yaw = math::sincos(s.euler_rad[2]);
  const float sy = yaw.sin, cy = yaw.cos;
  const float vn = s.vel_ned_mps[0], ve = s.vel_ned_mps[1];
  return {vn * cy + ve * sy, ve * cy - vn * sy};
}

float rover_speed_bar(float forward_mps) noexcept {
  return math::sqrt(forward_mps * forward_mps + kRoverModelMinSpeed_mps * kRoverModelMinSpeed_mps);
}

float rover_yaw_accel(const RoverCoefficients& c, float forward_mps, float steering, float r_radps) noexcept {
  const float speed = math::fabs(forward_mps);
  const float v_bar = rover_speed_bar(forward_mps);
  const float kappa = r_radps / v_bar;
  // The fade's κ² is held at c_r / (3·|c_s|), where the cubic's slope cancels the damping's: beyond
  // it the term grows only linearly, so it can neither turn the damping into excitation nor make
  // it stiffer than 4/3·c_r (a skidding or spinning rover has any κ).
  const float fade_abs = math::fabs(c.damping_fade_m3ps2);
  float kappa_sq = kappa * kappa;
  if (3.0f * fade_abs * kappa_sq > c.yaw_damping_mps2) kappa_sq = c.yaw_damping_mps2 / (3.0f * fade_abs);
  if (kappa_sq < 0.0f) kappa_sq = 0.0f;  // c_r < 0: no fade
  return (c.steer_yaw_accel_radps2 * forward_mps * steering - c.yaw_damping_mps2 * r_radps) / v_bar -
         c.understeer_damping_per_m * speed * r_radps + c.damping_fade_m3ps2 * kappa * kappa_sq;
}

VehicleState rover_derivative(const RoverCoefficients& c, const VehicleState& s,
                              const ActuatorCommand& u) noexcept {
  const math::SinCos yaw = math::sincos(s.euler_rad[2]);
  const float sy = yaw.sin, cy = yaw.cos;
  const RoverBodyVelocity b = rover_body_velocity(s);
  const float throttle = math::constrain(u.motor[0], -1.0f, 1.0f);
  const float steering = math::constrain(u.motor[1], -1.0f, 1.0f);
  const float r = s.rates_body_radps[2];

  const float acc_f = c.throttle_accel_mps2 * throttle - c.drag_per_s * b.forward_mps;
  const float acc_l = -c.lateral_damping_per_s * b.lateral_mps;

  VehicleState d{};
  d.pos_ned_m[0] = s.vel_ned_mps[0];
  d.pos_ned_m[1] = s.vel_ned_mps[1];
  // v_ned = R(ψ)·v_body  ⇒  v̇_ned = R(ψ)·v̇_body + ψ̇·R'(ψ)·v_body
  d.vel_ned_mps[0] = acc_f * cy - acc_l * sy - r * (b.forward_mps * sy + b.lateral_mps * cy);
  d.vel_ned_mps[1] = acc_f * sy + acc_l * cy + r * (b.forward_mps * cy - b.lateral_mps * sy);
  d.euler_rad[2] = r;
  d.rates_body_radps[2] = rover_yaw_accel(c, b.forward_mps, steering, r);
  return d;
}

VehicleState rover_step(const RoverCoefficients& c, const VehicleState& s, const ActuatorCommand& u,
                        float dt_s) noexcept {
  const VehicleState d = rover_derivative(c, s, u);
  VehicleState n{};
  n.pos_ned_m[0] = s.pos_ned_m[0] + dt_s * d.pos_ned_m[0];
  n.pos_ned_m[1] = s.pos_ned_m[1] + dt_s * d.pos_ned_m[1];
  n.vel_ned_mps[0] = s.vel_ned_mps[0] + dt_s * d.vel_ned_mps[0];
  n.vel_ned_mps[1] = s.vel_ned_mps[1] + dt_s * d.vel_ned_mps[1];
  n.euler_rad[2] = math::wrap_pi(s.euler_rad[2] + dt_s * d.euler_rad[2]);
  n.rates_body_radps[2] = s.rates_body_radps[2] + dt_s * d.rates_body_radps[2];
  return n;
}

}  // namespace rvp::core::model
