// AutopilotPort: the simulator's handle on the vehicle's control software, one interface over
// core/control's CopterAutopilot and RoverAutopilot (which share a shape but not a base class).
// The simulator drives the autopilot only through what a real vehicle exposes: sensor frames in,
// actuator commands out, and GCS-style commands (parameter set, mode, arm, mission upload).
// Host only. make_autopilot_port() returns the port for the scenario's vehicle.
#pragma once
#include <memory>
#include <string>

#include "core/control/event.hpp"
#include "core/control/mission.hpp"
#include "core/control/nav_target.hpp"
#include "core/control/safety_status.hpp"
#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "hal/status.hpp"
#include "scenario.pb.h"

namespace rvp::fieldsim {

class AutopilotPort {
 public:
  virtual ~AutopilotPort() = default;
  virtual double rate_hz() const = 0;
  virtual void set_event_sink(rvp::core::EventSink* sink) = 0;
  virtual rvp::Status set_param(const std::string& name, float value, uint64_t t_us) = 0;
  // Mode by name: "AUTO", "LOITER"/"HOLD", "LAND", "RTL", "GUIDED" (as the vehicle supports).
  virtual rvp::Status set_mode(const std::string& mode, uint64_t t_us) = 0;
  virtual rvp::Status arm(bool arm, uint64_t t_us) = 0;
  virtual void load_mission(const rvp::core::Mission& m, uint64_t t_us) = 0;
  virtual rvp::core::ActuatorCommand update(const rvp::core::SensorFrame& f) = 0;
  virtual const rvp::core::VehicleState& estimate() const = 0;
  virtual bool armed() const = 0;
  virtual rvp::core::MissionProgress progress() const = 0;
  virtual const rvp::core::SafetyStatus& safety() const = 0;
  virtual std::string mode_name() const = 0;
  // The controllers' references of the last tick (what a MAYDAY-style instrumentation records).
  virtual const rvp::core::NavTarget& nav_target() const = 0;
  virtual const rvp::core::AttitudeTarget& attitude_target() const = 0;
};

std::unique_ptr<AutopilotPort> make_autopilot_port(rvp::proto::VehicleType vehicle);

// The mission the scenario describes, as autopilot mission items (quad: TAKEOFF first, LAND at
// the end if asked; rover: waypoints only).
rvp::core::Mission build_mission(const rvp::proto::Scenario& s);

}  // namespace rvp::fieldsim
