#include "core/control/sensor_calibration.hpp"

namespace rvp::core {
namespace {

constexpr ParamId kCompassOfs[3] = {ParamId::COMPASS_OFS_X, ParamId::COMPASS_OFS_Y, ParamId::COMPASS_OFS_Z};
constexpr ParamId kAccelOffs[3] = {ParamId::INS_ACCOFFS_X, ParamId::INS_ACCOFFS_Y, ParamId::INS_ACCOFFS_Z};

}  // namespace

void load_sensor_calibration(const ParamTable& params, EstimatorConfig* config) noexcept {
  constexpr float kGaussPerMilliGauss = 0.001f;
  for (int i = 0; i < 3; ++i) {
    config->mag_offset_ga[i] = params.get(kCompassOfs[i]) * kGaussPerMilliGauss;
    config->accel_offset_mps2[i] = params.get(kAccelOffs[i]);
  }
}

bool is_sensor_calibration(ParamId id) noexcept {
  for (int i = 0; i < 3; ++i) {
    if (id == kCompassOfs[i] || id == kAccelOffs[i]) return true;
  }
  return false;
}

}  // namespace rvp::core
