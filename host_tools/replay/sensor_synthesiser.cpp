#include "host_tools/replay/sensor_synthesiser.hpp"

#include <algorithm>
#include <cmath>

#include "core/model/quad_model.hpp"

namespace rvp::replay {

void dcm_from_euler(const float e[3], float m[3][3]) {
  const float cr = std::cos(e[0]), sr = std::sin(e[0]);
  const float cp = std::cos(e[1]), sp = std::sin(e[1]);
  const float cy = std::cos(e[2]), sy = std::sin(e[2]);
  m[0][0] = cp * cy;
  m[0][1] = sr * sp * cy - cr * sy;
  m[0][2] = cr * sp * cy + sr * sy;
  m[1][0] = cp * sy;
  m[1][1] = sr * sp * sy + cr * cy;
  m[1][2] = cr * sp * sy - sr * cy;
  m[2][0] = -sp;
  m[2][1] = sr * cp;
  m[2][2] = cr * cp;
}

SensorSynthesiser::SensorSynthesiser(const SynthConfig& config, uint32_t loop_rate_hz)
    : cfg_(config), loop_hz_(loop_rate_hz) {
  history_.assign(std::max<size_t>(1, loop_rate_hz), PosVel{});  // up to 1 s of delay
  set_gps_delay_s(0.15f);
  held_.gps.has_fix = true;
  held_.gps.num_sats = 14;
  held_.gps.hacc_m = 0.5f;
  held_.range.healthy = false;
  held_.range.dist_m = cfg_.range_max_m;
}

void SensorSynthesiser::set_gps_delay_s(float delay_s) {
  const float ticks = std::round(std::max(0.0f, delay_s) * static_cast<float>(loop_hz_));
  delay_ticks_ = std::min(history_.size() - 1, static_cast<size_t>(ticks));
}

void SensorSynthesiser::set_param(const std::string& name, float value) {
  if (name == "GPS_DELAY_MS") set_gps_delay_s(value * 1e-3f);
  const std::string axes = "XYZ";
  for (size_t i = 0; i < 3; ++i) {
    if (name == std::string("COMPASS_OFS_") + axes[i]) mag_offset_ga_[i] = -value * 1e-3f;
    if (name == std::string("INS_ACCOFFS_") + axes[i]) accel_offset_mps2_[i] = value;
  }
}

bool SensorSynthesiser::due(uint64_t tick, uint32_t rate_hz) const {
  // Reading k of a sensor at rate f is due on the first tick at or after k / f, as the vehicle's
  // sensors arrive: "every loop/f-th tick" rounds a rate that does not divide the loop up (a
  // 20 Hz barometer at the rover's 50 Hz read at 25 Hz).
  if (rate_hz == 0 || rate_hz >= loop_hz_) return true;
  if (tick == 0) return true;
  return tick * rate_hz / loop_hz_ != (tick - 1) * rate_hz / loop_hz_;
}

rvp::core::SensorFrame SensorSynthesiser::synthesise(uint64_t tick, uint64_t t_us,
                                                     const rvp::core::VehicleState& s,
                                                     const float accel_ned_mps2[3]) {
  rvp::core::SensorFrame f = held_;
  f.t_us = t_us;
  float r[3][3];
  dcm_from_euler(s.euler_rad, r);
  const float g = rvp::core::model::kGravityMps2;
  const float sf_ned[3] = {accel_ned_mps2[0], accel_ned_mps2[1], accel_ned_mps2[2] - g};
  for (int i = 0; i < 3; ++i) {
    f.imu.gyro_body_radps[i] = s.rates_body_radps[i];
    f.imu.accel_body_mps2[i] =
        r[0][i] * sf_ned[0] + r[1][i] * sf_ned[1] + r[2][i] * sf_ned[2] + accel_offset_mps2_[i];
  }

  const size_t slot = static_cast<size_t>(tick % history_.size());
  for (int i = 0; i < 3; ++i) {
    history_[slot].pos[i] = s.pos_ned_m[i];
    history_[slot].vel[i] = s.vel_ned_mps[i];
  }
  f.gps.fresh = false;
  f.baro.fresh = false;
  f.mag.fresh = false;
  f.range.fresh = false;
  if (due(tick, cfg_.gps_rate_hz)) {
    // A replay of an imported log starts at its first record's tick, not at 0: the delay reaches
    // back only over ticks synthesised (before them the history holds no state, not the origin).
    const uint64_t back = std::min<uint64_t>(synthesised_, delay_ticks_);
    const PosVel& d = history_[static_cast<size_t>((tick - back) % history_.size())];
    for (int i = 0; i < 3; ++i) {
      f.gps.pos_ned_m[i] = d.pos[i];
      f.gps.vel_ned_mps[i] = d.vel[i];
    }
    f.gps.fresh = true;
    f.gps.has_fix = true;
  }
  if (due(tick, cfg_.baro_rate_hz)) {
    f.baro.alt_m = -s.pos_ned_m[2];
    f.baro.fresh = true;
  }
  if (due(tick, cfg_.mag_rate_hz)) {
    const float* b = cfg_.earth_field_ned_ga;
    for (int i = 0; i < 3; ++i) {
      f.mag.field_body_ga[i] = r[0][i] * b[0] + r[1][i] * b[1] + r[2][i] * b[2] + mag_offset_ga_[i];
    }
    f.mag.fresh = true;
  }
  if (cfg_.has_rangefinder && due(tick, cfg_.range_rate_hz)) {
    constexpr float kGroundD_m = 0.0f;       // the estimator's ground plane (header)
    constexpr float kMinCosTilt = 0.5f;      // beyond 60 deg the beam misses (field simulator)
    const float height_m = kGroundD_m - s.pos_ned_m[2];
    const float cos_tilt = r[2][2];
    f.range.fresh = true;
    if (cos_tilt > kMinCosTilt) {
      const float d = height_m / cos_tilt;
      f.range.healthy = d >= 0.05f && d <= cfg_.range_max_m;
      f.range.dist_m = std::clamp(d, 0.0f, cfg_.range_max_m);
    } else {
      f.range.healthy = false;
      f.range.dist_m = cfg_.range_max_m;
    }
  }
  held_ = f;
  ++synthesised_;
  return f;
}

}  // namespace rvp::replay
