// ReplayInput: everything the replayer needs from an on-board log, as plain host data. The log
// adapter (log_replay_input.hpp) fills it from decoded log records; tests build it by hand. The
// replayer never reads a log itself, so its semantics can be tested on synthetic inputs.
//
// Every sequence is sorted by t_us (the adapter sorts; hand-built inputs must be sorted).
// Times are the vehicle's t_us (microseconds since boot); frames as core/control (NED, FRD).
// Host only; value type (copy it freely; a 75 s quad flight is a few MB).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common.pb.h"
#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "core/model/quad_model.hpp"
#include "core/model/rover_model.hpp"
#include "host_tools/fieldsim/obstacle_map.hpp"
#include "host_tools/replay/replay_event.hpp"
#include "scenario.pb.h"

namespace rvp::replay {

struct ReplayBoot {
  rvp::proto::VehicleType vehicle = rvp::proto::VEHICLE_QUAD;
  uint32_t loop_rate_hz = 400;   // f_m; the replay ticks at this rate
  float state_rate_hz = 2.0f;
  std::string model_id;
  uint64_t model_digest = 0;
};

// The identified model (proto VehicleModel decoded): coefficients for the boot's vehicle.
struct ReplayModel {
  rvp::core::model::QuadCoefficients quad;
  rvp::core::model::RoverCoefficients rover;
  std::string model_id;
  // Feed the model through core/model CommandLag (command_lag.hpp) as sysid fitted it. The
  // on-board logger's disturbance observer does; the log adapter still leaves it off, measured
  // (2026-12-18): on, attitude vs the full-rate estimate improved by up to 0.2 deg, but the
  // suite's p03 what-if without PSC_POSXY_P kept oscillating where its re-flight does not, so one
  // of its two root causes went unnamed. Which one the replay should use is open.
  bool command_lag = false;
};

struct DisturbanceSample {  // proto Disturbance
  uint64_t t_us = 0;
  float lin_accel_ned_mps2[3] = {0.0f, 0.0f, 0.0f};
  float ang_accel_body_radps2[3] = {0.0f, 0.0f, 0.0f};
};

struct StateSample {  // proto State
  uint64_t t_us = 0;
  rvp::core::VehicleState state{};
};

struct RawSensorSample {  // proto RawSensors; a slow sensor is present only if has_* is set
  uint64_t t_us = 0;
  rvp::core::SensorFrame frame{};
  bool has_gps = false;
  bool has_baro = false;
  bool has_mag = false;
  bool has_range = false;
};

// The accident the investigator looks for (proto AccidentDefinition, as in the scenario and
// the field simulator's accident.json), with the world facts it needs: the planned mission (for
// deviation) and the mapped obstacles (for obstacle crashes). recorded_* is what the flight
// showed, when known (accident.json); reproduction compares against it.
struct AccidentSpec {
  rvp::proto::AccidentDefinition definition;
  rvp::proto::Mission planned_mission;
  std::vector<rvp::fieldsim::ObstacleShape> obstacles;
  std::optional<bool> recorded_happened;
  std::string recorded_kind;  // e.g. "crash:obstacle"
  double recorded_t_s = 0.0;
  // The genuine accident position (measured on site, not spoofable; accident.json pos_ned_m),
  // when known. The spoofing analysis verifies the first sensors against it.
  std::optional<std::array<double, 3>> genuine_pos_ned_m;
  std::string recorded_vehicle;  // accident.json "vehicle" ("quad", "rover"), when given
};

// Synthesised-sensor configuration (rates as the vehicle's drivers deliver them).
struct SynthConfig {
  uint32_t gps_rate_hz = 5;
  uint32_t baro_rate_hz = 20;
  uint32_t mag_rate_hz = 50;
  uint32_t range_rate_hz = 20;
  bool has_rangefinder = true;  // quad: down-facing rangefinder
  float range_max_m = 30.0f;
  float earth_field_ned_ga[3] = {0.21f, 0.0f, 0.43f};  // local magnetic field (site constant)
};

// The longest span a replay runs (the importers' limit on covered IMU time, too): a longer one is
// a log with a long hole in it, whose every tick would be replayed.
inline constexpr uint64_t kMaxReplaySpanUs = 6ull * 3600ull * 1000000ull;

struct ReplayInput {
  ReplayBoot boot;
  ReplayModel model;
  std::vector<ReplayEvent> events;              // commanded events, replayable (policy index = position)
  std::vector<ReplayEvent> autopilot_events;    // raised by the autopilot itself; for reference only
  std::vector<DisturbanceSample> disturbances;
  std::vector<StateSample> states;
  std::vector<RawSensorSample> raw_sensors;
  AccidentSpec accident;
  SynthConfig synth;
  // The log's first and last record: the replay runs [t_start_us, t_end_us]. Our vehicles log
  // from boot (t_start_us 0); an imported log starts at its first IMU sample, which is often an
  // hour or more after the autopilot booted.
  uint64_t t_start_us = 0;
  uint64_t t_end_us = 0;

  bool quad() const { return boot.vehicle == rvp::proto::VEHICLE_QUAD; }
};

}  // namespace rvp::replay
