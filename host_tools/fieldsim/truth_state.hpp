// TruthState: the physical state of the simulated vehicle, as the sensors and the ground-truth
// trace see it. Host only; double precision (the world is not the vehicle: DESIGN.md §5 applies
// to the vehicle's arithmetic, not to the simulator's).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rvp::fieldsim {

struct TruthState {
  Eigen::Vector3d pos_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond att_body_to_ned = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rates_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_body_mps2 = Eigen::Vector3d(0.0, 0.0, -9.80665);
  double height_agl_m = 0.0;  // height of the body origin above the ground
  bool on_ground = true;
};

// Roll, pitch, yaw (ZYX) in radians from a body-to-NED quaternion; yaw in (-pi, pi].
Eigen::Vector3d euler_zyx(const Eigen::Quaterniond& q);

// Body-to-NED quaternion from ZYX Euler angles.
Eigen::Quaterniond quat_from_euler(double roll, double pitch, double yaw);

constexpr double kGravityMps2 = 9.80665;

}  // namespace rvp::fieldsim
