// Estimator implementation: Mahony-style quaternion attitude filter + per-axis 3-state Kalman
// filters for position/velocity/accel-bias with delayed-GPS compensation (see estimator.hpp).
#include "core/control/estimator.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {
namespace {

constexpr float kG = cm::kGravity_mps2;
constexpr float kAlignTime_s = 3.0f;
constexpr float kAlignMin_s = 0.5f;         // fast alignment always runs at least this long
constexpr float kAlignMaxSpeed_mps = 0.3f;  // GPS ground speed that ends fast alignment
constexpr float kKpAlign = 2.0f, kKpTilt = 0.25f, kKpYaw = 0.25f, kKiGyro = 0.01f;
constexpr float kGyroBiasMax_radps = 0.1f;
constexpr float kStillGyroTol_radps = 0.03f;  // start-up gyro calibration: motion threshold
constexpr float kBiasProcessNoise = 1.0e-4f;  // (m/s/s)^2 per s random walk of the accel bias
constexpr float kRangeNoise_m = 0.05f;
constexpr float kAccelLpfTau_s = 1.0f;  // both sides of the tilt comparison (GPS accel, IMU)

void cross(const float a[3], const float b[3], float out[3]) noexcept {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}
float norm3(const float a[3]) noexcept { return cm::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

void quat_from_euler(float roll, float pitch, float yaw, float q[4]) noexcept {
  float sr, cr, sp, cp, sy, cy;
  cm::sincos(0.5f * roll, &sr, &cr);
  cm::sincos(0.5f * pitch, &sp, &cp);
  cm::sincos(0.5f * yaw, &sy, &cy);
  q[0] = cr * cp * cy + sr * sp * sy;
  q[1] = sr * cp * cy - cr * sp * sy;
  q[2] = cr * sp * cy + sr * cp * sy;
  q[3] = cr * cp * sy - sr * sp * cy;
}

}  // namespace

// ---- per-axis Kalman filter ------------------------------------------------------------------
void Estimator::Axis::predict(float accel, float dt, float q_vel, float q_bias) noexcept {
  const float a = accel - b;
  p += v * dt + 0.5f * a * dt * dt;
  v += a * dt;
  // P = F P F^T + Q, F = [[1, dt, -dt^2/2], [0, 1, -dt], [0, 0, 1]].
  const float h = -0.5f * dt * dt;
  float FP[3][3];
  for (int j = 0; j < 3; ++j) {
    FP[0][j] = P[0][j] + dt * P[1][j] + h * P[2][j];
    FP[1][j] = P[1][j] - dt * P[2][j];
    FP[2][j] = P[2][j];
  }
  for (int i = 0; i < 3; ++i) {
    P[i][0] = FP[i][0] + dt * FP[i][1] + h * FP[i][2];
    P[i][1] = FP[i][1] - dt * FP[i][2];
    P[i][2] = FP[i][2];
  }
  P[1][1] += q_vel * dt;
  P[2][2] += q_bias * dt;
}

float Estimator::Axis::fuse(int k, float meas, float delayed_est, float r_var, float gate_sigma,
                            bool* rejected) noexcept {
  const float innov = meas - delayed_est;
  const float s = P[k][k] + r_var;
  *rejected = false;
  if (gate_sigma > 0.0f && innov * innov > gate_sigma * gate_sigma * s) {
    *rejected = true;
    return innov;
  }
  float K[3];
  for (int i = 0; i < 3; ++i) K[i] = P[i][k] / s;
  p += K[0] * innov;
  v += K[1] * innov;
  b += K[2] * innov;
  float row[3] = {P[k][0], P[k][1], P[k][2]};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P[i][j] -= K[i] * row[j];
  return innov;
}

// ---- estimator -------------------------------------------------------------------------------
Estimator::Estimator() noexcept { reset(); }

void Estimator::reset() noexcept {
  status_ = EstimatorStatus{};
  state_ = VehicleState{};
  for (Axis& a : axis_) a = Axis{};
  for (int i = 0; i < 3; ++i) {
    gyro_bias_radps_[i] = accel_ned_mps2_[i] = gps_accel_ned_mps2_[i] = 0.0f;
    imu_sf_lpf_ned_mps2_[i] = i == 2 ? -kG : 0.0f;
    corr_pos_[i] = corr_vel_[i] = gyro_sum_radps_[i] = 0.0f;
  }
  gyro_samples_ = 0;
  q_[0] = 1.0f; q_[1] = q_[2] = q_[3] = 0.0f;
  history_head_ = history_count_ = 0;
  have_last_gps_ = false;
  gps_reject_s_ = align_s_ = 0.0f;
  last_t_us_ = 0;
  update_dcm_and_euler();
}

void Estimator::end_alignment() noexcept {
  if (align_s_ < kAlignTime_s) align_s_ = kAlignTime_s;
}

void Estimator::initialise(const SensorFrame& f) noexcept {
  const float* a = f.imu.accel_body_mps2;
  const float roll = cm::atan2(-a[1], -a[2]);
  const float pitch = cm::atan2(a[0], cm::sqrt(a[1] * a[1] + a[2] * a[2]));
  float yaw = 0.0f;
  if (sources_.mag) {
    const float* m = f.mag.field_body_ga;
    float sr, cr, sp, cp;
    cm::sincos(roll, &sr, &cr);
    cm::sincos(pitch, &sp, &cp);
    const float mx = m[0] * cp + m[1] * sr * sp + m[2] * cr * sp;
    const float my = m[1] * cr - m[2] * sr;
    if (mx * mx + my * my > 1.0e-6f) yaw = cm::wrap_pi(config_.mag_declination_rad + cm::atan2(-my, mx));
  }
  quat_from_euler(roll, pitch, yaw, q_);
  update_dcm_and_euler();
  const bool gps_ok = sources_.gps && f.gps.has_fix;
  for (int k = 0; k < 3; ++k) {
    axis_[k] = Axis{};
    if (gps_ok) {
      axis_[k].p = f.gps.pos_ned_m[k];
      axis_[k].v = f.gps.vel_ned_mps[k];
      axis_[k].P[0][0] = cm::sq(cm::fmax(f.gps.hacc_m, 0.5f));
      axis_[k].P[1][1] = 0.25f;
    }
  }
  if (sources_.baro) { axis_[2].p = -f.baro.alt_m; axis_[2].P[0][0] = cm::sq(config_.baro_noise_m); }
  status_.initialised = true;
}

void Estimator::update_dcm_and_euler() noexcept {
  const float w = q_[0], x = q_[1], y = q_[2], z = q_[3];
  dcm_[0][0] = 1.0f - 2.0f * (y * y + z * z);
  dcm_[0][1] = 2.0f * (x * y - w * z);
  dcm_[0][2] = 2.0f * (x * z + w * y);
  dcm_[1][0] = 2.0f * (x * y + w * z);
  dcm_[1][1] = 1.0f - 2.0f * (x * x + z * z);
  dcm_[1][2] = 2.0f * (y * z - w * x);
  dcm_[2][0] = 2.0f * (x * z - w * y);
  dcm_[2][1] = 2.0f * (y * z + w * x);
  dcm_[2][2] = 1.0f - 2.0f * (x * x + y * y);
  state_.euler_rad[0] = cm::atan2(dcm_[2][1], dcm_[2][2]);
  state_.euler_rad[1] = cm::asin(-dcm_[2][0]);
  state_.euler_rad[2] = cm::atan2(dcm_[1][0], dcm_[0][0]);
}

void Estimator::accumulate_still_gyro(const float gyro[3]) noexcept {
  // Standing still the mean reading is the bias. Without it the integral term would need tens of
  // seconds in flight, with a proportional tilt/heading error of bias / kp meanwhile. A reading
  // far from the mean so far means the vehicle moved (settling on its legs, rocked by wind): the
  // mean restarts from it, as ArduPilot's start-up gyro calibration retries until it is still.
  bool moved = false;
  for (int i = 0; i < 3; ++i) {
    const float mean = gyro_samples_ > 0 ? gyro_sum_radps_[i] / static_cast<float>(gyro_samples_) : gyro[i];
    moved = moved || cm::fabs(gyro[i] - mean) > kStillGyroTol_radps;
  }
  if (moved) gyro_samples_ = 0;
  for (int i = 0; i < 3; ++i) gyro_sum_radps_[i] = (gyro_samples_ > 0 ? gyro_sum_radps_[i] : 0.0f) + gyro[i];
  ++gyro_samples_;
}

void Estimator::update_attitude(const SensorFrame& f, float dt) noexcept {
  // Fast alignment assumes the vehicle stands still (specific force = gravity): it ends after
  // kAlignTime_s or as soon as GPS shows the vehicle moving, whichever is first. Aligning while
  // driving off would tilt the estimate by the acceleration angle (0.2 rad at 2 m/s/s).
  const bool moving = have_last_gps_ && last_gps_vel_[0] * last_gps_vel_[0] + last_gps_vel_[1] * last_gps_vel_[1] >
                                            kAlignMaxSpeed_mps * kAlignMaxSpeed_mps;
  if (moving && align_s_ > kAlignMin_s) align_s_ = kAlignTime_s;
  const bool aligning = align_s_ < kAlignTime_s;
  align_s_ += dt;
  status_.attitude_aligned = !aligning;
  float err[3] = {0.0f, 0.0f, 0.0f};  // body-frame correction direction
  // Tilt: measured specific force vs. predicted (manoeuvre accel from GPS removed). The GPS side
  // is a finite difference of delayed GPS velocities, low-passed (kAccelLpfTau_s); comparing it
  // with the instantaneous accelerometer would read every change of acceleration (starting,
  // braking, hitting a wall) as a tilt error, which then leaks gravity into the horizontal
  // velocity. So the accelerometer side goes through the same low-pass in the earth frame and is
  // read at the same age (GPS delay + half the difference's span) from the history.
  const float* a = f.imu.accel_body_mps2;
  const float a_norm = norm3(a);
  const float alpha = dt / (dt + kAccelLpfTau_s);
  for (int i = 0; i < 3; ++i) {
    const float a_e = dcm_[i][0] * a[0] + dcm_[i][1] * a[1] + dcm_[i][2] * a[2];
    imu_sf_lpf_ned_mps2_[i] += alpha * (a_e - imu_sf_lpf_ned_mps2_[i]);
  }
  const bool gps_acc = !aligning && sources_.gps && have_last_gps_ && f.t_us - last_gps_t_us_ < 500000u;
  const float kp = aligning ? kKpAlign : kKpTilt;
  if (gps_acc) {
    const HistoryEntry& h = delayed(config_.gps_delay_s + 0.5f * gps_interval_s_);
    const float fe[3] = {gps_accel_ned_mps2_[0], gps_accel_ned_mps2_[1], gps_accel_ned_mps2_[2] - kG};
    const float m_norm = norm3(h.acc), p_norm = norm3(fe);
    if (m_norm > 0.5f * kG && m_norm < 1.5f * kG && p_norm > 1.0e-3f) {
      const float m[3] = {h.acc[0] / m_norm, h.acc[1] / m_norm, h.acc[2] / m_norm};
      const float p[3] = {fe[0] / p_norm, fe[1] / p_norm, fe[2] / p_norm};
      float e_ned[3];
      cross(m, p, e_ned);
      for (int j = 0; j < 3; ++j) {  // to the body frame: R^T e
        err[j] += kp * (dcm_[0][j] * e_ned[0] + dcm_[1][j] * e_ned[1] + dcm_[2][j] * e_ned[2]);
      }
    }
  } else if (a_norm > 0.5f * kG && a_norm < 1.5f * kG) {
    // Aligning (standing still) or no GPS: the instantaneous specific force against gravity.
    float fb[3];
    for (int j = 0; j < 3; ++j) fb[j] = -kG * dcm_[2][j];
    float m[3] = {a[0] / a_norm, a[1] / a_norm, a[2] / a_norm};
    float p[3] = {fb[0] / kG, fb[1] / kG, fb[2] / kG};
    float e[3];
    cross(m, p, e);
    for (int i = 0; i < 3; ++i) err[i] += kp * e[i];
  }
  // Heading: horizontal earth-frame field direction vs. declination.
  if (sources_.mag) {
    const float* mb = f.mag.field_body_ga;
    const float mn = dcm_[0][0] * mb[0] + dcm_[0][1] * mb[1] + dcm_[0][2] * mb[2];
    const float me = dcm_[1][0] * mb[0] + dcm_[1][1] * mb[1] + dcm_[1][2] * mb[2];
    if (mn * mn + me * me > 1.0e-6f) {
      const float yaw_err = cm::wrap_pi(config_.mag_declination_rad - cm::atan2(me, mn));
      const float k = (aligning ? kKpAlign : kKpYaw) * yaw_err;
      for (int i = 0; i < 3; ++i) err[i] += k * dcm_[2][i];  // R^T * (0, 0, k)
    }
  }
  float w[3];
  if (aligning) accumulate_still_gyro(f.imu.gyro_body_radps);
  for (int i = 0; i < 3; ++i) {
    if (aligning) {
      gyro_bias_radps_[i] = gyro_sum_radps_[i] / static_cast<float>(gyro_samples_);
    } else {
      gyro_bias_radps_[i] -= kKiGyro * err[i] * dt;
    }
    gyro_bias_radps_[i] = cm::constrain(gyro_bias_radps_[i], -kGyroBiasMax_radps, kGyroBiasMax_radps);
    state_.rates_body_radps[i] = f.imu.gyro_body_radps[i] - gyro_bias_radps_[i];
    w[i] = state_.rates_body_radps[i] + err[i];
  }
  const float qw = q_[0], qx = q_[1], qy = q_[2], qz = q_[3];
  const float h = 0.5f * dt;
  q_[0] += h * (-qx * w[0] - qy * w[1] - qz * w[2]);
  q_[1] += h * (qw * w[0] + qy * w[2] - qz * w[1]);
  q_[2] += h * (qw * w[1] - qx * w[2] + qz * w[0]);
  q_[3] += h * (qw * w[2] + qx * w[1] - qy * w[0]);
  const float n = cm::sqrt(q_[0] * q_[0] + q_[1] * q_[1] + q_[2] * q_[2] + q_[3] * q_[3]);
  for (float& c : q_) c /= n;
  update_dcm_and_euler();
}

void Estimator::predict_position(const SensorFrame& f, float dt) noexcept {
  const float* a = f.imu.accel_body_mps2;
  for (int i = 0; i < 3; ++i) {
    accel_ned_mps2_[i] = dcm_[i][0] * a[0] + dcm_[i][1] * a[1] + dcm_[i][2] * a[2];
  }
  accel_ned_mps2_[2] += kG;
  const float q_vel = cm::sq(config_.accel_noise_mps2);
  for (int k = 0; k < 3; ++k) {
    axis_[k].predict(accel_ned_mps2_[k], dt, q_vel, kBiasProcessNoise);
    accel_ned_mps2_[k] -= axis_[k].b;
  }
}

void Estimator::push_history() noexcept {
  HistoryEntry& h = history_[history_head_];
  for (int k = 0; k < 3; ++k) {  // stored without the corrections applied so far
    h.pos[k] = axis_[k].p - corr_pos_[k];
    h.vel[k] = axis_[k].v - corr_vel_[k];
    h.acc[k] = imu_sf_lpf_ned_mps2_[k];
  }
  history_head_ = (history_head_ + 1) % kHistory;
  if (history_count_ < kHistory) ++history_count_;
}

const Estimator::HistoryEntry& Estimator::delayed(float delay_s) const noexcept {
  int back = static_cast<int>(delay_s / dt_s_ + 0.5f);
  if (back > history_count_ - 1) back = history_count_ - 1;
  if (back < 0) back = 0;
  const int idx = (history_head_ - 1 - back + 2 * kHistory) % kHistory;
  return history_[idx];
}

void Estimator::fuse_gps(const SensorFrame& f, float /*dt*/) noexcept {
  const GpsSample& g = f.gps;
  // Manoeuvre acceleration from GPS velocity differences (for the tilt reference).
  if (have_last_gps_ && f.t_us > last_gps_t_us_) {
    const float dtg = static_cast<float>(f.t_us - last_gps_t_us_) * 1.0e-6f;
    const float alpha = dtg / (dtg + kAccelLpfTau_s);  // GPS velocity noise must not tilt us
    gps_interval_s_ = dtg;
    for (int k = 0; k < 3; ++k) {
      const float acc = cm::constrain((g.vel_ned_mps[k] - last_gps_vel_[k]) / dtg, -20.0f, 20.0f);
      gps_accel_ned_mps2_[k] += alpha * (acc - gps_accel_ned_mps2_[k]);
    }
  }
  const float dt_since = have_last_gps_ ? static_cast<float>(f.t_us - last_gps_t_us_) * 1.0e-6f : 0.0f;
  for (int k = 0; k < 3; ++k) last_gps_vel_[k] = g.vel_ned_mps[k];
  last_gps_t_us_ = f.t_us;
  have_last_gps_ = true;

  const HistoryEntry& h = delayed(config_.gps_delay_s);
  float dpos[3], dvel[3];
  for (int k = 0; k < 3; ++k) {
    dpos[k] = h.pos[k] + corr_pos_[k];
    dvel[k] = h.vel[k] + corr_vel_[k];
  }
  const float r_pos = cm::sq(cm::fmax(g.hacc_m, 0.3f));
  const float r_vel = cm::sq(config_.gps_vel_noise_mps);
  // Horizontal position gate on the combined normalised innovation.
  float ratio = 0.0f;
  for (int k = 0; k < 2; ++k) {
    status_.gps_pos_innov_ned_m[k] = g.pos_ned_m[k] - dpos[k];
    ratio += cm::sq(status_.gps_pos_innov_ned_m[k]) / (axis_[k].P[0][0] + r_pos);
  }
  status_.gps_pos_innov_ned_m[2] = g.pos_ned_m[2] - dpos[2];
  const float gate = config_.pos_gate_sigma;
  const bool reject = 0.5f * ratio > gate * gate;
  status_.gps_glitch = reject;
  if (reject) {
    ++status_.gps_rejected;
    gps_reject_s_ += dt_since;
    if (gps_reject_s_ >= config_.gps_reset_timeout_s) {
      for (int k = 0; k < 2; ++k) {
        const float shift = status_.gps_pos_innov_ned_m[k];
        axis_[k].p += shift;
        corr_pos_[k] += shift;
        axis_[k].P[0][0] = r_pos;
      }
      ++status_.gps_resets;
      gps_reject_s_ = 0.0f;
      status_.gps_glitch = false;
    }
  } else {
    gps_reject_s_ = 0.0f;
    ++status_.gps_fused;
  }
  bool rej = false;
  for (int k = 0; k < 3; ++k) {
    const bool fuse_pos = k < 2 ? !reject : !sources_.baro;
    const float before_p = axis_[k].p, before_v = axis_[k].v;
    if (fuse_pos) {
      const float r = k < 2 ? r_pos : 4.0f * r_pos;
      axis_[k].fuse(0, g.pos_ned_m[k], dpos[k], r, k < 2 ? 0.0f : config_.hgt_gate_sigma, &rej);
    }
    if (!reject) {
      axis_[k].fuse(1, g.vel_ned_mps[k], dvel[k] + (axis_[k].v - before_v), r_vel,
                    config_.vel_gate_sigma, &rej);
    }
    corr_pos_[k] += axis_[k].p - before_p;
    corr_vel_[k] += axis_[k].v - before_v;
  }
}

void Estimator::fuse_height(const SensorFrame& f) noexcept {
  bool rej = false;
  Axis& z = axis_[2];
  if (sources_.baro && f.baro.fresh) {
    const float before_p = z.p, before_v = z.v;
    status_.baro_innov_m = z.fuse(0, -f.baro.alt_m, z.p, cm::sq(config_.baro_noise_m),
                                  config_.hgt_gate_sigma, &rej);
    corr_pos_[2] += z.p - before_p;
    corr_vel_[2] += z.v - before_v;
  }
  if (sources_.rangefinder && f.range.fresh && f.range.healthy && dcm_[2][2] > 0.87f &&
      f.range.dist_m < config_.range_max_use_m) {
    const float before_p = z.p, before_v = z.v;
    z.fuse(0, -f.range.dist_m * dcm_[2][2], z.p, cm::sq(kRangeNoise_m), config_.hgt_gate_sigma, &rej);
    corr_pos_[2] += z.p - before_p;
    corr_vel_[2] += z.v - before_v;
  }
}

SensorFrame Estimator::calibrated(const SensorFrame& raw) const noexcept {
  SensorFrame f = raw;
  for (int i = 0; i < 3; ++i) {
    f.imu.accel_body_mps2[i] = raw.imu.accel_body_mps2[i] - config_.accel_offset_mps2[i];
    f.mag.field_body_ga[i] = raw.mag.field_body_ga[i] + config_.mag_offset_ga[i];
  }
  return f;
}

void Estimator::update(const SensorFrame& raw, float nominal_dt_s) noexcept {
  const SensorFrame frame = calibrated(raw);
  float dt = nominal_dt_s;
  if (status_.initialised && frame.t_us > last_t_us_) {
    dt = cm::constrain(static_cast<float>(frame.t_us - last_t_us_) * 1.0e-6f, 1.0e-4f, 0.1f);
  }
  dt_s_ = dt;
  last_t_us_ = frame.t_us;
  if (!status_.initialised) {
    initialise(frame);
  } else {
    update_attitude(frame, dt);
    predict_position(frame, dt);
  }
  push_history();
  if (sources_.gps && frame.gps.fresh && frame.gps.has_fix) fuse_gps(frame, dt);
  fuse_height(frame);
  for (int k = 0; k < 3; ++k) {
    state_.pos_ned_m[k] = axis_[k].p;
    state_.vel_ned_mps[k] = axis_[k].v;
  }
}

}  // namespace rvp::core
