// PositionControl implementation (see position_control.hpp). Internal units cm, cm/s, cm/s/s
// because the ArduPilot gains (PSC_*) are defined in them.
#include "core/control/position_control.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {
namespace {

constexpr float kGravity_cmss = cm::kGravity_mps2 * 100.0f;
constexpr float kAccelZ_cmss = 250.0f;  // AC_PosControl's default vertical acceleration limit
// AC_AttitudeControl_Multi: the altitude-hold lean limit keeps 20 % of full thrust for climbing,
// and never drops below 10 deg so that the vehicle can still be steered.
constexpr float kLeanLimitThrottleMax = 0.8f;
constexpr float kLeanLimitMin_rad = 10.0f * cm::kDegToRad;

}  // namespace

float sqrt_controller(float error, float p, float accel_max, float dt_s) noexcept {
  float out;
  if (accel_max <= 0.0f) {
    out = error * p;
  } else if (p <= 0.0f) {
    out = error > 0.0f ? cm::sqrt(2.0f * accel_max * error) : -cm::sqrt(-2.0f * accel_max * error);
  } else {
    const float linear_dist = accel_max / (p * p);
    if (error > linear_dist) {
      out = cm::sqrt(2.0f * accel_max * (error - 0.5f * linear_dist));
    } else if (error < -linear_dist) {
      out = -cm::sqrt(2.0f * accel_max * (-error - 0.5f * linear_dist));
    } else {
      out = error * p;
    }
  }
  if (dt_s > 0.0f) {  // never ask for more than closes the error in one step
    const float lim = cm::fabs(error) / dt_s;
    out = cm::constrain(out, -lim, lim);
  }
  return out;
}

void PositionControl::load_params(const ParamTable& t) noexcept {
  using P = ParamId;
  PidGains v;
  v.p = t.get(P::PSC_VELXY_P);
  v.i = t.get(P::PSC_VELXY_I);
  v.d = t.get(P::PSC_VELXY_D);
  v.imax = t.get(P::PSC_VELXY_IMAX);
  v.filt_e_hz = t.get(P::PSC_VELXY_FILT);
  v.filt_d_hz = t.get(P::PSC_VELXY_D_FILT);
  vel_pid_[0].set_gains(v);
  vel_pid_[1].set_gains(v);
  PidGains a;
  a.p = t.get(P::PSC_ACCZ_P);
  a.i = t.get(P::PSC_ACCZ_I);
  a.d = t.get(P::PSC_ACCZ_D);
  a.imax = t.get(P::PSC_ACCZ_IMAX);
  a.filt_e_hz = t.get(P::PSC_ACCZ_FILT);
  a.filt_d_hz = t.get(P::PSC_ACCZ_FILT);
  accz_pid_.set_gains(a);
  pos_xy_p_ = t.get(P::PSC_POSXY_P);
  pos_z_p_ = t.get(P::PSC_POSZ_P);
  vel_z_p_ = t.get(P::PSC_VELZ_P);
  accel_xy_cmss_ = t.get(P::WPNAV_ACCEL);
  accel_z_cmss_ = kAccelZ_cmss;
  speed_up_cms_ = t.get(P::WPNAV_SPEED_UP);
  speed_dn_cms_ = t.get(P::WPNAV_SPEED_DN);
  angle_max_rad_ = t.get(P::ANGLE_MAX) * 0.01f * cm::kDegToRad;
  lean_lim_tc_s_ = t.get(P::ATC_ANG_LIM_TC);
}

float PositionControl::lean_limit_rad() const noexcept {
  return cm::fmin(angle_max_rad_, cm::fmax(althold_lean_max_rad_, kLeanLimitMin_rad));
}

void PositionControl::reset(float i_z_throttle) noexcept {
  vel_pid_[0].reset();
  vel_pid_[1].reset();
  accz_pid_.reset();
  accz_pid_.set_i(i_z_throttle * 1000.0f);
  accz_meas_lpf_.clear();
  althold_lean_max_rad_ = 0.5f * cm::kPi;
}

void PositionControl::relax(float dt_s) noexcept {
  vel_pid_[0].relax_i(dt_s, 0.5f);
  vel_pid_[1].relax_i(dt_s, 0.5f);
  accz_pid_.relax_i(dt_s, 0.5f);
}

PositionOutput PositionControl::update(const float pos_t[3], const float vel_ff[3],
                                       const float accel_ff[3], const Estimator& est,
                                       const MixerLimits& limits, float hover, float dt_s) noexcept {
  const VehicleState& s = est.state();
  PositionOutput out;
  // ---- horizontal: position -> velocity -> acceleration --------------------------------------
  const float ex = (pos_t[0] - s.pos_ned_m[0]) * 100.0f;
  const float ey = (pos_t[1] - s.pos_ned_m[1]) * 100.0f;
  const float elen = cm::sqrt(ex * ex + ey * ey);
  float vcorr = sqrt_controller(elen, pos_xy_p_, accel_xy_cmss_, dt_s);
  const float vt[2] = {vel_ff[0] * 100.0f + (elen > 1.0e-3f ? vcorr * ex / elen : 0.0f),
                       vel_ff[1] * 100.0f + (elen > 1.0e-3f ? vcorr * ey / elen : 0.0f)};
  const bool lean_limited = limits.roll_pitch || last_lean_limited_;
  float acc[2];
  for (int k = 0; k < 2; ++k) {
    acc[k] = vel_pid_[k].update(vt[k], s.vel_ned_mps[k] * 100.0f, dt_s, lean_limited, lean_limited) +
             accel_ff[k] * 100.0f;
    out.vel_target_ned_mps[k] = vt[k] * 0.01f;
  }
  const float lean_max = lean_limit_rad();
  const float acc_max = kGravity_cmss * cm::sin(lean_max) / cm::cos(lean_max);
  const float alen = cm::sqrt(acc[0] * acc[0] + acc[1] * acc[1]);
  last_lean_limited_ = alen > acc_max;
  if (last_lean_limited_) {
    acc[0] *= acc_max / alen;
    acc[1] *= acc_max / alen;
  }
  // ---- lean angles in the heading frame --------------------------------------------------------
  float sy, cy;
  cm::sincos(s.euler_rad[2], &sy, &cy);
  const float fwd = acc[0] * cy + acc[1] * sy;
  const float right = -acc[0] * sy + acc[1] * cy;
  out.pitch_rad = cm::atan(-fwd / kGravity_cmss);
  out.roll_rad = cm::atan(right * cm::cos(out.pitch_rad) / kGravity_cmss);
  const float lean = cm::sqrt(out.roll_rad * out.roll_rad + out.pitch_rad * out.pitch_rad);
  if (lean > lean_max) {
    out.roll_rad *= lean_max / lean;
    out.pitch_rad *= lean_max / lean;
  }
  // ---- vertical: altitude -> climb rate -> acceleration -> throttle ---------------------------
  const float err_up = (s.pos_ned_m[2] - pos_t[2]) * 100.0f;
  const float ff_up = -vel_ff[2] * 100.0f;
  float vel_up_t = sqrt_controller(err_up, pos_z_p_, accel_z_cmss_, dt_s) + ff_up;
  vel_up_t = cm::constrain(vel_up_t, -cm::fmax(speed_dn_cms_, -ff_up), cm::fmax(speed_up_cms_, ff_up));
  const float vel_up = -s.vel_ned_mps[2] * 100.0f;
  const float acc_up_t = vel_z_p_ * (vel_up_t - vel_up) - accel_ff[2] * 100.0f;
  const float acc_up_meas = -est.accel_ned_mps2()[2] * 100.0f;
  const float thr_pid = accz_pid_.update(acc_up_t, acc_up_meas, dt_s, limits.throttle_upper,
                                         limits.throttle_lower);
  const float throttle_in = thr_pid * 0.001f + hover;  // before the angle boost, as ArduCopter
  const float lim_target = cm::acos(cm::constrain(throttle_in / kLeanLimitThrottleMax, 0.0f, 1.0f));
  althold_lean_max_rad_ += (dt_s / (dt_s + lean_lim_tc_s_)) * (lim_target - althold_lean_max_rad_);
  const float cos_tilt = cm::fmax(est.dcm()[2][2], 0.5f);
  out.throttle = cm::constrain(throttle_in / cos_tilt, 0.0f, 1.0f);
  out.vel_target_ned_mps[2] = -vel_up_t * 0.01f;
  out.accel_target_ned_mps2[0] = acc[0] * 0.01f;
  out.accel_target_ned_mps2[1] = acc[1] * 0.01f;
  out.accel_target_ned_mps2[2] = -acc_up_t * 0.01f;
  return out;
}

}  // namespace rvp::core
