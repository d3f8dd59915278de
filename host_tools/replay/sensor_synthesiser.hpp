// SensorSynthesiser: the sensor readings a noiseless vehicle in the replayed state would produce,
// as the SensorFrame the autopilot reads (replay policy SensorSource::kSynthesised).
//   IMU every tick: gyro = body rates; accel = specific force R^T (a_ned - g e_z) from the
//   model's acceleration of the last step (disturbance included);
//   GPS at gps_rate_hz: position and velocity delayed by the autopilot's GPS_DELAY_MS (the
//   estimator compensates that latency, so undelayed GPS would bias it during manoeuvres);
//   baro: altitude above the origin; mag: earth field rotated into the body; rangefinder:
//   height above the ground along body z (quad only), unhealthy beyond range_max_m or tilted
//   beyond 60 deg (the field simulator's sensor). The ground is the plane D = 0, the one the
//   estimator's rangefinder fusion assumes (core/control/estimator.cpp: flat ground at home
//   altitude) — not the height the vehicle rested at, which is the rangefinder's own reading
//   above that plane (0.10-0.16 m on the quad): measured from there, every reading was short by
//   it, and the replayed estimator, believing itself lower, climbed (0.03-0.06 m/s mean vertical
//   velocity against the log in every quad mission).
// The compass and accelerometer carry the offsets the vehicle's calibration parameters name
// (COMPASS_OFS_*, INS_ACCOFFS_*: set_param): the replayed vehicle's sensors are taken to be as
// its calibration found them, so the autopilot's correction leaves the ideal readings.
// Host only. Complexity O(1) per tick; allocates at construction only.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "host_tools/replay/replay_input.hpp"

namespace rvp::replay {

class SensorSynthesiser {
 public:
  SensorSynthesiser(const SynthConfig& config, uint32_t loop_rate_hz);

  void set_gps_delay_s(float delay_s);
  // A recorded parameter set in effect at the first arming (the replayer passes those, whatever
  // the policy: they describe the sensors): GPS_DELAY_MS and the sensor calibration shape the
  // synthesised readings; other names are ignored.
  void set_param(const std::string& name, float value);

  // The frame for control tick `tick` (t_us) from the state at that tick and the NED
  // acceleration acting on it. Ticks must be consecutive (from the replay's first tick, which is
  // not 0 for a log that starts late: the GPS delay then holds the first state until it has
  // history).
  rvp::core::SensorFrame synthesise(uint64_t tick, uint64_t t_us, const rvp::core::VehicleState& s,
                                    const float accel_ned_mps2[3]);

 private:
  struct PosVel {
    float pos[3];
    float vel[3];
  };
  bool due(uint64_t tick, uint32_t rate_hz) const;

  SynthConfig cfg_;
  uint32_t loop_hz_;
  std::vector<PosVel> history_;  // ring, one entry per tick
  size_t delay_ticks_ = 0;
  uint64_t synthesised_ = 0;  // frames returned so far (history entries that hold a state)
  float mag_offset_ga_[3] = {0.0f, 0.0f, 0.0f};      // in the raw reading (= -COMPASS_OFS)
  float accel_offset_mps2_[3] = {0.0f, 0.0f, 0.0f};  // in the raw reading (= INS_ACCOFFS)
  rvp::core::SensorFrame held_{};
};

// Body->NED rotation (row-major) of ZYX Euler angles, float.
void dcm_from_euler(const float euler_rad[3], float dcm[3][3]);

}  // namespace rvp::replay
