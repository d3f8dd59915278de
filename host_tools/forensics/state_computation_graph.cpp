#include "host_tools/forensics/state_computation_graph.hpp"

#include <algorithm>

namespace rvp::forensics {

StateComputationGraph quad_scg() {
  using S = ScgSensor;
  StateComputationGraph g;
  g.vehicle = "quad";
  g.sensors = {S::kGps, S::kBaro, S::kRangefinder, S::kImu, S::kCompass};
  g.fusions = {{"pos_xy", {S::kGps, S::kImu}},
               {"pos_z", {S::kGps, S::kBaro, S::kRangefinder, S::kImu}},
               {"yaw", {S::kImu, S::kCompass}}};
  g.accident_states = {"pos_xy", "pos_z"};
  return g;
}

StateComputationGraph rover_scg() {
  using S = ScgSensor;
  StateComputationGraph g;
  g.vehicle = "rover";
  g.sensors = {S::kGps, S::kImu, S::kCompass};
  // A rover moves along its heading: the GPS course over ground is a third yaw source (what
  // separates a spoofed yaw gyro from a spoofed compass, which otherwise only meet each other).
  g.fusions = {{"pos_xy", {S::kGps, S::kImu}}, {"yaw", {S::kImu, S::kCompass, S::kGps}}};
  g.accident_states = {"pos_xy"};
  return g;
}

const char* sensor_name(ScgSensor s) {
  switch (s) {
    case ScgSensor::kGps: return "GPS";
    case ScgSensor::kBaro: return "Baro";
    case ScgSensor::kRangefinder: return "Rangefinder";
    case ScgSensor::kImu: return "IMU";
    case ScgSensor::kCompass: return "Compass";
  }
  return "?";
}

char sensor_letter(ScgSensor s) {
  switch (s) {
    case ScgSensor::kGps: return 'G';
    case ScgSensor::kBaro: return 'B';
    case ScgSensor::kRangefinder: return 'R';
    case ScgSensor::kImu: return 'I';
    case ScgSensor::kCompass: return 'C';
  }
  return '?';
}

std::vector<ScgReference> references_for(const StateComputationGraph& g, ScgSensor s,
                                         const std::vector<ScgSensor>& verified) {
  std::vector<ScgReference> refs;
  for (const ScgFusion& f : g.fusions) {
    if (std::find(f.inputs.begin(), f.inputs.end(), s) == f.inputs.end()) continue;
    if (std::find(g.accident_states.begin(), g.accident_states.end(), f.state) != g.accident_states.end()) {
      refs.push_back({true, s, f.state});
    }
    for (ScgSensor in : f.inputs) {
      if (in == s) continue;
      if (std::find(verified.begin(), verified.end(), in) != verified.end()) refs.push_back({false, in, f.state});
    }
  }
  return refs;
}

}  // namespace rvp::forensics
