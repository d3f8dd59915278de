// Test doubles for closed-loop tests of core/control: a simple quadrotor rigid body and a
// kinematic bicycle rover, with noisy, delayed sensors. NOT the truth plant (that is
// host_tools/fieldsim); just enough physics to show the loops close and the checks fire.
#pragma once

#include <cmath>
#include <deque>
#include <random>

#include "core/control/sensor_frame.hpp"

namespace rvp::core::testing {

struct Noise {
  std::mt19937 rng;
  explicit Noise(unsigned seed) : rng(seed) {}
  float n(float sigma) { return sigma <= 0.0f ? 0.0f : std::normal_distribution<float>(0.0f, sigma)(rng); }
};

struct SensorNoise {
  float gyro = 0.005f, accel = 0.05f, gps = 0.5f, gps_vel = 0.1f, baro = 0.3f;
  float gps_delay_s = 0.15f;
  float gps_rate_hz = 10.0f;
  bool mag = true, range = true;
};

// Quad: mass 1.5 kg, hover ~0.45 thrust fraction, motor lag 0.03 s, arm 0.25 m, X frame.
class QuadPlant {
 public:
  double pos[3] = {0, 0, 0}, vel[3] = {0, 0, 0};
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // body -> NED
  double w[3] = {0, 0, 0};
  double motor[4] = {0, 0, 0, 0};  // lagged thrust fraction
  double acc_ned[3] = {0, 0, 0};
  double wind[3] = {0, 0, 0};
  double mass = 1.5, hover = 0.45, tau = 0.03, arm = 0.25, expo = 0.65;
  double I[3] = {0.015, 0.015, 0.028};
  double km = 0.016;  // yaw torque per newton
  double spin_min = 0.15, spin_max = 0.95;
  bool on_ground = true;

  double thrust_max_per_motor() const { return mass * 9.80665 / hover / 4.0; }

  void step(const ActuatorCommand& cmd, double dt) {
    for (int i = 0; i < 4; ++i) {
      double u = (cmd.motor[i] - spin_min) / (spin_max - spin_min);
      u = u < 0 ? 0 : (u > 1 ? 1 : u);
      const double t = (1 - expo) * u + expo * u * u;
      motor[i] += (t - motor[i]) * (dt / (tau + dt));
    }
    const double tm = thrust_max_per_motor();
    double f[4];
    for (int i = 0; i < 4; ++i) f[i] = motor[i] * tm;
    const double a = arm * std::sqrt(0.5);
    // Motor positions (x fwd, y right): 1 FR, 2 BL, 3 FL, 4 BR. Torque = r x F, F = (0,0,-f).
    const double px[4] = {a, -a, a, -a}, py[4] = {a, -a, -a, a};
    const double yaw_dir[4] = {1, 1, -1, -1};  // CCW props -> +yaw reaction
    double tq[3] = {0, 0, 0}, total = 0;
    for (int i = 0; i < 4; ++i) {
      tq[0] += py[i] * -f[i];
      tq[1] += -px[i] * -f[i];
      tq[2] += yaw_dir[i] * km * f[i];
      total += f[i];
    }
    // Angular dynamics (gyroscopic terms included).
    const double Iw[3] = {I[0] * w[0], I[1] * w[1], I[2] * w[2]};
    const double c[3] = {w[1] * Iw[2] - w[2] * Iw[1], w[2] * Iw[0] - w[0] * Iw[2], w[0] * Iw[1] - w[1] * Iw[0]};
    for (int i = 0; i < 3; ++i) w[i] += (tq[i] - c[i] - 0.002 * w[i]) / I[i] * dt;
    // Linear: thrust along -body z, drag, gravity.
    double fz_ned[3];
    for (int i = 0; i < 3; ++i) fz_ned[i] = -R[i][2] * total;
    for (int i = 0; i < 3; ++i) {
      acc_ned[i] = (fz_ned[i] - 0.25 * (vel[i] - wind[i])) / mass;
    }
    acc_ned[2] += 9.80665;
    if (on_ground && acc_ned[2] >= 0) {
      for (double& v : acc_ned) v = 0;
      for (double& v : vel) v = 0;
      for (double& v : w) v = 0;
    } else {
      on_ground = false;
      for (int i = 0; i < 3; ++i) { vel[i] += acc_ned[i] * dt; pos[i] += vel[i] * dt; }
      if (pos[2] > 0) { pos[2] = 0; for (double& v : vel) v = 0; on_ground = true; level(); }
      rotate(dt);
    }
  }
  void level() {
    const double yaw = std::atan2(R[1][0], R[0][0]);
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    double n[3][3] = {{cy, -sy, 0}, {sy, cy, 0}, {0, 0, 1}};
    for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) R[i][j] = n[i][j];
    for (double& v : w) v = 0;
  }
  void rotate(double dt) {
    const double W[3][3] = {{0, -w[2] * dt, w[1] * dt}, {w[2] * dt, 0, -w[0] * dt}, {-w[1] * dt, w[0] * dt, 0}};
    double n[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        n[i][j] = R[i][j];
        for (int k = 0; k < 3; ++k) n[i][j] += R[i][k] * W[k][j];
      }
    // Gram-Schmidt on columns.
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < j; ++k) {
        double d = 0;
        for (int i = 0; i < 3; ++i) d += n[i][j] * n[i][k];
        for (int i = 0; i < 3; ++i) n[i][j] -= d * n[i][k];
      }
      double l = 0;
      for (int i = 0; i < 3; ++i) l += n[i][j] * n[i][j];
      l = std::sqrt(l);
      for (int i = 0; i < 3; ++i) n[i][j] /= l;
    }
    for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) R[i][j] = n[i][j];
  }
  double roll() const { return std::atan2(R[2][1], R[2][2]); }
  double pitch() const { return -std::asin(R[2][0]); }
  double yaw() const { return std::atan2(R[1][0], R[0][0]); }
};

// Produces SensorFrames from a truth state (pos, vel, R, w, acc_ned), with GPS latency.
class SensorSim {
 public:
  SensorSim(unsigned seed, SensorNoise n) : noise_(seed), cfg_(n) {}
  double gps_offset[3] = {0, 0, 0};  // spoofing offset added to GPS position

  SensorFrame make(uint64_t t_us, const double pos[3], const double vel[3], const double R[3][3],
                   const double w[3], const double acc_ned[3]) {
    SensorFrame f{};
    f.t_us = t_us;
    double sf_ned[3] = {acc_ned[0], acc_ned[1], acc_ned[2] - 9.80665};
    for (int j = 0; j < 3; ++j) {
      double b = 0;
      for (int i = 0; i < 3; ++i) b += R[i][j] * sf_ned[i];
      f.imu.accel_body_mps2[j] = static_cast<float>(b) + noise_.n(cfg_.accel);
      f.imu.gyro_body_radps[j] = static_cast<float>(w[j]) + noise_.n(cfg_.gyro);
    }
    hist_.push_back(Snap{t_us, {pos[0], pos[1], pos[2]}, {vel[0], vel[1], vel[2]}});
    const uint64_t delay_us = static_cast<uint64_t>(cfg_.gps_delay_s * 1e6);
    while (hist_.size() > 2 && hist_[1].t_us + delay_us <= t_us) hist_.pop_front();
    const uint64_t period_us = static_cast<uint64_t>(1e6 / cfg_.gps_rate_hz);
    if (t_us >= next_gps_us_) {
      next_gps_us_ = t_us + period_us;
      const Snap& s = hist_.front();
      f.gps.fresh = true;
      for (int i = 0; i < 3; ++i) {
        last_gps_.pos_ned_m[i] = static_cast<float>(s.pos[i] + gps_offset[i]) + noise_.n(cfg_.gps);
        last_gps_.vel_ned_mps[i] = static_cast<float>(s.vel[i]) + noise_.n(cfg_.gps_vel);
      }
      last_gps_.has_fix = true;
      last_gps_.num_sats = 12;
      last_gps_.hacc_m = cfg_.gps;
    }
    const bool fresh = f.gps.fresh;
    f.gps = last_gps_;
    f.gps.fresh = fresh;
    if (t_us >= next_baro_us_) {
      next_baro_us_ = t_us + 20000;
      f.baro.fresh = true;
      f.baro.alt_m = static_cast<float>(-pos[2]) + noise_.n(cfg_.baro);
    }
    const double field[3] = {0.2, 0.0, 0.45};
    for (int j = 0; j < 3; ++j) {
      double b = 0;
      for (int i = 0; i < 3; ++i) b += R[i][j] * field[i];
      f.mag.field_body_ga[j] = cfg_.mag ? static_cast<float>(b) + noise_.n(0.002f) : 0.0f;
    }
    f.mag.fresh = cfg_.mag;
    f.range.fresh = cfg_.range && (t_us % 50000u) < 2500u;
    f.range.healthy = true;
    f.range.dist_m = static_cast<float>(-pos[2] / (R[2][2] > 0.1 ? R[2][2] : 0.1)) + noise_.n(0.02f);
    return f;
  }

 private:
  struct Snap { uint64_t t_us; double pos[3]; double vel[3]; };
  Noise noise_;
  SensorNoise cfg_;
  std::deque<Snap> hist_;
  GpsSample last_gps_{};
  uint64_t next_gps_us_ = 0, next_baro_us_ = 0;
};

// Kinematic bicycle rover: throttle -> accel, steering -> wheel angle (max 30 deg), wheelbase
// 0.5 m. `blocked_at_north_m`: a wall the rover cannot pass.
class RoverPlant {
 public:
  double pos[3] = {0, 0, 0}, vel[3] = {0, 0, 0}, acc_ned[3] = {0, 0, 0};
  double yaw = 0, speed = 0, yaw_rate = 0;
  double max_speed = 10.0, wheelbase = 0.5, max_steer = 0.5236;
  double wall_north_m = 1e9;

  void step(const ActuatorCommand& cmd, double dt) {
    const double thr = cmd.motor[0], steer = cmd.motor[1];
    const double target_speed = thr * max_speed;
    double acc = (target_speed - speed) * 1.5;
    const double prev_speed = speed;
    speed += acc * dt;
    if (speed < 0) speed = 0;
    yaw_rate = speed * std::tan(steer * max_steer) / wheelbase;
    yaw += yaw_rate * dt;
    yaw = std::atan2(std::sin(yaw), std::cos(yaw));
    double vn = speed * std::cos(yaw), ve = speed * std::sin(yaw);
    if (pos[0] + vn * dt >= wall_north_m) { vn = 0; ve = 0; speed = 0; yaw_rate = 0; }
    acc_ned[0] = (vn - vel[0]) / dt;
    acc_ned[1] = (ve - vel[1]) / dt;
    acc_ned[2] = 0;
    (void)prev_speed;
    vel[0] = vn; vel[1] = ve; vel[2] = 0;
    pos[0] += vn * dt;
    pos[1] += ve * dt;
  }
  void rot(double R[3][3]) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double n[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) R[i][j] = n[i][j];
  }
};

}  // namespace rvp::core::testing
