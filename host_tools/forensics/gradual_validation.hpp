// Gradual validation (paper §IV-B): starting from the genuine accident state, verify one
// verifiable sensor at a time in SCG order, each against references already verified, until
// every sensor is decided. A sensor that fails its check is spoofed and is never used as a
// reference. Sensors left unverifiable (no clean data path meets theirs) are reported spoofed
// conservatively. The check itself (replays with per-sensor sources, comparing the replay
// using only the verifiable sensor with the replay using only the verified ones) is supplied
// by the caller, so this logic is tested on synthetic outcomes. Host only. Allocates.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "host_tools/forensics/state_computation_graph.hpp"

namespace rvp::forensics {

struct SensorCheck {
  bool consistent = true;     // the sensor agrees with its references
  // false: none of the references could be compared (e.g. no reading near the accident); the
  // sensor stays undecided and is retried when more sensors are verified.
  bool usable = true;
  double error = 0.0;         // the compared quantity (e.g. max position error, m)
  double tolerance = 0.0;
  size_t replays = 0;         // replays the check needed
  std::string evidence;       // one line for the report
  // The replay error curve used (for the start time of a spoofed sensor); may be empty.
  std::vector<double> t_s, error_curve;
};

using SensorCheckFn = std::function<SensorCheck(ScgSensor s, const std::vector<ScgReference>& refs)>;

struct ValidationStep {
  ScgSensor sensor = ScgSensor::kGps;
  std::vector<ScgReference> references;
  SensorCheck check;
};

struct ValidationResult {
  std::vector<ValidationStep> steps;     // in the order performed
  std::vector<ScgSensor> verified;
  std::vector<ScgSensor> spoofed;        // failed their check
  std::vector<ScgSensor> unverifiable;   // reported spoofed conservatively
  std::string path;                      // e.g. "GBRI" (sensors checked, in order)
  size_t replays = 0;
  bool any_spoofing() const { return !spoofed.empty() || !unverifiable.empty(); }
};

ValidationResult validate_sensors(const StateComputationGraph& g, const SensorCheckFn& check);

}  // namespace rvp::forensics
