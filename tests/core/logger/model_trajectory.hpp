// Test helper: a "vehicle" that IS the on-board model plus a known disturbance. Each tick
//   z(t) = lag.push(u(t-1)),  s(t) = step(s(t-1), z(t)) + dt * [0, a_lin, 0, a_ang]
// which is exactly what the logger's observer and the replayer assume, so the observer must
// recover (a_lin, a_ang) up to float rounding. Synthetic coefficients (round numbers, not the
// field simulator's plant). No heap; portable (host and Cortex-A7).
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "core/logger/logger_model.hpp"
#include "core/model/command_lag.hpp"
#include "core/model/quad_model.hpp"
#include "core/model/rover_model.hpp"

namespace rvp::test {

inline core::LoggerModel synthetic_quad_model() {
  core::LoggerModel m;
  m.vehicle = core::pb::VehicleType::kQuad;
  m.quad.thrust_mps2 = 7.0f;
  m.quad.drag_xy_per_s = 0.2f;
  m.quad.drag_z_per_s = 0.1f;
  m.quad.roll_accel_radps2 = 90.0f;
  m.quad.pitch_accel_radps2 = 90.0f;
  m.quad.yaw_accel_radps2 = 6.0f;
  m.quad.rate_damping_rp_per_s = 0.02f;
  m.quad.rate_damping_y_per_s = 0.1f;
  m.quad.thrust_expo = 0.5f;
  m.quad.motor_lag_s = 0.04f;
  for (float& e : m.e_max) e = 1.0f;
  m.coeff_digest = 0x1234u;
  return m;
}

inline core::LoggerModel synthetic_rover_model() {
  core::LoggerModel m;
  m.vehicle = core::pb::VehicleType::kRover;
  // By index, not by name: every rover coefficient (gains, dampings, lags) 0.5 in its unit keeps
  // the trajectory bounded and the test independent of the coefficient names.
  std::array<float, core::model::RoverCoefficients::kCount> c{};
  for (float& x : c) x = 0.5f;
  m.rover = core::model::RoverCoefficients::from_array(c);
  const bool used[12] = {true, true, false, true, true, false, false, false, true, false, false, true};
  for (int i = 0; i < 12; ++i) m.e_max[i] = used[i] ? 1.0f : 0.0f;
  return m;
}

class ModelTrajectory {
 public:
  ModelTrajectory(const core::LoggerModel& m, uint32_t rate_hz)
      : m_(m), dt_(1.0f / static_cast<float>(rate_hz)), rate_hz_(rate_hz) {
    lag_ = quad() ? core::model::quad_command_lag(m.quad, dt_) : core::model::rover_command_lag(m.rover, dt_);
    if (quad()) s_.pos_ned_m[2] = -10.0f;
    hover_ = quad() ? hover_command() : 0.0f;
    u_ = command(0);
  }

  void set_disturbance(float lin_x, float lin_y, float lin_z, float ang_x, float ang_y, float ang_z) {
    a_lin_[0] = lin_x;
    a_lin_[1] = lin_y;
    a_lin_[2] = lin_z;
    a_ang_[0] = ang_x;
    a_ang_[1] = ang_y;
    a_ang_[2] = ang_z;
  }

  // Advances one tick: s(t) from s(t-1) and u(t-1), then the command u(t) a controller would give.
  void advance() {
    const core::ActuatorCommand z = lag_.push(u_);
    s_ = quad() ? core::model::quad_step(m_.quad, s_, z, dt_) : core::model::rover_step(m_.rover, s_, z, dt_);
    for (int i = 0; i < 3; ++i) {
      s_.vel_ned_mps[i] += dt_ * a_lin_[i];
      s_.rates_body_radps[i] += dt_ * a_ang_[i];
    }
    if (!quad()) {
      s_.vel_ned_mps[2] = 0.0f;
      s_.rates_body_radps[0] = 0.0f;
      s_.rates_body_radps[1] = 0.0f;
    }
    ++tick_;
    u_ = command(tick_);
  }

  const core::VehicleState& state() const { return s_; }
  const core::ActuatorCommand& command() const { return u_; }
  uint32_t tick() const { return tick_; }
  uint64_t t_us() const { return static_cast<uint64_t>(tick_) * 1000000ull / rate_hz_; }
  float dt_s() const { return dt_; }

 private:
  bool quad() const { return m_.vehicle == core::pb::VehicleType::kQuad; }

  // Small, varied commands around hover (quad) or a slow drive (rover) so every model term is
  // exercised and the trajectory stays bounded over a few seconds.
  core::ActuatorCommand command(uint32_t t) const {
    const float ph = static_cast<float>(t) * dt_;
    core::ActuatorCommand u{};
    if (quad()) {
      for (int i = 0; i < 4; ++i) {
        u.motor[i] = hover_ + 0.01f * std::sin(1.3f * ph + static_cast<float>(i));
      }
    } else {
      u.motor[0] = 0.4f + 0.1f * std::sin(0.7f * ph);
      u.motor[1] = 0.3f * std::sin(0.4f * ph);
    }
    return u;
  }

  float hover_command() const {
    float lo = 0.0f, hi = 1.0f;
    core::VehicleState level{};
    for (int k = 0; k < 40; ++k) {
      const float mid = 0.5f * (lo + hi);
      core::ActuatorCommand u{};
      for (float& x : u.motor) x = mid;
      const core::VehicleState d = core::model::quad_derivative(m_.quad, level, u);
      (d.vel_ned_mps[2] > 0.0f ? lo : hi) = mid;  // still falling: more thrust
    }
    return 0.5f * (lo + hi);
  }

  core::LoggerModel m_;
  float dt_;
  uint32_t rate_hz_;
  core::model::CommandLag lag_;
  core::VehicleState s_{};
  core::ActuatorCommand u_{};
  float hover_ = 0.0f;
  float a_lin_[3] = {};
  float a_ang_[3] = {};
  uint32_t tick_ = 0;
};

}  // namespace rvp::test
