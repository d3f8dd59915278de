// Diagnosis: the paper's overall procedure (§IV "Diagnosis Procedure") over the real replayer.
//   1. Vanilla replay of the log (closed loop, the identified model).
//   2. Gradual validation of the sensors along the SCG (gradual_validation.hpp), always, whatever
//      the vanilla replay did: a spoof the log records consistently (a rover's compass or gyro:
//      its recorded position stays genuine) lets the vanilla replay reproduce the accident, so
//      reproduction alone does not make a log clean. Checks start from the genuine accident state
//      (AccidentSpec::genuine_pos_ned_m, measured on site). A check compares only the fusion
//      state the sensor shares with each reference it is given: against the accident state, the
//      sensor's recorded readings within 0.5 s of the accident (GPS position, baro altitude,
//      rangefinder height); against a verified sensor, state-computation replays
//      (state_replay.hpp: the vehicle's navigation filter over the recorded readings, open loop)
//      with only the checked sensor vs only the reference on that state - IMU: 2 s
//      dead-reckoning windows (every 0.25 s) from the reference-fused state vs the reference
//      readings (pos_xy / pos_z), and on a rover its gyro-integrated yaw vs the GPS course over
//      ground; compass: compass-fused vs gyro-only yaw, and on a rover its heading vs the GPS
//      course; baro / GPS height: one height source vs the other; rangefinder: recorded height
//      vs the reference's height. The gyro's yaw starts from the compass heading at rest (the
//      arming). (A closed-loop replay fed a spoofed sensor reproduces the spoof's physical
//      effect, so it cannot tell a genuine from a spoofed sensor.)
//   3. The vanilla replay reproduced the recorded accident and every sensor passed its check ->
//      the log is clean: the non-spoofing what-if search (root_cause_search.hpp) over the
//      recorded commanded events and the vehicle's safety-check thresholds, with disturbances
//      as the last resort ("external disturbance").
//   4. Otherwise (not reproduced, or a sensor failed) -> spoofing verdict: the sensors that
//      failed their check, plus the unverifiable ones conservatively. A spoofed sensor's start
//      time: second-derivative analysis (start_time.hpp, at four smoothings: 0.6, 1, 1.5, 2 s)
//      of signed, per-axis replay errors between it and a sensor not shown spoofed on a shared
//      state (GPS vs the IMU's own track on pos_xy as in Eq. 7-15; IMU vs GPS one order down,
//      on acceleration, and on a rover gyro yaw vs GPS course; baro / rangefinder vs another
//      height; compass vs gyro yaw and field, on a rover also vs GPS course); each curve at each
//      smoothing is significant against its own noise, and the earliest onset wins (the spoofing
//      began no later). Every sensor verified but the accident not reproduced -> "external
//      disturbance, no spoofing". No accident record at all (no accident.json) and no sensor
//      failed: no verdict (kNoAccidentRecord) - nothing to verify from, nothing to reproduce.
//      A clean-log verdict names the sensors it could not check.
// Replays run through replay::replay_all (parallel, thread-count independent). Host only.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "host_tools/forensics/gradual_validation.hpp"
#include "host_tools/forensics/root_cause_search.hpp"
#include "host_tools/forensics/start_time.hpp"
#include "host_tools/replay/replay_input.hpp"
#include "host_tools/replay/replay_outcome.hpp"
#include "host_tools/replay/replayer.hpp"
#include "scenario.pb.h"

namespace rvp::forensics {

// The log ends at the recorded accident (the vehicle stopped logging there), so a replay that
// reaches the same accident state a few ticks later would run out of log first and be judged
// "not reproduced". Every diagnosis replay therefore runs 2 s past the log's end (the held
// disturbance, no further syncs): the tolerance on the accident's timing, which must cover an
// oscillation criterion's window (1 s in the suite) after the last record. (What-if replays of
// the search run further still: kWhatIfHorizon_s.)
inline replay::ReplayOptions diagnosis_replay_options() {
  replay::ReplayOptions o;
  o.extra_s = 2.0;
  return o;
}

// A what-if replay of the search runs this long past the log's end: an accident avoided must not
// merely be postponed beyond the log (a slower cruise speed reaches the same wide turn seconds
// later).
inline constexpr double kWhatIfHorizon_s = 10.0;

struct DiagnosisOptions {
  unsigned threads = 2;
  uint64_t seed = 1;
  size_t max_replays = 300;
  replay::ReplayOptions replay = diagnosis_replay_options();  // trace decimation, tolerances
  // Progress: replays done, best (f1 + f2) so far (-1 none), phase text.
  std::function<void(size_t replays, int best, const std::string& phase)> progress;
};

// kNoAccident: the log records that its accident definition was never met (accident.json says
// so) and no sensor was shown spoofed; the what-if search has no accident to avoid.
// kNoAccidentRecord: nothing says whether an accident happened (no accident.json, e.g. an
// imported flight): no sensor can be checked against the genuine accident state and no replay
// judged as reproducing it, so there is no verdict — only what the vanilla replay met.
enum class DiagnosisKind : uint8_t {
  kRootCause, kExternalDisturbance, kSpoofing, kUnexplained, kNoAccident, kNoAccidentRecord
};

struct SpoofedSensor {
  ScgSensor sensor = ScgSensor::kGps;
  bool conservative = false;        // unverifiable, not shown spoofed by a check
  std::optional<double> start_s;
  // The start-time analysis shown as evidence: the earliest onset over every curve and smoothing
  // scale (or, with none, the first curve at the first scale), what that curve is and its scale.
  StartTimeAnalysis analysis;
  std::string curve;       // e.g. "GPS north - IMU track north"
  std::string curve_unit;  // of the curve, e.g. "m"
  double smooth_s = 0.0;
};

struct Diagnosis {
  DiagnosisKind kind = DiagnosisKind::kUnexplained;
  std::string verdict;              // the one line `rvplayer diagnose` prints
  bool vanilla_reproduced = false;
  replay::ReplayOutcome vanilla;    // evidence: the vanilla replay (trace kept)
  std::optional<replay::ReplayOutcome> best_whatif;  // the minimal mutation's replay (trace kept)
  std::vector<EventCandidate> events;    // what-if candidates (flight-plan events excluded)
  std::vector<size_t> event_index;       // events[k] is input.events[event_index[k]]
  std::vector<ThresholdCandidate> thresholds;
  RootCauseResult search;           // kRootCause / kExternalDisturbance
  ValidationResult validation;      // spoofing analysis
  std::vector<SpoofedSensor> spoofed;
  size_t replays = 0;
  double wall_s = 0.0;
};

Diagnosis diagnose(const replay::ReplayInput& input, const DiagnosisOptions& options = {});

// The safety-check thresholds the search may change for this vehicle, with the value in force
// at the accident (default, or the last recorded set) and the parameter table's range/default.
std::vector<ThresholdCandidate> safety_thresholds(const replay::ReplayInput& input);

const char* kind_name(DiagnosisKind k);

// The SCG node that carries a scenario's spoofed sensor (gyro and accel -> IMU); for scoring
// verdicts against a scenario's ground truth.
ScgSensor scg_sensor_of(rvp::proto::Sensor s);

}  // namespace rvp::forensics
