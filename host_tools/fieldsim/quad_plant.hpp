// QuadPlant: the truth 6-DOF quadrotor of the field simulator. Host only.
//
// Rigid body with quaternion attitude, semi-implicit Euler on fixed sub-steps (default 2 per
// 400 Hz tick). Per motor: thrust curve with expo nonlinearity, asymmetric first-order spin
// lag, rotor drag torque and spin-up reaction torque, speed scaled by the sagging battery voltage.
// Rotor-induced (linear) and body (quadratic) drag act on the airspeed relative to the wind.
// Four spring-damper landing-gear contacts with Coulomb-capped friction; crash detection for
// impact, tip-over near the ground and obstacle contact (latched in crash()).
//
// The constants live in QuadPlantParams and are never exposed to the vehicle side.
// Motor order and frame: ArduPilot X (1 FR CCW, 2 BL CCW, 3 FL CW, 4 BR CW); body FRD, earth NED.
//
// Complexity O(substeps) per step; allocates nothing; not thread-safe (one per simulation).
#pragma once
#include <array>

#include "host_tools/fieldsim/crash_state.hpp"
#include "host_tools/fieldsim/obstacle_map.hpp"
#include "host_tools/fieldsim/quad_plant_params.hpp"
#include "host_tools/fieldsim/truth_state.hpp"

namespace rvp::fieldsim {

class QuadPlant {
 public:
  explicit QuadPlant(const QuadPlantParams& params = QuadPlantParams{});

  // Resting on the ground at the origin with the given heading, motors stopped.
  void reset_on_ground(double yaw_rad);
  // Free state (tests): anywhere, rotors spinning at the speed of `motor_cmd` at reference voltage.
  void reset_in_air(const Eigen::Vector3d& pos_ned_m, const Eigen::Vector3d& vel_ned_mps,
                    const Eigen::Quaterniond& att, double motor_cmd);

  // Advances by dt_s (split into `substeps` equal steps). motor_cmd in 0..1 (clamped);
  // wind_ned_mps is the air velocity; ext_force_ned_n an extra force on the body.
  void step(double dt_s, const std::array<double, 4>& motor_cmd, const Eigen::Vector3d& wind_ned_mps,
            const Eigen::Vector3d& ext_force_ned_n, const ObstacleMap& obstacles, int substeps = 2);

  const TruthState& state() const { return state_; }
  const CrashState& crash() const { return crash_; }  // t_s is the plant's own elapsed time
  double battery_v() const { return battery_v_; }
  double elapsed_s() const { return t_s_; }
  const std::array<double, 4>& rotor_radps() const { return rotor_radps_; }

 private:
  void substep(double h, const std::array<double, 4>& cmd, const Eigen::Vector3d& wind,
               const Eigen::Vector3d& ext_force, const ObstacleMap& obstacles);
  double thrust_fraction(double cmd) const;
  void latch_crash(CrashKind kind, int obstacle);

  QuadPlantParams p_;
  TruthState state_;
  CrashState crash_;
  std::array<double, 4> rotor_radps_{};
  std::array<Eigen::Vector3d, 4> motor_pos_body_m_;
  std::array<double, 4> spin_sign_{};  // +1 CCW (seen from above), -1 CW
  std::array<Eigen::Vector3d, 4> gear_body_m_;
  double thrust_full_n_ = 0.0;  // per motor, full command at reference voltage
  double gear_k_npm_ = 0.0;
  double gear_c_nspm_ = 0.0;
  double battery_v_ = 0.0;
  double charge_used_ah_ = 0.0;
  double current_a_ = 0.0;
  double t_s_ = 0.0;
  // Motor-lag factors 1 - exp(-h / tau) for the last sub-step length (recomputed when h changes).
  double lag_h_s_ = -1.0;
  double lag_up_ = 0.0;
  double lag_down_ = 0.0;
  double cos_crash_tilt_ = 0.0;  // cos(crash_tilt_deg): the tilt test without an acos per step
};

}  // namespace rvp::fieldsim
