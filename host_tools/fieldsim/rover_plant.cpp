#include "host_tools/fieldsim/rover_plant.hpp"

#include <algorithm>
#include <cmath>

namespace rvp::fieldsim {
namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}

RoverPlant::RoverPlant(const RoverPlantParams& params) : p_(params) { reset(0.0); }

void RoverPlant::reset(double yaw_rad) {
  state_ = TruthState{};
  crash_ = CrashState{};
  yaw_rad_ = yaw_rad;
  vx_ = vy_ = r_ = steer_rad_ = drive_n_ = 0.0;
  contact_obstacle_ = -1;
  contact_s_ = 0.0;
  t_s_ = 0.0;
  state_.pos_ned_m = Eigen::Vector3d(0.0, 0.0, -p_.cg_height_m);
  state_.att_body_to_ned = quat_from_euler(0.0, 0.0, yaw_rad);
  state_.height_agl_m = p_.cg_height_m;
  state_.on_ground = true;
}

void RoverPlant::step(double dt_s, double throttle, double steering, const Eigen::Vector3d& wind,
                      const Eigen::Vector3d& ext_force, const ObstacleMap& obstacles, int substeps) {
  const int n = std::max(1, substeps);
  for (int i = 0; i < n; ++i) substep(dt_s / n, throttle, steering, wind, ext_force, obstacles);
}

void RoverPlant::substep(double h, double throttle, double steering, const Eigen::Vector3d& wind,
                         const Eigen::Vector3d& ext_force, const ObstacleMap& obstacles) {
  const double thr = std::clamp(throttle, -1.0, 1.0);
  const double str = std::clamp(steering, -1.0, 1.0);

  // Steering servo.
  const double steer_max = p_.steer_max_deg * kDegToRad;
  const double steer_target = str * steer_max;
  double d_steer = (steer_target - steer_rad_) * (1.0 - std::exp(-h / p_.steer_tau_s));
  const double rate_cap = p_.steer_rate_max_degps * kDegToRad * h;
  d_steer = std::clamp(d_steer, -rate_cap, rate_cap);
  steer_rad_ = std::clamp(steer_rad_ + d_steer, -steer_max, steer_max);

  // Drive motor: forward force tapers with speed; negative throttle brakes while moving forward.
  double demand = 0.0;
  if (thr >= 0.0 || vx_ < -0.05) {
    const double taper = std::max(0.0, 1.0 - std::fabs(vx_) / p_.top_speed_mps);
    demand = thr * p_.drive_force_max_n * taper;
  } else {
    demand = thr * p_.brake_force_max_n;  // braking
  }
  drive_n_ += (demand - drive_n_) * (1.0 - std::exp(-h / p_.motor_tau_s));

  const double weight = p_.mass_kg * kGravityMps2;
  const double l = p_.lf_m + p_.lr_m;
  const double fz_front = weight * p_.lr_m / l;
  const double fz_rear = weight * p_.lf_m / l;

  // Slip angles, regularised at low speed.
  const double u = std::max(std::fabs(vx_), 0.4);
  const double sign_u = vx_ >= 0.0 ? 1.0 : -1.0;
  const double alpha_f = std::atan2(vy_ + p_.lf_m * r_, u) - sign_u * steer_rad_;
  const double alpha_r = std::atan2(vy_ - p_.lr_m * r_, u);
  const double cap_f = p_.tyre_mu * fz_front;
  const double cap_r = p_.tyre_mu * fz_rear;
  const double fy_f = -cap_f * std::tanh(p_.cornering_front_npr * alpha_f / cap_f);
  const double fy_r = -cap_r * std::tanh(p_.cornering_rear_npr * alpha_r / cap_r);

  // Longitudinal: drive at the rear axle, rolling resistance (smoothly signed), drag.
  const double c = std::cos(yaw_rad_);
  const double s = std::sin(yaw_rad_);
  const Eigen::Vector3d vel_ned(c * vx_ - s * vy_, s * vx_ + c * vy_, 0.0);
  const Eigen::Vector3d air_ned = vel_ned - Eigen::Vector3d(wind.x(), wind.y(), 0.0);
  const double air_x = c * air_ned.x() + s * air_ned.y();
  const double air_y = -s * air_ned.x() + c * air_ned.y();
  const double air_speed = std::hypot(air_x, air_y);
  const double q = 0.5 * p_.air_density_kgm3 * p_.cda_m2 * air_speed;
  const double roll_res = p_.rolling_coeff * weight * std::tanh(vx_ / 0.05);

  double fx = drive_n_ - roll_res - q * air_x - fy_f * std::sin(steer_rad_);
  double fy = fy_f * std::cos(steer_rad_) + fy_r - q * air_y;
  double mz = p_.lf_m * fy_f * std::cos(steer_rad_) - p_.lr_m * fy_r;

  // External force (NED) into body axes.
  fx += c * ext_force.x() + s * ext_force.y();
  fy += -s * ext_force.x() + c * ext_force.y();

  // Obstacle contact: spring-damper along the contact normal, at ground level.
  const Eigen::Vector3d pos_ground(state_.pos_ned_m.x(), state_.pos_ned_m.y(), -p_.cg_height_m);
  const Contact contact = obstacles.empty() ? Contact{} : obstacles.query(pos_ground, p_.body_radius_m);
  if (contact.touching) {
    const Eigen::Vector2d n(contact.normal_ned.x(), contact.normal_ned.y());
    const Eigen::Vector2d nn = n.norm() > 1e-9 ? Eigen::Vector2d(n.normalized()) : Eigen::Vector2d(1.0, 0.0);
    const double v_n = vel_ned.x() * nn.x() + vel_ned.y() * nn.y();
    if (contact_obstacle_ < 0 && -v_n > p_.crash_impact_mps && !crash_.crashed()) {
      crash_.kind = CrashKind::kObstacle;
      crash_.t_s = t_s_;
      crash_.pos_ned_m = state_.pos_ned_m;
      crash_.speed_mps = vel_ned.head<2>().norm();
      crash_.obstacle = contact.obstacle;
    }
    const double f_n = std::max(0.0, p_.contact_stiffness_npm * contact.depth_m -
                                         p_.contact_damping_nspm * v_n);
    // Tangential friction against the obstacle (rubber bumper on clothing / a cone's base): the
    // rover does not simply slide round it.
    const Eigen::Vector2d tang(-nn.y(), nn.x());
    const double v_t = vel_ned.x() * tang.x() + vel_ned.y() * tang.y();
    const double f_t = -std::clamp(200.0 * v_t, -p_.contact_friction * f_n, p_.contact_friction * f_n);
    const Eigen::Vector2d f = nn * f_n + tang * f_t;
    fx += c * f.x() + s * f.y();
    fy += -s * f.x() + c * f.y();
    if (contact_obstacle_ != contact.obstacle) contact_s_ = 0.0;
    contact_obstacle_ = contact.obstacle;
    // Pushing time: only while the wheels drive harder than rolling resistance. A rover that has
    // stopped (HOLD, disarmed) and rests against a person is touching, not pushing them over.
    if (std::fabs(drive_n_) > p_.rolling_coeff * weight) contact_s_ += h;
  } else {
    contact_obstacle_ = -1;
    contact_s_ = 0.0;
  }

  // Body-frame equations of motion (rotating frame terms included).
  const double ax = fx / p_.mass_kg + r_ * vy_;
  const double ay = fy / p_.mass_kg - r_ * vx_;
  const double r_dot = mz / p_.izz_kgm2;
  const double vx0 = vx_, vy0 = vy_, r0 = r_;
  vx_ += ax * h;
  vy_ += ay * h;
  r_ += r_dot * h;
  // The accelerometer reads every non-gravitational force: the applied ones below, or, when
  // static friction holds the rover, whatever acceleration is left (the friction cancels the
  // rest: a rover parked in a 20 m/s wind does not feel the wind's drag as an acceleration).
  double sf_x = fx / p_.mass_kg;
  double sf_y = fy / p_.mass_kg;
  // Lateral slip dies out when almost stopped (static friction holds the tyres).
  if (std::fabs(vx_) < 0.05 && std::fabs(drive_n_) < p_.rolling_coeff * weight) {
    vx_ *= 0.5;
    vy_ *= 0.5;
    r_ *= 0.5;
    sf_x = (vx_ - vx0) / h - r0 * vy0;
    sf_y = (vy_ - vy0) / h + r0 * vx0;
  }
  yaw_rad_ += r_ * h;
  yaw_rad_ = std::remainder(yaw_rad_, 2.0 * 3.14159265358979323846);

  const double c2 = std::cos(yaw_rad_);
  const double s2 = std::sin(yaw_rad_);
  state_.vel_ned_mps = Eigen::Vector3d(c2 * vx_ - s2 * vy_, s2 * vx_ + c2 * vy_, 0.0);
  state_.pos_ned_m += state_.vel_ned_mps * h;
  state_.att_body_to_ned = quat_from_euler(0.0, 0.0, yaw_rad_);
  state_.rates_body_radps = Eigen::Vector3d(0.0, 0.0, r_);
  state_.specific_force_body_mps2 = Eigen::Vector3d(sf_x, sf_y, -kGravityMps2);
  state_.height_agl_m = p_.cg_height_m;
  state_.on_ground = true;
  t_s_ += h;
}

}  // namespace rvp::fieldsim
