#include "host_tools/fieldsim/quad_plant.hpp"

#include <algorithm>
#include <cmath>

namespace rvp::fieldsim {
namespace {
constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond integrate_attitude(const Eigen::Quaterniond& q, const Eigen::Vector3d& w,
                                      double h) {
  const double angle = w.norm() * h;
  if (angle < 1e-12) return q;
  const Eigen::Quaterniond dq(Eigen::AngleAxisd(angle, w.normalized()));
  return (q * dq).normalized();
}
}  // namespace

const char* crash_kind_name(CrashKind k) {
  switch (k) {
    case CrashKind::kNone: return "none";
    case CrashKind::kImpact: return "impact";
    case CrashKind::kTipOver: return "tip_over";
    case CrashKind::kObstacle: return "obstacle";
  }
  return "unknown";
}

QuadPlant::QuadPlant(const QuadPlantParams& params) : p_(params) {
  const double a = p_.arm_m * std::sqrt(0.5);
  // ArduPilot X order: 1 FR (CCW), 2 BL (CCW), 3 FL (CW), 4 BR (CW).
  motor_pos_body_m_ = {Eigen::Vector3d(a, a, 0.0), Eigen::Vector3d(-a, -a, 0.0),
                       Eigen::Vector3d(a, -a, 0.0), Eigen::Vector3d(-a, a, 0.0)};
  spin_sign_ = {1.0, 1.0, -1.0, -1.0};
  const double g = p_.gear_half_span_m;
  gear_body_m_ = {Eigen::Vector3d(g, g, p_.gear_height_m), Eigen::Vector3d(-g, -g, p_.gear_height_m),
                  Eigen::Vector3d(g, -g, p_.gear_height_m), Eigen::Vector3d(-g, g, p_.gear_height_m)};
  thrust_full_n_ = p_.mass_kg * kGravityMps2 / 4.0 / thrust_fraction(p_.hover_throttle);
  gear_k_npm_ = p_.mass_kg * kGravityMps2 / (4.0 * p_.gear_compression_m);
  gear_c_nspm_ = 2.0 * 0.7 * std::sqrt(gear_k_npm_ * p_.mass_kg / 4.0);
  cos_crash_tilt_ = std::cos(p_.crash_tilt_deg * kPi / 180.0);
  reset_on_ground(0.0);
}

double QuadPlant::thrust_fraction(double cmd) const {
  const double c = std::clamp(cmd, 0.0, 1.0);
  return (1.0 - p_.thrust_expo) * c + p_.thrust_expo * c * c;
}

void QuadPlant::reset_on_ground(double yaw_rad) {
  state_ = TruthState{};
  state_.att_body_to_ned = quat_from_euler(0.0, 0.0, yaw_rad);
  state_.pos_ned_m = Eigen::Vector3d(0.0, 0.0, -(p_.gear_height_m - p_.gear_compression_m));
  state_.height_agl_m = -state_.pos_ned_m.z();
  state_.on_ground = true;
  state_.specific_force_body_mps2 = Eigen::Vector3d(0.0, 0.0, -kGravityMps2);
  rotor_radps_ = {0.0, 0.0, 0.0, 0.0};
  crash_ = CrashState{};
  charge_used_ah_ = 0.0;
  current_a_ = 0.0;
  battery_v_ = p_.battery_full_v;
  t_s_ = 0.0;
}

void QuadPlant::reset_in_air(const Eigen::Vector3d& pos, const Eigen::Vector3d& vel,
                             const Eigen::Quaterniond& att, double motor_cmd) {
  reset_on_ground(0.0);
  state_.pos_ned_m = pos;
  state_.vel_ned_mps = vel;
  state_.att_body_to_ned = att.normalized();
  state_.on_ground = false;
  state_.height_agl_m = -pos.z();
  const double w = p_.rotor_max_radps * std::sqrt(thrust_fraction(motor_cmd));
  rotor_radps_ = {w, w, w, w};
}

void QuadPlant::latch_crash(CrashKind kind, int obstacle) {
  if (crash_.crashed()) return;
  crash_.kind = kind;
  crash_.t_s = t_s_;
  crash_.pos_ned_m = state_.pos_ned_m;
  crash_.speed_mps = state_.vel_ned_mps.norm();
  crash_.obstacle = obstacle;
}

void QuadPlant::step(double dt_s, const std::array<double, 4>& cmd, const Eigen::Vector3d& wind,
                     const Eigen::Vector3d& ext_force, const ObstacleMap& obstacles, int substeps) {
  const int n = std::max(1, substeps);
  const double h = dt_s / n;
  for (int i = 0; i < n; ++i) substep(h, cmd, wind, ext_force, obstacles);
}

void QuadPlant::substep(double h, const std::array<double, 4>& cmd, const Eigen::Vector3d& wind,
                        const Eigen::Vector3d& ext_force, const ObstacleMap& obstacles) {
  const Eigen::Matrix3d r_nb = state_.att_body_to_ned.toRotationMatrix();
  const Eigen::Vector3d& w = state_.rates_body_radps;

  // Battery: open-circuit voltage from charge used, sag from the previous current.
  const double soc = std::clamp(1.0 - charge_used_ah_ / p_.battery_capacity_ah, 0.0, 1.0);
  const double v_oc = p_.battery_empty_v + (p_.battery_full_v - p_.battery_empty_v) *
                                               (0.25 * soc + 0.75 * std::sqrt(soc));
  battery_v_ = std::max(0.0, v_oc - current_a_ * p_.battery_resistance_ohm);
  const double v_ratio = battery_v_ / p_.battery_ref_v;

  // Motors.
  if (std::fabs(h - lag_h_s_) > 1e-15) {
    lag_h_s_ = h;
    lag_up_ = 1.0 - std::exp(-h / p_.motor_tau_up_s);
    lag_down_ = 1.0 - std::exp(-h / p_.motor_tau_down_s);
  }
  Eigen::Vector3d force_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body = Eigen::Vector3d::Zero();
  double current = 0.0;
  double rotor_speed_sum = 0.0;
  double rotor_momentum_z = 0.0;
  for (size_t m = 0; m < 4; ++m) {
    const double target = p_.rotor_max_radps * std::sqrt(thrust_fraction(cmd[m])) * v_ratio;
    const double lag = target > rotor_radps_[m] ? lag_up_ : lag_down_;
    const double prev = rotor_radps_[m];
    rotor_radps_[m] = prev + (target - prev) * lag;
    const double spin_accel = (rotor_radps_[m] - prev) / h;
    const double ratio = rotor_radps_[m] / p_.rotor_max_radps;
    const double thrust = thrust_full_n_ * ratio * ratio;
    force_body.z() -= thrust;
    torque_body += motor_pos_body_m_[m].cross(Eigen::Vector3d(0.0, 0.0, -thrust));
    // A CCW rotor's drag (and spin-up) reacts on the frame as a nose-right (+z FRD) torque.
    torque_body.z() += spin_sign_[m] * (p_.torque_per_thrust_m * thrust +
                                        p_.rotor_inertia_kgm2 * spin_accel);
    rotor_momentum_z -= spin_sign_[m] * p_.rotor_inertia_kgm2 * rotor_radps_[m];
    rotor_speed_sum += ratio;
    current += p_.motor_max_current_a * ratio * ratio * ratio;
  }
  current_a_ = current;
  charge_used_ah_ += current * h / 3600.0;

  // Aerodynamics on the airspeed relative to the moving air.
  const Eigen::Vector3d air_body = r_nb.transpose() * (state_.vel_ned_mps - wind);
  const double air_speed = air_body.norm();
  force_body.x() -= p_.rotor_drag_coeff * rotor_speed_sum * air_body.x();
  force_body.y() -= p_.rotor_drag_coeff * rotor_speed_sum * air_body.y();
  const double q_dyn = 0.5 * p_.air_density_kgm3 * air_speed;
  force_body.x() -= q_dyn * p_.cda_xy_m2 * air_body.x();
  force_body.y() -= q_dyn * p_.cda_xy_m2 * air_body.y();
  force_body.z() -= q_dyn * p_.cda_z_m2 * air_body.z();
  torque_body -= p_.angular_drag_nms * w;
  torque_body -= w.cross(Eigen::Vector3d(0.0, 0.0, rotor_momentum_z));

  Eigen::Vector3d force_ned = r_nb * force_body + ext_force;

  // Landing gear against the ground plane (down = 0).
  bool touching = false;
  double touch_speed = 0.0;
  for (const Eigen::Vector3d& g_body : gear_body_m_) {
    const Eigen::Vector3d g_ned = state_.pos_ned_m + r_nb * g_body;
    const double depth = g_ned.z();
    if (depth <= 0.0) continue;
    touching = true;
    const Eigen::Vector3d v_leg = state_.vel_ned_mps + r_nb * w.cross(g_body);
    touch_speed = std::max(touch_speed, v_leg.norm());
    const double normal = std::max(0.0, gear_k_npm_ * depth + gear_c_nspm_ * v_leg.z());
    Eigen::Vector3d f(0.0, 0.0, -normal);
    Eigen::Vector2d v_h(v_leg.x(), v_leg.y());
    Eigen::Vector2d f_h = -4.0 * gear_c_nspm_ * v_h;
    const double cap = p_.ground_friction * normal;
    if (f_h.norm() > cap) f_h *= cap / f_h.norm();
    f.x() = f_h.x();
    f.y() = f_h.y();
    force_ned += f;
    torque_body += g_body.cross(r_nb.transpose() * f);
  }
  if (touching && !state_.on_ground && touch_speed > p_.crash_impact_mps) {
    latch_crash(CrashKind::kImpact, -1);
  }
  // The frame itself below the ground (flipped or gear collapsed): a hard impact.
  if (state_.pos_ned_m.z() > 0.0) latch_crash(CrashKind::kImpact, -1);

  if (!obstacles.empty()) {
    const Contact c = obstacles.query(state_.pos_ned_m, p_.collision_radius_m);
    if (c.touching) {
      latch_crash(CrashKind::kObstacle, c.obstacle);
      force_ned += c.normal_ned * (2000.0 * c.depth_m);
    }
  }

  // Integrate (semi-implicit Euler).
  const Eigen::Vector3d accel_ned = force_ned / p_.mass_kg + Eigen::Vector3d(0.0, 0.0, kGravityMps2);
  state_.vel_ned_mps += accel_ned * h;
  state_.pos_ned_m += state_.vel_ned_mps * h;
  const Eigen::Vector3d inertia(p_.ixx_kgm2, p_.iyy_kgm2, p_.izz_kgm2);
  const Eigen::Vector3d iw = inertia.cwiseProduct(w);
  const Eigen::Vector3d w_dot = (torque_body - w.cross(iw)).cwiseQuotient(inertia);
  state_.rates_body_radps += w_dot * h;
  state_.att_body_to_ned = integrate_attitude(state_.att_body_to_ned, state_.rates_body_radps, h);
  state_.specific_force_body_mps2 = r_nb.transpose() * (force_ned / p_.mass_kg);
  state_.on_ground = touching;
  state_.height_agl_m = -state_.pos_ned_m.z();
  t_s_ += h;

  // Tilt beyond crash_tilt_deg <=> the body z axis' down component below its cosine.
  const Eigen::Quaterniond& q = state_.att_body_to_ned;
  const double r22 = 1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y());
  if (r22 < cos_crash_tilt_ && state_.height_agl_m < p_.crash_tilt_height_m) {
    latch_crash(CrashKind::kTipOver, -1);
  }
}

}  // namespace rvp::fieldsim
