// AttitudeControl implementation (see attitude_control.hpp).
#include "core/control/attitude_control.hpp"

#include "core/control/math_shim.hpp"
#include "core/control/position_control.hpp"

namespace rvp::core {
namespace {

constexpr float kCdegToRad = 0.01f * cm::kDegToRad;

void quat_from_euler(const float e[3], float q[4]) noexcept {
  float sr, cr, sp, cp, sy, cy;
  cm::sincos(0.5f * e[0], &sr, &cr);
  cm::sincos(0.5f * e[1], &sp, &cp);
  cm::sincos(0.5f * e[2], &sy, &cy);
  q[0] = cr * cp * cy + sr * sp * sy;
  q[1] = sr * cp * cy - cr * sp * sy;
  q[2] = cr * sp * cy + sr * cp * sy;
  q[3] = cr * cp * sy - sr * sp * cy;
}

// Body rates from Euler angles and their rates (ZYX).
void euler_rate_to_body(const float e[3], const float de[3], float out[3]) noexcept {
  float sr, cr, sp, cp;
  cm::sincos(e[0], &sr, &cr);
  cm::sincos(e[1], &sp, &cp);
  out[0] = de[0] - sp * de[2];
  out[1] = cr * de[1] + sr * cp * de[2];
  out[2] = -sr * de[1] + cr * cp * de[2];
}

PidGains rate_gains(const ParamTable& t, ParamId p, ParamId i, ParamId d, ParamId ff, ParamId imax,
                    float filt_t, float filt_e, float filt_d) noexcept {
  PidGains g;
  g.p = t.get(p);
  g.i = t.get(i);
  g.d = t.get(d);
  g.ff = t.get(ff);
  g.imax = t.get(imax);
  g.filt_t_hz = filt_t;
  g.filt_e_hz = filt_e;
  g.filt_d_hz = filt_d;
  return g;
}

}  // namespace

void AttitudeControl::load_params(const ParamTable& t) noexcept {
  using P = ParamId;
  rate_pid_[0].set_gains(rate_gains(t, P::ATC_RAT_RLL_P, P::ATC_RAT_RLL_I, P::ATC_RAT_RLL_D,
                                    P::ATC_RAT_RLL_FF, P::ATC_RAT_RLL_IMAX, t.get(P::ATC_RAT_RLL_FLTT),
                                    0.0f, t.get(P::ATC_RAT_RLL_FLTD)));
  rate_pid_[1].set_gains(rate_gains(t, P::ATC_RAT_PIT_P, P::ATC_RAT_PIT_I, P::ATC_RAT_PIT_D,
                                    P::ATC_RAT_PIT_FF, P::ATC_RAT_PIT_IMAX, t.get(P::ATC_RAT_PIT_FLTT),
                                    0.0f, t.get(P::ATC_RAT_PIT_FLTD)));
  rate_pid_[2].set_gains(rate_gains(t, P::ATC_RAT_YAW_P, P::ATC_RAT_YAW_I, P::ATC_RAT_YAW_D,
                                    P::ATC_RAT_YAW_FF, P::ATC_RAT_YAW_IMAX, 20.0f,
                                    t.get(P::ATC_RAT_YAW_FLTE), 0.0f));
  ang_p_[0] = t.get(P::ATC_ANG_RLL_P);
  ang_p_[1] = t.get(P::ATC_ANG_PIT_P);
  ang_p_[2] = t.get(P::ATC_ANG_YAW_P);
  accel_max_[0] = t.get(P::ATC_ACCEL_R_MAX) * kCdegToRad;
  accel_max_[1] = t.get(P::ATC_ACCEL_P_MAX) * kCdegToRad;
  accel_max_[2] = t.get(P::ATC_ACCEL_Y_MAX) * kCdegToRad;
  input_tc_s_ = t.get(P::ATC_INPUT_TC);
  slew_yaw_radps_ = t.get(P::ATC_SLEW_YAW) * kCdegToRad;
  rate_ff_ = t.get(P::ATC_RATE_FF_ENAB) > 0.5f;
}

void AttitudeControl::reset(const VehicleState& s) noexcept {
  for (int i = 0; i < 3; ++i) {
    target_euler_[i] = s.euler_rad[i];
    target_euler_rate_[i] = 0.0f;
    rate_target_[i] = 0.0f;
    rate_pid_[i].reset();
  }
  thrust_error_angle_ = 0.0f;
}

void AttitudeControl::reset_rate_i() noexcept {
  for (Pid& p : rate_pid_) p.reset_i();
}

void AttitudeControl::relax(const VehicleState& s, float dt_s) noexcept {
  for (int i = 0; i < 3; ++i) {
    target_euler_[i] = s.euler_rad[i];
    target_euler_rate_[i] = 0.0f;
    rate_pid_[i].relax_i(dt_s, 0.5f);
  }
}

float AttitudeControl::shape_axis(float error_rad, float accel_max, float prev_rate,
                                  float dt_s) const noexcept {
  const float p = 1.0f / cm::fmax(input_tc_s_, 0.01f);
  float rate = sqrt_controller(error_rad, p, accel_max, dt_s);
  if (accel_max > 0.0f) {
    const float dv = accel_max * dt_s;
    rate = cm::constrain(rate, prev_rate - dv, prev_rate + dv);
  }
  return rate;
}

void AttitudeControl::input_euler(float roll_rad, float pitch_rad, float yaw_rad,
                                  const VehicleState& s, float dt_s) noexcept {
  const float desired[2] = {roll_rad, pitch_rad};
  for (int i = 0; i < 2; ++i) {
    if (rate_ff_) {
      target_euler_rate_[i] = shape_axis(desired[i] - target_euler_[i], accel_max_[i],
                                         target_euler_rate_[i], dt_s);
      target_euler_[i] += target_euler_rate_[i] * dt_s;
    } else {
      target_euler_[i] = desired[i];
      target_euler_rate_[i] = 0.0f;
    }
  }
  float yaw_rate = shape_axis(cm::wrap_pi(yaw_rad - target_euler_[2]), accel_max_[2],
                              target_euler_rate_[2], dt_s);
  yaw_rate = cm::constrain(yaw_rate, -slew_yaw_radps_, slew_yaw_radps_);
  if (!rate_ff_) yaw_rate = cm::constrain(yaw_rad - target_euler_[2], -slew_yaw_radps_ * dt_s,
                                          slew_yaw_radps_ * dt_s) / dt_s;
  target_euler_rate_[2] = yaw_rate;
  target_euler_[2] = cm::wrap_pi(target_euler_[2] + yaw_rate * dt_s);

  // Attitude error in the body frame: q_err = conj(q_meas) * q_target.
  float qt[4], qm[4];
  quat_from_euler(target_euler_, qt);
  quat_from_euler(s.euler_rad, qm);
  float e[4];
  e[0] = qm[0] * qt[0] + qm[1] * qt[1] + qm[2] * qt[2] + qm[3] * qt[3];
  e[1] = qm[0] * qt[1] - qm[1] * qt[0] - qm[2] * qt[3] + qm[3] * qt[2];
  e[2] = qm[0] * qt[2] + qm[1] * qt[3] - qm[2] * qt[0] - qm[3] * qt[1];
  e[3] = qm[0] * qt[3] - qm[1] * qt[2] + qm[2] * qt[1] - qm[3] * qt[0];
  if (e[0] < 0.0f) for (float& c : e) c = -c;
  const float vn = cm::sqrt(e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
  float rot[3] = {0.0f, 0.0f, 0.0f};
  if (vn > 1.0e-9f) {
    const float angle = 2.0f * cm::atan2(vn, e[0]);
    for (int i = 0; i < 3; ++i) rot[i] = e[i + 1] * (angle / vn);
  }
  const float cos_thrust_err = 1.0f - 2.0f * (e[1] * e[1] + e[2] * e[2]);
  thrust_error_angle_ = cm::acos(cos_thrust_err);

  float ff[3] = {0.0f, 0.0f, 0.0f};
  if (rate_ff_) euler_rate_to_body(target_euler_, target_euler_rate_, ff);
  for (int i = 0; i < 3; ++i) {
    rate_target_[i] = sqrt_controller(rot[i], ang_p_[i], accel_max_[i], 0.0f) + ff[i];
  }
}

Torques AttitudeControl::rate_controller(const VehicleState& s, const MixerLimits& limits,
                                         float dt_s) noexcept {
  Torques t;
  t.roll = rate_pid_[0].update(rate_target_[0], s.rates_body_radps[0], dt_s, limits.roll_pitch,
                               limits.roll_pitch);
  t.pitch = rate_pid_[1].update(rate_target_[1], s.rates_body_radps[1], dt_s, limits.roll_pitch,
                                limits.roll_pitch);
  t.yaw = rate_pid_[2].update(rate_target_[2], s.rates_body_radps[2], dt_s, limits.yaw, limits.yaw);
  t.roll = cm::constrain(t.roll, -1.0f, 1.0f);
  t.pitch = cm::constrain(t.pitch, -1.0f, 1.0f);
  t.yaw = cm::constrain(t.yaw, -1.0f, 1.0f);
  return t;
}

}  // namespace rvp::core
