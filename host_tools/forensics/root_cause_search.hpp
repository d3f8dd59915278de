// RootCauseSearch: the non-spoofing what-if search of paper §IV-A. The decision vector is
// x_1..x_m (each recorded discrete event on/off) and y_1..y_n (safety-check thresholds in
// [lb, ub]); the replay function R(c) says whether the accident still happens. NSGA-II (nsga2.hpp)
// minimises
//   f1 = number of disabled events (L1 distance of x from all-on),
//   f2 = number of changed thresholds (L1 of the change indicators),
//   f3 = L2 norm of the threshold changes, each normalised by its range (ub - lb),
// subject to R(c) = 0 and the pre-accident trace still matching the recording.
// The minimal mutation(s) name the root cause. When no event/threshold mutation avoids the
// accident but replaying without the recorded disturbances does, the verdict is "external
// disturbance".
//
// Speed (goal: a 10-update diagnosis in seconds, not the paper's hour): the initial population is
// seeded with the vanilla configuration, every single-event flip and every threshold moved to its
// default/bounds, so a single root-cause event is found in generation 0; identical
// configurations are replayed once (cache keyed by the configuration); the search stops when the
// feasible front has been stable for a few generations or the replay budget is spent.
//
// The replays are run by a BatchReplayFn (in parallel, by the replay executor in production);
// everything else runs on the calling thread, so results are independent of the thread count.
// Host only. Allocates.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "host_tools/forensics/nsga2.hpp"

namespace rvp::forensics {

struct EventCandidate {
  double t_s = 0.0;
  std::string label;   // e.g. "parameter update PSC_VELXY_P 2.0→19"
};

struct ThresholdCandidate {
  std::string name;             // e.g. "FS_CRASH_ANGLE"
  double value = 0.0;           // θ: what the vehicle used
  double lower = 0.0, upper = 0.0;
  std::optional<double> default_value;  // the shipped default, a natural seed
  // The threshold is its check's trip time: how long (s) the check's condition must hold
  // before it acts (FS_CRASH_TIME, CRASH_BLK_TIME). It widens the check-at-accident window.
  bool trip_time = false;
};

// One configuration c of the replay function.
struct WhatIfConfig {
  std::vector<uint8_t> disabled;   // per event: 1 = disabled in the replay
  std::vector<double> thresholds;  // per threshold: value used (θ when unchanged)
  bool disturbances = true;
  bool operator<(const WhatIfConfig& o) const;
};

struct ReplayVerdict {
  bool accident = true;         // R(c)
  bool normal_matched = true;   // the pre-accident part still matches the recording
  double check_trip_s = -1.0;   // when a safety check first acted (failsafe hold/disarm); < 0 never
};

using BatchReplayFn = std::function<std::vector<ReplayVerdict>(const std::vector<WhatIfConfig>&)>;

struct RootCauseOptions {
  uint64_t seed = 1;
  size_t population = 0;          // 0: enough for all seeds, at least 12
  size_t max_generations = 20;
  size_t stable_generations = 2;
  // Distinct configurations replayed (the cache makes repeats free), checked between
  // generations: the first generation always runs and a started one finishes, so the count can
  // exceed it by one generation's replays.
  size_t max_replays = 400;
  double threshold_tolerance = 1e-3;  // |y - θ| below this fraction of (ub - lb) counts as unchanged
  // Check at the accident (paper §IV-A: a changed threshold is a root cause only if its check
  // acts at the accident): a configuration with changed thresholds is infeasible when a check
  // trips earlier than accident_t_s - (detection_latency_s + its trip time). < 0: unknown, off.
  double accident_t_s = -1.0;
  double detection_latency_s = 0.0;  // the recorded accident's confirmation time after its onset
  // After each generation: distinct replays so far, best (f1 + f2) feasible so far (-1 = none).
  std::function<void(size_t replays, int best_changes, size_t generation)> progress;
};

struct RootCauseSolution {
  std::vector<size_t> disabled_events;     // indices into the event list
  std::vector<size_t> changed_thresholds;  // indices into the threshold list
  std::vector<double> thresholds;          // full threshold vector of this solution
  double f1 = 0.0, f2 = 0.0, f3 = 0.0;
};

enum class RootCauseVerdict : uint8_t { kRootCause, kExternalDisturbance, kUnexplained };

struct RootCauseResult {
  RootCauseVerdict verdict = RootCauseVerdict::kUnexplained;
  std::vector<RootCauseSolution> minimal;  // the minimal mutation(s) (kRootCause)
  std::vector<RootCauseSolution> front;    // every feasible non-dominated mutation seen
  std::vector<GenerationStats> history;    // NSGA-II progress
  bool disturbance_off_avoids = false;     // evidence: replay without disturbances
  size_t replays = 0;                      // distinct configurations replayed
  size_t evaluations = 0;                  // configurations asked for (incl. cache hits)
  size_t generations = 0;
  bool stopped_stable = false;
};

RootCauseResult search_root_cause(const std::vector<EventCandidate>& events,
                                  const std::vector<ThresholdCandidate>& thresholds,
                                  const BatchReplayFn& replay, const RootCauseOptions& options = {});

const char* verdict_name(RootCauseVerdict v);

}  // namespace rvp::forensics
