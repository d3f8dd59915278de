// FlightRunner: flies one scenario. The composition of the world (truth plant, wind, obstacles,
// sensors, spoofing attacker) with the vehicle's autopilot (core/control), at the autopilot's
// loop rate (quad 400 Hz, rover 50 Hz), until the accident or the scenario's duration. Host only.
//
// Before tick 0: the pre-flight sensor calibration's parameter sets (FlyOptions), at t = 0.
// Per tick k (t = k / rate): apply the scenario events due at t (in time, then file order);
// sample the sensors from the truth state at t; let the spoofer alter them; run the autopilot;
// report the tick to the observer; step the plant over [t, t + dt) in the wind at t; check the
// accident definition. Deterministic: same scenario, seed and options give the same results bit
// for bit (no wall clock, no unordered containers, disturbances keyed by time: noise_stream.hpp).
//
// Disabling an event (what-if re-flight) skips its action but keeps every disturbance sequence.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/control/nav_target.hpp"
#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "core/hil/hil_config.hpp"
#include "host_tools/fieldsim/accident_detector.hpp"
#include "host_tools/fieldsim/flight_event.hpp"
#include "host_tools/fieldsim/truth_state.hpp"
#include "scenario.pb.h"

namespace rvp::fieldsim {

class FlightTap;  // flight_tap.hpp

class AutopilotPort;  // autopilot_port.hpp

struct FlyOptions {
  std::optional<uint64_t> seed;      // overrides Scenario.seed
  std::set<int> disabled_events;     // indices into Scenario.event
  std::set<int> disabled_gusts;      // indices into Scenario.environment.gust
  std::function<void(double fraction, double t_s)> progress;  // called about every 1 %
  bool profile_trace = false;        // fly_to_directory also writes profile.csv (sysid input)
  // Calibrate the compass and accelerometer before arming and set COMPASS_OFS_* / INS_ACCOFFS_*
  // (preflight_calibration.hpp), as an ArduPilot vehicle must be. false: fly uncalibrated.
  bool preflight_calibration = true;
  // Replaces the autopilot port with a wrapper of it (HIL command recording, hil_inputs_writer.hpp).
  std::function<std::unique_ptr<AutopilotPort>(std::unique_ptr<AutopilotPort>)> wrap_autopilot;
  // When set, fly_to_directory also writes hil_inputs.bin with this configuration (the one the
  // on-board log was written with). Not owned.
  const rvp::core::hil::HilConfig* hil_config = nullptr;
  FlightTap* tap = nullptr;          // the vehicle's passengers (on-board logger); not owned
};

struct TickRecord {
  uint64_t tick = 0;
  double t_s = 0.0;
  const TruthState* truth = nullptr;
  const rvp::core::SensorFrame* frame = nullptr;  // what the autopilot read (after spoofing)
  const rvp::core::ActuatorCommand* cmd = nullptr;
  const rvp::core::VehicleState* estimate = nullptr;
  const rvp::core::NavTarget* nav_target = nullptr;            // the controllers' references
  const rvp::core::AttitudeTarget* attitude_target = nullptr;  // of this tick
  Eigen::Vector3d wind_ned_mps = Eigen::Vector3d::Zero();
  double battery_v = 0.0;
  bool armed = false;
  bool on_mission = false;
  double path_deviation_m = 0.0;
};

class FlightObserver {
 public:
  virtual ~FlightObserver() = default;
  virtual void on_tick(const TickRecord& /*r*/) {}
};

struct FlightResult {
  std::string scenario_name;
  rvp::proto::VehicleType vehicle = rvp::proto::VEHICLE_UNKNOWN;
  uint64_t seed = 0;
  double rate_hz = 0.0;
  uint64_t ticks = 0;
  double flown_s = 0.0;
  Accident accident;
  std::vector<FlightEvent> events;  // scenario events and autopilot events, in time order
  bool mission_complete = false;
  double crosstrack_rms_m = 0.0;  // truth horizontal distance from the planned path, on mission
  double crosstrack_max_m = 0.0;
  uint64_t crosstrack_samples = 0;
  Eigen::Vector3d final_pos_ned_m = Eigen::Vector3d::Zero();
  std::string final_mode;
  bool final_armed = false;
};

FlightResult fly(const rvp::proto::Scenario& scenario, const FlyOptions& options,
                 FlightObserver* observer = nullptr);

// Name of an attack kind as written in events.csv ("param_tampering", ...; "" for none).
std::string attack_name(rvp::proto::AttackKind k);
std::string sensor_name(rvp::proto::Sensor s);

}  // namespace rvp::fieldsim
