// VirtualVehicle: the vehicle of a replay - the identified model (core/model, the same code the
// on-board logger predicts with) stepped by the autopilot's commands, plus the re-applied
// disturbance (paper Algorithm 1 lines 6-8: a(t) <- a(t) + d, s(t+1) <- simulation(s(t), a(t))),
// plus the world facts the model lacks: the flat ground the vehicle starts on and the mapped
// obstacles. Contact with either decides the replayed crash with the field simulator's crash
// notion (fieldsim::CrashState; thresholds of fieldsim's QuadPlantParams / RoverPlantParams:
// impact speed, tilt near the ground, obstacle contact).
//
// Ground: down = ground_d_m (where the vehicle started). On it the vehicle rests (velocity and
// roll/pitch/rates zeroed) until the commanded thrust lifts it.
// Host only. Complexity O(obstacles) per step; allocates no after construction.
#pragma once
#include <vector>

#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "core/model/command_lag.hpp"
#include "host_tools/fieldsim/crash_state.hpp"
#include "host_tools/fieldsim/obstacle_map.hpp"
#include "host_tools/replay/replay_input.hpp"
#include "host_tools/replay/replay_outcome.hpp"

namespace rvp::replay {

class VirtualVehicle {
 public:
  VirtualVehicle(const ReplayInput& input, const rvp::core::VehicleState& initial);

  // One control period dt_s with command u and disturbance d (NED linear, body angular).
  void step(const rvp::core::ActuatorCommand& u, const DisturbanceSample& d, float dt_s, double t_s);

  // State synchronisation (Algorithm 1 lines 9-11). Contact state follows the new state.
  void sync(const rvp::core::VehicleState& s);
  // Synchronisation by correction: adds c's position, velocity, attitude (angles wrapped) and
  // body-rate deltas.
  void correct(const SyncCorrection& c);

  const rvp::core::VehicleState& state() const { return s_; }
  // NED acceleration of the last step (model + disturbance; zero while resting on the ground).
  const float* accel_ned_mps2() const { return accel_ned_mps2_; }
  const rvp::fieldsim::CrashState& crash() const { return crash_; }
  float ground_d_m() const { return ground_d_m_; }
  bool on_ground() const { return on_ground_; }
  int contact_obstacle() const { return contact_obstacle_; }
  double contact_s() const { return contact_s_; }

 private:
  void latch(rvp::fieldsim::CrashKind kind, int obstacle, double t_s);
  void update_rest_state();  // contact with the ground after the state was overwritten
  void ground_contact(double t_s);
  void obstacle_contact(const rvp::core::VehicleState& before, float dt_s, double t_s, bool pushing);
  static constexpr float kPushThrottle = 0.05f;  // |throttle| below this: coasting, not pushing

  bool quad_;
  rvp::core::model::QuadCoefficients qc_;
  rvp::core::model::RoverCoefficients rc_;
  bool lagged_;
  rvp::core::model::CommandLag lag_;
  rvp::fieldsim::ObstacleMap obstacles_;
  rvp::core::VehicleState s_{};
  float accel_ned_mps2_[3] = {0.0f, 0.0f, 0.0f};
  float ground_d_m_ = 0.0f;
  bool on_ground_ = true;
  rvp::fieldsim::CrashState crash_;
  double impact_mps_ = 3.0;
  double tilt_deg_ = 60.0;
  double tilt_height_m_ = 0.6;
  double radius_m_ = 0.3;
  int contact_obstacle_ = -1;
  double contact_s_ = 0.0;
};

}  // namespace rvp::replay
