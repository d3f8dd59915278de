#include "core/logger/imu_interval_mean.hpp"

namespace rvp::core {

void ImuIntervalMean::add(const ImuSample& s) noexcept {
  if (n_ == 0u) {
    // Copied, not 0 + x: a mean of one reading is the reading itself, -0.0 included.
    for (int i = 0; i < 3; ++i) {
      sum_gyro_[i] = s.gyro_body_radps[i];
      sum_accel_[i] = s.accel_body_mps2[i];
    }
  } else {
    for (int i = 0; i < 3; ++i) {
      sum_gyro_[i] += s.gyro_body_radps[i];
      sum_accel_[i] += s.accel_body_mps2[i];
    }
  }
  n_ += 1u;
}

void ImuIntervalMean::write_mean(float* gyro, float* accel) const noexcept {
  if (n_ == 0u) {
    return;
  }
  if (n_ == 1u) {  // x / 1 is x; skip the divisions on the full-rate path
    for (int i = 0; i < 3; ++i) {
      gyro[i] = sum_gyro_[i];
      accel[i] = sum_accel_[i];
    }
    return;
  }
  const auto n = static_cast<float>(n_);
  for (int i = 0; i < 3; ++i) {
    gyro[i] = sum_gyro_[i] / n;
    accel[i] = sum_accel_[i] / n;
  }
}

}  // namespace rvp::core
