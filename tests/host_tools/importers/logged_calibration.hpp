// LoggedCalibration: the sensor calibration a flight has set so far (its COMPASS_OFS_* /
// INS_ACCOFFS_* parameter sets) and the readings corrected by it, as ArduPilot and PX4 log them
// (both log the calibrated IMU and compass, not the raw one): what our estimator computes from
// the raw reading (core/control/sensor_calibration.hpp: the offset added to the field,
// subtracted from the specific force), in the same float operations. Test support, header only.
#pragma once
#include <string>

#include "core/control/sensor_frame.hpp"

namespace rvp::test {

struct LoggedCalibration {
  float mag_ofs_mgauss[3] = {0.0f, 0.0f, 0.0f};
  float accel_offs_mps2[3] = {0.0f, 0.0f, 0.0f};
  void note(const char* name, float value) {
    const std::string n(name);
    for (int k = 0; k < 3; ++k) {
      const char axis = "XYZ"[k];
      if (n == std::string("COMPASS_OFS_") + axis) mag_ofs_mgauss[k] = value;
      if (n == std::string("INS_ACCOFFS_") + axis) accel_offs_mps2[k] = value;
    }
  }
  float corrected_field_ga(const rvp::core::MagSample& m, int k) const {
    return m.field_body_ga[k] + mag_ofs_mgauss[k] * 0.001f;
  }
  float corrected_accel_mps2(const rvp::core::ImuSample& imu, int k) const {
    return imu.accel_body_mps2[k] - accel_offs_mps2[k];
  }
};

}  // namespace rvp::test
