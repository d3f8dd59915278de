// ImportedFlight: a flight read from another autopilot's own log (ArduPilot DataFlash .bin,
// PX4 ULog), resampled onto the control-loop grid our on-board logger runs on, so that the rest of
// RVPlayer (log dump, replay, diagnose) works on it unchanged: write_onboard_log() runs exactly
// the vehicle's logging stack (core::AdaptiveLogger -> ring -> LogWriter -> LogStore, via
// logfile::OnboardLogSink) over the ticks and events and writes an onboard.rvlog.
//
// What an importer must fill, and how:
//   - ticks at loop_rate_hz (400 Hz quad, 50 Hz rover), strictly increasing t_us, one period apart
//     except where the grid restarts after an IMU gap (tick_grid.hpp): the IMU of that
//     tick (nearest or interpolated sample), the other sensors marked fresh only on the tick a new
//     reading arrived, the autopilot's state estimate (interpolated between its log samples, NED
//     from the EKF origin, body rates from the gyro), the motor outputs normalised to 0..1
//     (PWM: (pwm - PWM_MIN) / (PWM_MAX - PWM_MIN) of that vehicle's parameters);
//   - events in time order: parameter sets (the names our ParamTable knows; others are listed in
//     unmapped_params, never silently dropped), mode changes, mission items, arming;
//   - warnings: anything resampled, guessed or skipped, in words a log analyst understands.
// Host only; errors throw std::runtime_error naming the file and what was expected.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/control/event.hpp"
#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "core/logger/logger_model.hpp"

namespace rvp::importers {

enum class ImportedVehicle { kQuad, kRover };

struct ImportedTick {
  rvp::core::SensorFrame frame{};  // frame.t_us is the tick's time
  rvp::core::VehicleState estimate{};
  rvp::core::ActuatorCommand command{};
};

struct ImportedFlight {
  std::string source;  // the imported file
  ImportedVehicle vehicle = ImportedVehicle::kQuad;
  double loop_rate_hz = 400.0;
  std::vector<rvp::core::Event> events;
  std::vector<ImportedTick> ticks;
  std::vector<std::string> unmapped_params;  // "NAME=value at t s" our ParamTable has no slot for
  std::vector<std::string> warnings;
};

// Runs the on-board logger over `f` (events delivered before the first tick at or after their
// time) and writes the medium image to `path`. Throws std::runtime_error.
void write_onboard_log(const ImportedFlight& f, const rvp::core::LoggerModel& model, const std::string& path);

}  // namespace rvp::importers
