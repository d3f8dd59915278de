// Sensor calibration parameters -> estimator: the compass hard-iron offset (COMPASS_OFS_X/Y/Z,
// mGauss, added to the raw field) and the accelerometer offset (INS_ACCOFFS_X/Y/Z, m/s/s,
// subtracted from the raw specific force), as ArduPilot's AP_Compass / AP_InertialSensor apply
// them. The values come from a pre-flight calibration (the field simulator's: fieldsim
// preflight_calibration.hpp) and reach the vehicle as ordinary parameter sets, so a log's
// parameter events carry them and the replay applies the same calibration.
//
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/estimator.hpp"
#include "core/control/param_table.hpp"

namespace rvp::core {

void load_sensor_calibration(const ParamTable& params, EstimatorConfig* config) noexcept;

// True for the calibration parameters above (the vehicle's sensor setup, not a flight decision).
bool is_sensor_calibration(ParamId id) noexcept;

}  // namespace rvp::core
