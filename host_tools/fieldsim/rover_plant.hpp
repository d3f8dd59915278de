// RoverPlant: the truth ground rover of the field simulator. Host only.
//
// Dynamic bicycle on flat ground: body-frame forward/lateral velocity and yaw rate; lateral tyre
// forces linear in slip angle and saturating (tanh) at mu * axle load; rolling resistance and
// aerodynamic drag on the airspeed; steering servo with angle, rate and lag limits; drive motor
// with lag and back-EMF taper. At very low speed the slip angles are regularised so that the
// model stays well-posed standing still. Obstacles push back through a spring-damper contact;
// the plant reports contact (and how long it has lasted) and latches a crash only for a hit faster
// than the rover survives. Whether sustained pushing is an accident is the accident definition's
// decision (accident_detector.hpp).
//
// Input: motor[0] throttle -1..1 (negative brakes, then reverses), motor[1] steering -1..1
// (+ = right). Complexity O(substeps) per step; allocates nothing.
#pragma once
#include <array>

#include "host_tools/fieldsim/crash_state.hpp"
#include "host_tools/fieldsim/obstacle_map.hpp"
#include "host_tools/fieldsim/rover_plant_params.hpp"
#include "host_tools/fieldsim/truth_state.hpp"

namespace rvp::fieldsim {

class RoverPlant {
 public:
  explicit RoverPlant(const RoverPlantParams& params = RoverPlantParams{});

  void reset(double yaw_rad);
  void step(double dt_s, double throttle, double steering, const Eigen::Vector3d& wind_ned_mps,
            const Eigen::Vector3d& ext_force_ned_n, const ObstacleMap& obstacles, int substeps = 4);

  const TruthState& state() const { return state_; }
  const CrashState& crash() const { return crash_; }
  bool in_contact() const { return contact_obstacle_ >= 0; }
  int contact_obstacle() const { return contact_obstacle_; }
  // Time spent pushing (drive force above rolling resistance) in the current contact.
  double contact_duration_s() const { return contact_s_; }
  double steer_angle_rad() const { return steer_rad_; }
  double elapsed_s() const { return t_s_; }

 private:
  void substep(double h, double throttle, double steering, const Eigen::Vector3d& wind,
               const Eigen::Vector3d& ext_force, const ObstacleMap& obstacles);

  RoverPlantParams p_;
  TruthState state_;
  CrashState crash_;
  double yaw_rad_ = 0.0;
  double vx_ = 0.0;  // body forward m/s
  double vy_ = 0.0;  // body right m/s
  double r_ = 0.0;   // yaw rate rad/s
  double steer_rad_ = 0.0;
  double drive_n_ = 0.0;
  int contact_obstacle_ = -1;
  double contact_s_ = 0.0;
  double t_s_ = 0.0;
};

}  // namespace rvp::fieldsim
