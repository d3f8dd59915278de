#include "host_tools/fieldsim/sensor_suite.hpp"

#include <algorithm>
#include <cmath>

namespace rvp::fieldsim {
namespace {

float f32(double v) { return static_cast<float>(v); }

constexpr uint32_t kBiasWalkHz = 50;

bool is_due(uint64_t tick, uint32_t control_hz, uint32_t sensor_hz) {
  // Sample k of a sensor at rate f falls on the first tick at or after k / f.
  if (sensor_hz >= control_hz) return true;
  const uint64_t k_now = tick * sensor_hz / control_hz;
  const uint64_t k_prev = tick == 0 ? UINT64_MAX : (tick - 1) * sensor_hz / control_hz;
  return tick == 0 || k_now != k_prev;
}

}  // namespace

SensorSuite::SensorSuite(const SensorConfig& config, uint64_t seed)
    : cfg_(config),
      gyro_n_(seed, StreamId::kGyro),
      accel_n_(seed, StreamId::kAccel),
      gps_n_(seed, StreamId::kGps),
      baro_n_(seed, StreamId::kBaro),
      mag_n_(seed, StreamId::kMag),
      range_n_(seed, StreamId::kRange) {
  // Turn-on biases: index UINT64_MAX is reserved for the constants of this flight.
  constexpr uint64_t kInit = UINT64_MAX;
  for (uint32_t i = 0; i < 3; ++i) {
    gyro_bias_[i] = 0.004 * gyro_n_.gaussian(kInit, i);
    accel_bias_[i] = 0.06 * accel_n_.gaussian(kInit, i);
    mag_offset_[i] = 0.01 * mag_n_.gaussian(kInit, i);
    gps_wander_[i] = (i == 2 ? 1.5 : 1.0) * cfg_.gps_wander_sigma_m * gps_n_.gaussian(kInit, i);
  }
  const auto len = static_cast<size_t>(std::ceil(cfg_.gps_latency_s * cfg_.control_rate_hz)) + 2U;
  history_.assign(len, HistoryEntry{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  held_ = rvp::core::SensorFrame{};
}

rvp::core::SensorFrame SensorSuite::sample(uint64_t tick, const TruthState& truth) {
  using rvp::core::SensorFrame;
  SensorFrame f = held_;
  f.t_us = tick * 1000000ULL / cfg_.control_rate_hz;
  f.gps.fresh = false;
  f.baro.fresh = false;
  f.mag.fresh = false;
  f.range.fresh = false;

  // IMU: every tick. Three normal pairs cover the six white-noise axes.
  const NoiseStream::Pair g01 = gyro_n_.gaussian_pair(tick, 0);
  const NoiseStream::Pair g2a0 = gyro_n_.gaussian_pair(tick, 1);  // gyro z, accel x
  const NoiseStream::Pair a12 = accel_n_.gaussian_pair(tick, 0);
  const double gyro_w[3] = {g01.a, g01.b, g2a0.a};
  const double accel_w[3] = {g2a0.b, a12.a, a12.b};
  // Bias random walks advance at kBiasWalkHz (steps of sigma * sqrt(1 / kBiasWalkHz)): the same
  // drift statistics as a per-tick walk, at a fraction of the draws.
  if (is_due(tick, cfg_.control_rate_hz, kBiasWalkHz)) {
    const uint64_t k = bias_index_++;
    const double sq = std::sqrt(1.0 / std::min<double>(kBiasWalkHz, cfg_.control_rate_hz));
    const NoiseStream::Pair b0 = gyro_n_.gaussian_pair(k, 8);
    const NoiseStream::Pair b1 = gyro_n_.gaussian_pair(k, 9);
    const NoiseStream::Pair b2 = accel_n_.gaussian_pair(k, 8);
    const double gb[3] = {b0.a, b0.b, b1.a};
    const double ab[3] = {b1.b, b2.a, b2.b};
    for (int i = 0; i < 3; ++i) {
      gyro_bias_[i] += cfg_.gyro_bias_walk * sq * gb[i];
      accel_bias_[i] += cfg_.accel_bias_walk * sq * ab[i];
    }
  }
  for (uint32_t i = 0; i < 3; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    f.imu.gyro_body_radps[i] = f32(truth.rates_body_radps[ii] + gyro_bias_[ii] + cfg_.gyro_noise_radps * gyro_w[i]);
    f.imu.accel_body_mps2[i] = f32(truth.specific_force_body_mps2[ii] + accel_bias_[ii] +
                                   cfg_.accel_noise_mps2 * accel_w[i]);
  }

  // Truth history for the GPS latency.
  history_[tick % history_.size()] = HistoryEntry{truth.pos_ned_m, truth.vel_ned_mps};

  if (is_due(tick, cfg_.control_rate_hz, cfg_.gps_rate_hz)) {
    const uint64_t k = gps_index_++;
    const auto lag_ticks = static_cast<uint64_t>(std::llround(cfg_.gps_latency_s * cfg_.control_rate_hz));
    const uint64_t src = tick >= lag_ticks ? tick - lag_ticks : 0;
    const HistoryEntry& h = history_[src % history_.size()];
    const double gps_dt = 1.0 / cfg_.gps_rate_hz;
    const double a = std::exp(-gps_dt / cfg_.gps_wander_tau_s);
    for (uint32_t i = 0; i < 3; ++i) {
      const double sigma = (i == 2 ? 1.5 : 1.0) * cfg_.gps_wander_sigma_m;
      gps_wander_[i] = a * gps_wander_[i] + sigma * std::sqrt(1.0 - a * a) * gps_n_.gaussian(k, i);
    }
    double extra = 0.0;
    uint8_t sats = 14;
    bool fix = true;
    for (const CanyonRegion& c : cfg_.canyons) {
      if (h.pos.x() >= c.north_min_m && h.pos.x() <= c.north_max_m && h.pos.y() >= c.east_min_m &&
          h.pos.y() <= c.east_max_m) {
        extra = std::max(extra, c.extra_noise_m);
        if (c.num_sats > 0) sats = static_cast<uint8_t>(std::min<uint32_t>(c.num_sats, sats));
        if (c.no_fix) fix = false;
      }
    }
    for (uint32_t i = 0; i < 3; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      const double white = (i == 2 ? 2.0 : 1.0) * cfg_.gps_white_m * gps_n_.gaussian(k, 3U + i);
      const double canyon = (i == 2 ? 1.5 : 1.0) * extra * gps_n_.gaussian(k, 6U + i);
      f.gps.pos_ned_m[i] = f32(h.pos[ii] + gps_wander_[ii] + white + canyon);
      f.gps.vel_ned_mps[i] = f32(h.vel[ii] + cfg_.gps_vel_noise_mps * (1.0 + extra) *
                                                 gps_n_.gaussian(k, 9U + i));
    }
    f.gps.fresh = true;
    f.gps.has_fix = fix;
    f.gps.num_sats = fix ? sats : 0;
    f.gps.hacc_m = f32(0.6 + 2.0 * extra + (sats < 8 ? 1.0 : 0.0));
  }

  if (is_due(tick, cfg_.control_rate_hz, cfg_.baro_rate_hz)) {
    const uint64_t k = baro_index_++;
    baro_drift_m_ += cfg_.baro_drift_mps_sqrt * std::sqrt(1.0 / cfg_.baro_rate_hz) * baro_n_.gaussian(k, 1);
    f.baro.fresh = true;
    f.baro.alt_m = f32(-truth.pos_ned_m.z() + baro_drift_m_ + cfg_.baro_noise_m * baro_n_.gaussian(k, 0));
  }

  if (is_due(tick, cfg_.control_rate_hz, cfg_.mag_rate_hz)) {
    const Eigen::Vector3d b = truth.att_body_to_ned.conjugate() * earth_field_ned_ga();
    for (uint32_t i = 0; i < 3; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      f.mag.field_body_ga[i] = f32(b[ii] + mag_offset_[ii] + 0.003 * mag_n_.gaussian(tick, i));
    }
    f.mag.fresh = true;
  }

  if (cfg_.has_rangefinder && is_due(tick, cfg_.control_rate_hz, cfg_.range_rate_hz)) {
    const Eigen::Matrix3d r = truth.att_body_to_ned.toRotationMatrix();
    const double cos_tilt = r(2, 2);
    const double h = std::max(0.0, truth.height_agl_m);
    f.range.fresh = true;
    if (cos_tilt > 0.5) {
      const double d = h / cos_tilt;
      const double noisy = d + (0.02 + 0.005 * d) * range_n_.gaussian(tick, 0);
      f.range.healthy = d >= 0.05 && d <= cfg_.range_max_m;
      f.range.dist_m = f32(std::clamp(noisy, 0.0, cfg_.range_max_m));
    } else {
      f.range.healthy = false;
      f.range.dist_m = f32(cfg_.range_max_m);
    }
  }

  held_ = f;
  return f;
}

}  // namespace rvp::fieldsim
