// State-computation replay for the spoofing analysis (paper §IV-B): the vehicle's own
// navigation filter (core/control Estimator, the fusion operators ⊗ of the SCG) re-run over the
// RECORDED sensor readings with a chosen subset of aiding sensors enabled - "replay using only
// the verifiable sensor" vs "replay using only the verified ones". IMU is the filter's
// prediction input and always present; "only IMU" = every aiding sensor off (dead reckoning).
// Open loop: no vehicle model, no autopilot, so a spoofed reading does not act on the replayed
// vehicle (a closed-loop replay would reproduce the spoof's physical effect); the two replays
// differ only in which data path feeds the shared fusion state. The filter applies the vehicle's
// sensor calibration (COMPASS_OFS_*, INS_ACCOFFS_* from the log's parameter sets before arming).
//
// The filter ticks at the loop rate; the IMU reading is held between raw records and a slow
// sensor is fresh only at a record that carries it (as the replayer's SensorSource::kRecorded).
// Optionally the replay switches to the restricted sources only at `restrict_from_s` (before
// that all `anchor` sources: the filter learns its biases from verified sensors first).
// Host only. Complexity O(ticks); allocates the output trace.
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include "core/control/estimator.hpp"
#include "host_tools/replay/replay_input.hpp"

namespace rvp::forensics {

struct StateReplaySample {
  double t_s = 0.0;
  double pos_ned_m[3] = {0.0, 0.0, 0.0};
  double vel_ned_mps[3] = {0.0, 0.0, 0.0};
  double euler_rad[3] = {0.0, 0.0, 0.0};
  double accel_ned_mps2[3] = {0.0, 0.0, 0.0};  // the filter's earth-frame acceleration (gravity removed)
  // The calibrated accelerometer rotated by this filter's attitude, gravity removed, WITHOUT the
  // filter's in-flight accelerometer bias estimate (which GPS aiding would bend towards a spoof).
  double sf_ned_mps2[3] = {0.0, 0.0, 0.0};
  // The recorded compass's heading through this filter's attitude (the estimator's own yaw
  // reference, calibrated field, declination applied); NaN where the record has no fresh reading.
  double mag_heading_rad = std::numeric_limits<double>::quiet_NaN();
  // The same calibrated field rotated to NED by this filter's attitude, gauss (NaN: no reading).
  // With the compass off it is the earth's field plus any spoofed offset, whatever the heading:
  // a body-frame offset along the field does not turn the heading but does change this vector.
  double mag_ned_ga[3] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::quiet_NaN()};
};

struct StateReplayOptions {
  rvp::core::EstimatorSources sources;   // the data paths in use
  // Before this time the filter runs with `anchor` (e.g. the verified sensors until the arming:
  // the biases are learned on the ground). < 0: `sources` from the start.
  double restrict_from_s = -1.0;
  rvp::core::EstimatorSources anchor;
  double t_end_s = -1.0;                 // < 0: the end of the log
  double sample_every_s = 0.02;          // trace decimation
};

std::vector<StateReplaySample> replay_state(const replay::ReplayInput& in, const StateReplayOptions& o);

// The filter configuration of every replay here: the vehicle's sensor calibration and GPS
// latency compensation (COMPASS_OFS_*, INS_ACCOFFS_*, GPS_DELAY_MS) as the log's parameter sets
// before the arming left them (the recorded readings are raw and the fixes that old: the filter
// must treat them as the vehicle's did).
rvp::core::EstimatorConfig calibrated_config(const replay::ReplayInput& in);

// The IMU's own track (paper Eq. 7): from the arming on, the IMU alone. The attitude is the
// gyro integrated from the filter's attitude at the arming (its start-up gyro bias removed); the
// accelerometer, rotated by it, less the accelerometer bias the filter had learned by then, is
// integrated twice from the filter's position and velocity at the arming. Nothing aids it after
// the arming: an aided filter's tilt correction and bias estimate absorb a spoofed GPS drag
// (the tilt correction matches the IMU's velocity change to the GPS's), and an unaided one pulls
// the attitude level in every manoeuvre. The filter (sources `before_arming`) only provides the
// state at the arming (with the compass in `before_arming` its heading at rest, without it yaw 0,
// north). pos / vel / euler / accel_ned_mps2 are the track's; one sample a tick.
std::vector<StateReplaySample> imu_track(const replay::ReplayInput& in,
                                         const rvp::core::EstimatorSources& before_arming, double t_end_s);

// Dead reckoning in windows: the filter runs with `anchor` sources; at every start T (every
// step_s from the arming) a copy continues for window_s with `sources` only. Returns each
// window's state at its end T + window_s (t_s = T + window_s). Until the arming the filter also
// fuses the compass: without it the yaw starts at 0 (north) whatever the vehicle's heading and
// the windows would dead-reckon along a rotated track; a compass spoofed after the arming does
// not reach the windows through it.
std::vector<StateReplaySample> windowed_replay(const replay::ReplayInput& in, const rvp::core::EstimatorSources& anchor,
                                               const rvp::core::EstimatorSources& sources, double window_s,
                                               double step_s, double t_end_s);

}  // namespace rvp::forensics
