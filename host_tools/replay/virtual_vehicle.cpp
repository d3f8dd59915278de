#include "host_tools/replay/virtual_vehicle.hpp"

#include <cmath>

#include "core/math/basic.hpp"
#include "core/model/quad_model.hpp"
#include "core/model/rover_model.hpp"
#include "host_tools/fieldsim/quad_plant_params.hpp"
#include "host_tools/fieldsim/rover_plant_params.hpp"

namespace rvp::replay {

VirtualVehicle::VirtualVehicle(const ReplayInput& input, const rvp::core::VehicleState& initial)
    : quad_(input.quad()),
      qc_(input.model.quad),
      rc_(input.model.rover),
      lagged_(input.model.command_lag),
      lag_(input.quad() ? rvp::core::model::quad_command_lag(input.model.quad, 1.0f / static_cast<float>(input.boot.loop_rate_hz))
                        : rvp::core::model::rover_command_lag(input.model.rover, 1.0f / static_cast<float>(input.boot.loop_rate_hz))),
      obstacles_(input.accident.obstacles),
      s_(initial),
      ground_d_m_(initial.pos_ned_m[2]) {
  if (quad_) {
    const rvp::fieldsim::QuadPlantParams p;
    impact_mps_ = p.crash_impact_mps;
    tilt_deg_ = p.crash_tilt_deg;
    tilt_height_m_ = p.crash_tilt_height_m;
    radius_m_ = p.collision_radius_m;
  } else {
    const rvp::fieldsim::RoverPlantParams p;
    impact_mps_ = p.crash_impact_mps;
    radius_m_ = p.body_radius_m;
  }
}

void VirtualVehicle::latch(rvp::fieldsim::CrashKind kind, int obstacle, double t_s) {
  if (crash_.crashed()) return;
  crash_.kind = kind;
  crash_.t_s = t_s;
  crash_.pos_ned_m = Eigen::Vector3d(s_.pos_ned_m[0], s_.pos_ned_m[1], s_.pos_ned_m[2]);
  crash_.speed_mps = Eigen::Vector3d(s_.vel_ned_mps[0], s_.vel_ned_mps[1], s_.vel_ned_mps[2]).norm();
  crash_.obstacle = obstacle;
}

void VirtualVehicle::step(const rvp::core::ActuatorCommand& u, const DisturbanceSample& d, float dt_s,
                          double t_s) {
  const rvp::core::VehicleState before = s_;
  // Explicit Euler on model + disturbance: the model's own step, then the disturbance's share of
  // the velocity and rate increments (identical to adding d to the derivative).
  // CommandLag: push this tick's command, step with the returned input (command_lag.hpp).
  const rvp::core::ActuatorCommand z = lagged_ ? lag_.push(u) : u;
  rvp::core::VehicleState n = quad_ ? rvp::core::model::quad_step(qc_, s_, z, dt_s)
                                    : rvp::core::model::rover_step(rc_, s_, z, dt_s);
  for (int i = 0; i < 3; ++i) {
    n.vel_ned_mps[i] += dt_s * d.lin_accel_ned_mps2[i];
    n.rates_body_radps[i] += dt_s * d.ang_accel_body_radps2[i];
  }
  if (!quad_) {
    // Planar: the rover model owns N, E, yaw only. What it does not model is held from the last
    // synchronisation (height and tilt of the ground it drives on, as the vehicle estimated them)
    // with zero rate — not reset to 0, which put the replayed rover at D = 0 m level however high
    // its log said the ground was (0.11-0.16 m of every rover replay's error vs its own log).
    n.pos_ned_m[2] = s_.pos_ned_m[2];
    n.euler_rad[0] = s_.euler_rad[0];
    n.euler_rad[1] = s_.euler_rad[1];
    n.vel_ned_mps[2] = 0.0f;
    n.rates_body_radps[0] = 0.0f;
    n.rates_body_radps[1] = 0.0f;
  }
  for (int i = 0; i < 3; ++i) accel_ned_mps2_[i] = (n.vel_ned_mps[i] - s_.vel_ned_mps[i]) / dt_s;
  s_ = n;
  if (quad_) ground_contact(t_s);
  // Rover pushing time counts only while the wheels drive (as the field simulator's plant counts
  // it): a rover that stopped (HOLD, disarmed) against a person touches, it does not push.
  obstacle_contact(before, dt_s, t_s, !quad_ && std::fabs(z.motor[0]) > kPushThrottle);
}

void VirtualVehicle::ground_contact(double t_s) {
  const float height_m = ground_d_m_ - s_.pos_ned_m[2];
  if (!on_ground_) {
    const double tilt_deg = std::acos(std::clamp(std::cos(static_cast<double>(s_.euler_rad[0])) *
                                                     std::cos(static_cast<double>(s_.euler_rad[1])),
                                                 -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
    if (tilt_deg > tilt_deg_ && static_cast<double>(height_m) < tilt_height_m_) latch(rvp::fieldsim::CrashKind::kTipOver, -1, t_s);
  }
  if (height_m > 0.0f || s_.vel_ned_mps[2] < 0.0f) {
    if (height_m > 0.02f) on_ground_ = false;
    return;
  }
  // Touching the ground while moving down.
  if (!on_ground_ && static_cast<double>(s_.vel_ned_mps[2]) > impact_mps_) latch(rvp::fieldsim::CrashKind::kImpact, -1, t_s);
  on_ground_ = true;
  s_.pos_ned_m[2] = ground_d_m_;
  for (int i = 0; i < 3; ++i) {
    s_.vel_ned_mps[i] = 0.0f;
    s_.rates_body_radps[i] = 0.0f;
    accel_ned_mps2_[i] = 0.0f;
  }
  s_.euler_rad[0] = 0.0f;
  s_.euler_rad[1] = 0.0f;
}

void VirtualVehicle::obstacle_contact(const rvp::core::VehicleState& before, float dt_s, double t_s, bool pushing) {
  if (obstacles_.empty()) return;
  const Eigen::Vector3d p(s_.pos_ned_m[0], s_.pos_ned_m[1], quad_ ? static_cast<double>(s_.pos_ned_m[2]) : -radius_m_);
  const rvp::fieldsim::Contact c = obstacles_.query(p, radius_m_);
  if (!c.touching) {
    contact_obstacle_ = -1;
    contact_s_ = 0.0;
    return;
  }
  if (quad_) {
    latch(rvp::fieldsim::CrashKind::kObstacle, c.obstacle, t_s);
    return;
  }
  // Rover: a fast hit breaks it; a slow one pushes against the obstacle (held in place).
  const double v_n = Eigen::Vector2d(s_.vel_ned_mps[0], s_.vel_ned_mps[1]).dot(c.normal_ned.head<2>());
  if (contact_obstacle_ < 0 && -v_n > impact_mps_) latch(rvp::fieldsim::CrashKind::kObstacle, c.obstacle, t_s);
  contact_s_ = contact_obstacle_ == c.obstacle ? contact_s_ + (pushing ? static_cast<double>(dt_s) : 0.0) : 0.0;
  contact_obstacle_ = c.obstacle;
  const float yaw = s_.euler_rad[2], rate = s_.rates_body_radps[2];
  s_ = before;
  s_.euler_rad[2] = yaw;
  s_.rates_body_radps[2] = rate;
  for (int i = 0; i < 3; ++i) {
    s_.vel_ned_mps[i] = 0.0f;
    accel_ned_mps2_[i] = 0.0f;
  }
}

void VirtualVehicle::sync(const rvp::core::VehicleState& s) {
  s_ = s;
  update_rest_state();
}

void VirtualVehicle::correct(const SyncCorrection& c) {
  for (int i = 0; i < 3; ++i) {
    s_.pos_ned_m[i] += c.pos_ned_m[i];
    s_.vel_ned_mps[i] += c.vel_ned_mps[i];
    s_.euler_rad[i] = rvp::math::wrap_pi(s_.euler_rad[i] + c.euler_rad[i]);
    s_.rates_body_radps[i] += c.rates_body_radps[i];
  }
  // Body rates too: with the disturbance sampled only when the shadow model drifts (core/logger
  // rate policy), the held angular d^ leaves a rate error between records that is model error
  // like the others; left in place it kept a quad what-if 2.7 deg off where the vanilla replay
  // was 1.1 deg off. (A what-if vehicle whose path departed gets the vanilla's rate error as
  // a one-tick kick that its own rate loop damps.)
  update_rest_state();
}

void VirtualVehicle::update_rest_state() {
  const float height_m = ground_d_m_ - s_.pos_ned_m[2];
  on_ground_ = quad_ && height_m < 0.02f && std::fabs(s_.vel_ned_mps[2]) < 0.1f;
}

}  // namespace rvp::replay
