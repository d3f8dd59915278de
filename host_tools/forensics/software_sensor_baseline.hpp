// Software-sensor baseline (paper Table VIII "SS", after Choi et al. [17]): each physical sensor
// has a software counterpart - the reading the identified model predicts - and a sensor whose
// readings depart substantially from it is reported spoofed, from the moment they first do.
// Here the prediction is the vanilla replay's virtual vehicle (the identified model driven by
// the reference autopilot, synchronised to the log's state records): the baseline gets the same
// model and log RVPlayer gets, but no what-if reasoning and no state computation graph.
//
// Software sensors: GPS horizontal position, barometer altitude and gyro rates (the recorded gyro
// is the mean since the previous record, compared with the virtual rates' mean over the same
// ticks). The compass, accelerometer and rangefinder have none here (their predicted readings
// need the earth field, gravity-separated acceleration and terrain: not modelled), so the
// baseline cannot name them.
// "Substantial": a residual above kThresholdFactor times its 99th percentile over the normal
// part of the flight (the first half between the arming and the accident) for kPersistSamples
// consecutive readings; the start time is the first of them. Host only. O(readings).
#pragma once
#include <optional>
#include <vector>

#include "host_tools/forensics/state_computation_graph.hpp"
#include "host_tools/replay/replay_input.hpp"
#include "host_tools/replay/replay_outcome.hpp"

namespace rvp::forensics {

struct SoftwareSensorFinding {
  ScgSensor sensor = ScgSensor::kGps;
  double start_s = 0.0;      // first reading of the persistent departure
  double threshold = 0.0;    // residual threshold (m or rad/s)
  double peak = 0.0;         // largest residual before the accident
};

struct SoftwareSensorResult {
  std::vector<SoftwareSensorFinding> flagged;  // in start-time order
};

inline constexpr double kSoftwareSensorThresholdFactor = 3.0;
inline constexpr int kSoftwareSensorPersistSamples = 3;

// `vanilla` must carry its trace at every tick (ReplayOptions::trace_every = 1).
SoftwareSensorResult software_sensor_baseline(const replay::ReplayInput& input, const replay::ReplayOutcome& vanilla);

}  // namespace rvp::forensics
