// Pre-flight sensor calibration, as an ArduPilot vehicle gets it before it may arm: the compass
// calibration (the onboard calibrator's sphere fit over many orientations -> COMPASS_OFS_X/Y/Z)
// and the accelerometer calibration (still poses -> INS_ACCOFFS_X/Y/Z). Host only.
//
// The vehicle's own sensors (a SensorSuite with the flight's configuration and seed, i.e. the
// same hardware) are read while the vehicle is held still in kPoses orientations (every
// combination of 4 rolls, 3 pitches and 3 yaws), each for kHoldS. The offsets come from sphere
// fits over those readings alone (sphere_fit.hpp): the compass over every fresh sample, the
// accelerometer over each pose's mean. Nothing here reads the simulator's offset constants.
// The result is applied as ordinary parameter sets before arming (flight_runner.cpp), so the
// on-board log records them and a replay applies the same calibration.
//
// Complexity O(poses x hold ticks); allocates the sample lists. Deterministic (seed only).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "host_tools/fieldsim/sensor_suite.hpp"
#include "host_tools/fieldsim/sphere_fit.hpp"

namespace rvp::fieldsim {

struct CalibrationParam {
  std::string name;
  float value = 0.0f;
};

struct PreflightCalibration {
  SphereFitResult compass;        // centre = the hard-iron offset estimate (Gauss)
  SphereFitResult accelerometer;  // centre = the accelerometer offset estimate (m/s/s)
  std::vector<CalibrationParam> params;  // COMPASS_OFS_* (mGauss), INS_ACCOFFS_*; empty if a fit failed
};

PreflightCalibration calibrate_sensors(const SensorConfig& config, uint64_t seed);

}  // namespace rvp::fieldsim
