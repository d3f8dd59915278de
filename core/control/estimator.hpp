// Estimator: the navigation filter shared by the copter and the rover. Fuses
//  - IMU every tick: gyro integration of a quaternion attitude, accelerometer tilt correction
//    (Mahony-style, with the GPS-derived manoeuvre acceleration removed from the reference),
//    accelerometer rotated to NED as the input of the position/velocity filter;
//  - GPS position + velocity (horizontal, and vertical when baro is off), compared with the
//    estimate delayed by GPS_DELAY_MS (latency compensation through a state history ring);
//  - barometer altitude; compass heading (tilt-compensated, declination from the config);
//  - rangefinder height above a flat ground at home altitude, below range_max_use_m.
// Position/velocity use one 3-state Kalman filter per NED axis (pos, vel, accel bias).
//
// Gyro bias: while the stationary alignment runs the bias is the mean gyro reading (the vehicle
// is still: ArduPilot's start-up gyro calibration, INS_GYR_CAL); afterwards the attitude filter's
// integral term tracks its drift (as the EKF's gyro-bias states do).
//
// GPS glitch handling: a GPS position innovation beyond pos_gate_sigma * sqrt(S) is rejected and
// the glitch flag raised; after gps_reset_timeout_s of continuous rejection the horizontal
// position is reset to GPS (as ArduPilot's EKF does). A slow spoofing drift (e.g. 0.5 m/s)
// produces innovations well inside the gate and therefore DRAGS the estimate - deliberately: that
// is the attack the project diagnoses.
//
// Sources are switchable at run time (replay policies "only IMU", "no GPS", ...): a disabled
// source is ignored completely; re-enabling it resumes fusion (large innovations then go through
// the glitch path above).
//
// Memory: ~2 KB (history ring kHistory ticks). Complexity of update(): O(1), bounded
// (no loops over data except the fixed 3-axis filters). Allocates no. Not thread-safe; call from
// the control context only.
#pragma once

#include <cstdint>

#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"

namespace rvp::core {

struct EstimatorSources {
  bool gps = true;
  bool baro = true;
  bool mag = true;
  bool rangefinder = true;
};

struct EstimatorConfig {
  float gps_delay_s = 0.15f;          // GPS_DELAY_MS / 1000
  float pos_gate_sigma = 5.0f;        // EK3_POS_I_GATE / 100
  float vel_gate_sigma = 5.0f;        // EK3_VEL_I_GATE / 100
  float hgt_gate_sigma = 5.0f;        // EK3_HGT_I_GATE / 100
  float gps_reset_timeout_s = 5.0f;   // continuous rejection before resetting to GPS
  float mag_declination_rad = 0.0f;   // angle of the horizontal earth field east of north
  float range_max_use_m = 5.0f;       // rangefinder fused for height only below this
  float baro_noise_m = 0.5f;
  float gps_vel_noise_mps = 0.3f;
  float accel_noise_mps2 = 0.15f;     // process noise of the velocity state
  // Sensor calibration (ArduPilot's COMPASS_OFS_* / 1000 and INS_ACCOFFS_*): every reading the
  // filter uses is corrected first, field = raw + mag_offset, specific force = raw - accel_offset.
  // Zero (the defaults) leaves the readings as they are.
  float mag_offset_ga[3] = {0.0f, 0.0f, 0.0f};
  float accel_offset_mps2[3] = {0.0f, 0.0f, 0.0f};
};

struct EstimatorStatus {
  bool initialised = false;
  bool gps_glitch = false;         // latest GPS position was rejected by the gate
  bool attitude_aligned = false;   // initial fast alignment finished
  uint32_t gps_fused = 0;          // counters never decrease
  uint32_t gps_rejected = 0;
  uint32_t gps_resets = 0;
  float gps_pos_innov_ned_m[3] = {0.0f, 0.0f, 0.0f};  // last GPS innovation (meas - delayed est)
  float baro_innov_m = 0.0f;
};

class Estimator {
 public:
  static constexpr int kHistory = 128;  // >= 250 ms at 400 Hz

  Estimator() noexcept;

  void set_config(const EstimatorConfig& config) noexcept { config_ = config; }
  const EstimatorConfig& config() const noexcept { return config_; }
  void set_sources(const EstimatorSources& sources) noexcept { sources_ = sources; }
  const EstimatorSources& sources() const noexcept { return sources_; }

  // Forget everything; the next update() re-initialises from the sensors.
  void reset() noexcept;
  // The vehicle is about to move (arming): ends the fast stationary tilt alignment, which
  // would read any acceleration as tilt. Callable from the control context.
  void end_alignment() noexcept;

  // One tick. dt is taken from frame.t_us (first tick: nominal_dt_s). The first tick initialises
  // attitude from accel (+ mag), position from GPS (if enabled and fresh) and height from baro.
  // Complexity O(1) / Allocates no / Callable from the control context.
  void update(const SensorFrame& frame, float nominal_dt_s) noexcept;

  const VehicleState& state() const noexcept { return state_; }
  const EstimatorStatus& status() const noexcept { return status_; }
  // Earth-frame (NED) acceleration with gravity removed, bias-corrected, unfiltered.
  const float* accel_ned_mps2() const noexcept { return accel_ned_mps2_; }
  // Body->NED rotation matrix, row-major: v_ned[i] = sum_j dcm[i][j] * v_body[j].
  const float (&dcm() const noexcept)[3][3] { return dcm_; }
  // Estimated gyro bias (rad/s), already removed from state().rates_body_radps.
  const float* gyro_bias_radps() const noexcept { return gyro_bias_radps_; }

 private:
  struct Axis {  // 3-state Kalman filter: position, velocity, accel bias (one NED axis)
    float p = 0.0f, v = 0.0f, b = 0.0f;
    float P[3][3] = {{25.0f, 0.0f, 0.0f}, {0.0f, 4.0f, 0.0f}, {0.0f, 0.0f, 0.04f}};
    void predict(float accel, float dt, float q_vel, float q_bias) noexcept;
    // Scalar measurement of state `k` (0 = pos, 1 = vel); returns the innovation. If
    // gate_sigma > 0 and the innovation exceeds it, nothing is applied and *rejected = true.
    float fuse(int k, float meas, float delayed_est, float r_var, float gate_sigma,
               bool* rejected) noexcept;
  };
  // pos/vel: the filter state; acc: low-passed earth-frame specific force (the accelerometer
  // side of the tilt comparison, read at the same delay as the GPS it is compared with).
  struct HistoryEntry { float pos[3]; float vel[3]; float acc[3]; };

  // The frame with the configured calibration applied (the only place raw readings are used).
  SensorFrame calibrated(const SensorFrame& raw) const noexcept;
  void initialise(const SensorFrame& f) noexcept;
  // One reading into the start-up gyro calibration's mean (restarted when the vehicle moves).
  void accumulate_still_gyro(const float gyro[3]) noexcept;
  void update_attitude(const SensorFrame& f, float dt) noexcept;
  void update_dcm_and_euler() noexcept;
  void predict_position(const SensorFrame& f, float dt) noexcept;
  void fuse_gps(const SensorFrame& f, float dt) noexcept;
  void fuse_height(const SensorFrame& f) noexcept;
  void push_history() noexcept;
  const HistoryEntry& delayed(float delay_s) const noexcept;

  EstimatorConfig config_;
  EstimatorSources sources_;
  EstimatorStatus status_;
  VehicleState state_{};
  float q_[4] = {1.0f, 0.0f, 0.0f, 0.0f};  // body->NED, w x y z
  float dcm_[3][3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
  float gyro_bias_radps_[3] = {0.0f, 0.0f, 0.0f};
  float accel_ned_mps2_[3] = {0.0f, 0.0f, 0.0f};
  float gps_accel_ned_mps2_[3] = {0.0f, 0.0f, 0.0f};  // low-passed d(GPS vel)/dt
  float imu_sf_lpf_ned_mps2_[3] = {0.0f, 0.0f, -9.80665f};  // same low-pass, accelerometer side
  float gps_interval_s_ = 0.2f;  // last GPS sample spacing (the finite difference's span)
  float last_gps_vel_[3] = {0.0f, 0.0f, 0.0f};
  float corr_pos_[3] = {0.0f, 0.0f, 0.0f};  // sum of measurement corrections (history offsets)
  float corr_vel_[3] = {0.0f, 0.0f, 0.0f};
  uint64_t last_gps_t_us_ = 0;
  bool have_last_gps_ = false;
  Axis axis_[3];
  HistoryEntry history_[kHistory] = {};
  int history_head_ = 0;
  int history_count_ = 0;
  float dt_s_ = 0.0025f;
  float gps_reject_s_ = 0.0f;
  float align_s_ = 0.0f;
  float gyro_sum_radps_[3] = {0.0f, 0.0f, 0.0f};  // gyro readings summed during the alignment
  uint32_t gyro_samples_ = 0;
  uint64_t last_t_us_ = 0;
};

}  // namespace rvp::core
