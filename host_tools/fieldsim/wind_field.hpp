// WindField: the air mass the vehicle flies through. Host only.
//
// Wind = steady wind (SIM_WIND_SPD / SIM_WIND_DIR semantics: speed in m/s, direction the wind
// comes FROM in degrees from north) + discrete 1-cosine gusts + Dryden-like turbulence.
// Turbulence is a first-order Gauss-Markov process per axis (the Dryden longitudinal form),
// stepped on its own fixed 400 Hz clock with a fixed reference airspeed (the steady wind speed,
// at least 3 m/s): the "frozen" field convects past the vehicle at the mean wind. It is
// deliberately not driven by the vehicle's own airspeed, so the sequence is a function of time and
// seed only (noise_stream.hpp) and is the same when a mission is re-flown with an event disabled.
//
// Complexity: sample() is O(1) amortised (steps the turbulence clock up to t); allocates nothing
// after construction; not thread-safe (one per simulation).
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "host_tools/fieldsim/noise_stream.hpp"

namespace rvp::fieldsim {

struct GustProfile {
  double t_start_s = 0.0;
  double rise_s = 1.0;
  double hold_s = 1.0;
  double fall_s = 1.0;
  double speed_mps = 0.0;
  double from_dir_deg = 0.0;
};

struct WindConfig {
  double speed_mps = 0.0;     // SIM_WIND_SPD
  double from_dir_deg = 0.0;  // SIM_WIND_DIR
  double turbulence_mps = 0.0;
  double turbulence_length_m = 50.0;
  std::vector<GustProfile> gusts;
};

// Air velocity (where the air moves to) of a wind that blows FROM `from_dir_deg`, NED m/s.
Eigen::Vector3d wind_from_direction(double speed_mps, double from_dir_deg);

// Scalar 1-cosine gust envelope in [0, 1] at time t.
double gust_envelope(const GustProfile& g, double t_s);

class WindField {
 public:
  WindField(const WindConfig& config, uint64_t seed);

  // Wind velocity NED m/s at time t_s. t_s must not decrease between calls.
  Eigen::Vector3d sample(double t_s);

  // Adds a gust at run time (a scheduled gust event). Gusts already started are unaffected.
  void add_gust(const GustProfile& g) { config_.gusts.push_back(g); }

 private:
  WindConfig config_;
  NoiseStream noise_;
  Eigen::Vector3d steady_ned_mps_;
  Eigen::Vector3d turb_state_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d turb_a_ = Eigen::Vector3d::Zero();   // per-axis AR(1) pole
  Eigen::Vector3d turb_b_ = Eigen::Vector3d::Zero();   // per-axis innovation gain
  uint64_t turb_index_ = 0;
};

}  // namespace rvp::fieldsim
