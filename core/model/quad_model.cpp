#include "core/model/quad_model.hpp"

#include "core/math/basic.hpp"
#include "core/math/trig.hpp"

namespace rvp::core::model {
namespace {

constexpr float kMaxPitchRad = 89.0f * math::kDegToRad;

struct EulerTrig {
  float sr, cr, sp, cp, sy, cy;
};

EulerTrig euler_trig(const VehicleState& s) noexcept {
  const math::SinCos roll = math::sincos(s.euler_rad[0]);
  const math::SinCos pitch = math::sincos(math::constrain(s.euler_rad[1], -kMaxPitchRad, kMaxPitchRad));
  const math::SinCos yaw = math::sincos(s.euler_rad[2]);
  return {roll.sin, roll.cos, pitch.sin, pitch.cos, yaw.sin, yaw.cos};
}

}  // namespace

std::array<float, QuadCoefficients::kCount> QuadCoefficients::to_array() const noexcept {
  return {thrust_mps2,        drag_xy_per_s,    drag_z_per_s,          roll_accel_radps2,
          pitch_accel_radps2, yaw_accel_radps2, rate_damping_rp_per_s, rate_damping_y_per_s,
          thrust_expo,        motor_lag_s};
}

QuadCoefficients QuadCoefficients::from_array(const std::array<float, kCount>& a) noexcept {
  QuadCoefficients c;
  c.thrust_mps2 = a[0];
  c.drag_xy_per_s = a[1];
  c.drag_z_per_s = a[2];
  c.roll_accel_radps2 = a[3];
  c.pitch_accel_radps2 = a[4];
  c.yaw_accel_radps2 = a[5];
  c.rate_damping_rp_per_s = a[6];
  c.rate_damping_y_per_s = a[7];
  c.thrust_expo = a[8];
  c.motor_lag_s = a[9];
  return c;
}

namespace {

// The regressors from the attitude's sines and cosines already computed (quad_derivative needs
// them too: one euler_trig per derivative, not two — the same values, so bit-identical).
QuadRegressors regressors_from_trig(const EulerTrig& t, const ActuatorCommand& u, float thrust_expo) noexcept {
  float sum_sq = 0.0f;
  QuadRegressors r{};
  for (int i = 0; i < 4; ++i) {
    const float m = math::constrain(u.motor[i], 0.0f, 1.0f);
    // (1 − e)·m + e·m²: exactly m² for e = 1 (0·m is +0), so the square-law model is unchanged.
    const float m2 = (1.0f - thrust_expo) * m + thrust_expo * (m * m);
    sum_sq += m2;
    r.sum_roll += kQuadRollFactor[i] * m2;
    r.sum_pitch += kQuadPitchFactor[i] * m2;
    r.sum_yaw += kQuadYawFactor[i] * m2;
  }
  // Third column of the body-to-NED rotation (ZYX): where the body z axis points in NED.
  const float bz_n = t.cy * t.sp * t.cr + t.sy * t.sr;
  const float bz_e = t.sy * t.sp * t.cr - t.cy * t.sr;
  const float bz_d = t.cp * t.cr;
  // Thrust acts along −body z.
  r.thrust_ned[0] = -bz_n * sum_sq;
  r.thrust_ned[1] = -bz_e * sum_sq;
  r.thrust_ned[2] = -bz_d * sum_sq;
  return r;
}

}  // namespace

QuadRegressors quad_regressors(const VehicleState& s, const ActuatorCommand& u,
                               float thrust_expo) noexcept {
  return regressors_from_trig(euler_trig(s), u, thrust_expo);
}

VehicleState quad_derivative(const QuadCoefficients& c, const VehicleState& s,
                             const ActuatorCommand& u) noexcept {
  const EulerTrig t = euler_trig(s);
  const QuadRegressors r = regressors_from_trig(t, u, c.thrust_expo);
  VehicleState d{};
  for (int i = 0; i < 3; ++i) d.pos_ned_m[i] = s.vel_ned_mps[i];
  d.vel_ned_mps[0] = c.thrust_mps2 * r.thrust_ned[0] - c.drag_xy_per_s * s.vel_ned_mps[0];
  d.vel_ned_mps[1] = c.thrust_mps2 * r.thrust_ned[1] - c.drag_xy_per_s * s.vel_ned_mps[1];
  d.vel_ned_mps[2] = kGravityMps2 + c.thrust_mps2 * r.thrust_ned[2] - c.drag_z_per_s * s.vel_ned_mps[2];

  const float p = s.rates_body_radps[0], q = s.rates_body_radps[1], rr = s.rates_body_radps[2];
  const float tan_p = t.sp / t.cp;
  const float q_s_r_c = q * t.sr + rr * t.cr;
  d.euler_rad[0] = p + q_s_r_c * tan_p;
  d.euler_rad[1] = q * t.cr - rr * t.sr;
  d.euler_rad[2] = q_s_r_c / t.cp;

  d.rates_body_radps[0] = c.roll_accel_radps2 * r.sum_roll - c.rate_damping_rp_per_s * p;
  d.rates_body_radps[1] = c.pitch_accel_radps2 * r.sum_pitch - c.rate_damping_rp_per_s * q;
  d.rates_body_radps[2] = c.yaw_accel_radps2 * r.sum_yaw - c.rate_damping_y_per_s * rr;
  return d;
}

VehicleState quad_step(const QuadCoefficients& c, const VehicleState& s, const ActuatorCommand& u,
                       float dt_s) noexcept {
  const VehicleState d = quad_derivative(c, s, u);
  VehicleState n{};
  for (int i = 0; i < 3; ++i) {
    n.pos_ned_m[i] = s.pos_ned_m[i] + dt_s * d.pos_ned_m[i];
    n.vel_ned_mps[i] = s.vel_ned_mps[i] + dt_s * d.vel_ned_mps[i];
    n.euler_rad[i] = s.euler_rad[i] + dt_s * d.euler_rad[i];
    n.rates_body_radps[i] = s.rates_body_radps[i] + dt_s * d.rates_body_radps[i];
  }
  n.euler_rad[2] = math::wrap_pi(n.euler_rad[2]);
  return n;
}

}  // namespace rvp::core::model
