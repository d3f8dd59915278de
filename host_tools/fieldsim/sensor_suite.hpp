// SensorSuite: the vehicle's sensors as seen from the physical world. Host only.
//
// Turns the truth state into the raw readings the autopilot reads each control tick
// (rvp::core::SensorFrame): IMU every tick (gyro + specific force, white noise + bias random
// walk), GPS at 5 Hz with 150 ms latency and a slowly wandering position error (Gauss-Markov) plus
// white noise and urban-canyon degradation, barometer at 20 Hz with noise and drift, compass at
// 50 Hz with a hard-iron offset and noise, down-facing rangefinder at 20 Hz. Every random draw
// comes from a NoiseStream indexed by the sample number of that sensor's own clock, so the
// sequence depends on time and seed only.
//
// Complexity O(1) per tick; allocates only at construction; one instance per simulation.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/control/sensor_frame.hpp"
#include "host_tools/fieldsim/noise_stream.hpp"
#include "host_tools/fieldsim/truth_state.hpp"

namespace rvp::fieldsim {

struct CanyonRegion {
  double north_min_m = 0.0;
  double north_max_m = 0.0;
  double east_min_m = 0.0;
  double east_max_m = 0.0;
  double extra_noise_m = 0.0;
  uint32_t num_sats = 0;
  bool no_fix = false;
};

struct SensorConfig {
  uint32_t control_rate_hz = 400;
  uint32_t gps_rate_hz = 5;
  double gps_latency_s = 0.15;
  double gps_wander_sigma_m = 0.35;  // horizontal Gauss-Markov std
  double gps_wander_tau_s = 30.0;
  double gps_white_m = 0.10;
  double gps_vel_noise_mps = 0.06;
  uint32_t baro_rate_hz = 20;
  double baro_noise_m = 0.08;
  double baro_drift_mps_sqrt = 0.01;  // random walk, m per sqrt(s)
  uint32_t mag_rate_hz = 50;
  uint32_t range_rate_hz = 20;
  double range_max_m = 30.0;
  double gyro_noise_radps = 0.003;
  double gyro_bias_walk = 0.00015;  // rad/s per sqrt(s)
  double accel_noise_mps2 = 0.04;
  double accel_bias_walk = 0.002;  // m/s^2 per sqrt(s)
  bool has_rangefinder = true;
  std::vector<CanyonRegion> canyons;
};

class SensorSuite {
 public:
  SensorSuite(const SensorConfig& config, uint64_t seed);

  // Produces the frame for control tick `tick` (t = tick / control_rate_hz) from the truth state
  // at that instant. Ticks must be consecutive from 0.
  rvp::core::SensorFrame sample(uint64_t tick, const TruthState& truth);

  static Eigen::Vector3d earth_field_ned_ga() { return Eigen::Vector3d(0.21, 0.0, 0.43); }

 private:
  struct HistoryEntry {
    Eigen::Vector3d pos;
    Eigen::Vector3d vel;
  };

  SensorConfig cfg_;
  NoiseStream gyro_n_, accel_n_, gps_n_, baro_n_, mag_n_, range_n_;
  Eigen::Vector3d gyro_bias_, accel_bias_, mag_offset_;
  Eigen::Vector3d gps_wander_ = Eigen::Vector3d::Zero();
  double baro_drift_m_ = 0.0;
  std::vector<HistoryEntry> history_;  // ring of recent truth, one entry per tick
  uint64_t gps_index_ = 0;
  uint64_t bias_index_ = 0;
  uint64_t baro_index_ = 0;
  rvp::core::SensorFrame held_{};
};

}  // namespace rvp::fieldsim
