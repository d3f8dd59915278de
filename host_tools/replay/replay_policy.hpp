// ReplayPolicy: what a replay keeps, removes or changes (paper §III-C "policies", §IV what-if
// reasoning). One value type: printable (to_string is canonical and stable), hashable (hash of
// the canonical string), comparable. The vanilla policy (default-constructed) replays every
// recorded event and disturbance with synthesised sensors and state synchronisation every
// state record. Host only.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "host_tools/replay/replay_event.hpp"

namespace rvp::replay {

// Where the autopilot's reading of one sensor comes from during replay.
enum class SensorSource : uint8_t {
  kSynthesised = 0,  // computed from the replayed (model) state
  kRecorded = 1,     // the raw reading in the log (held between records; slow sensors fresh only
                     // at a record that says so)
  kOff = 2,          // the sensor delivers nothing (never fresh; GPS without fix; IMU at rest)
};

struct SensorSources {
  SensorSource imu = SensorSource::kSynthesised;
  SensorSource gps = SensorSource::kSynthesised;
  SensorSource baro = SensorSource::kSynthesised;
  SensorSource mag = SensorSource::kSynthesised;
  SensorSource rangefinder = SensorSource::kSynthesised;
  bool operator==(const SensorSources& o) const;
};

// What a state synchronisation writes into the replayed vehicle (paper Algorithm 1 lines 9-11).
//   kRecorded    the state record itself (the default). Right for the vanilla replay. For a
//                what-if whose history departs from the recording it drags the vehicle back
//                onto the original flight every record: with a WP_YAW_BEHAVIOR update disabled
//                it would get the recorded heading back twice a second.
//   kCorrection  the correction the vanilla replay needed at the same record (record minus the
//                vanilla vehicle just before the sync): it removes the model's accumulated
//                error - what synchronisation is for - without imposing the recorded
//                trajectory. While the what-if's history equals the recording it is the same
//                as kRecorded. Records after the vanilla replay ended (its accident) correct
//                nothing, nor do records of a disarmed recording in a what-if still armed;
//                replay() adds the what-if semantics of whatif_semantics.hpp (an
//                oscillation's post-onset corrections dropped, no disturbance held past the
//                end of a log that ends in its accident). The root-cause search's what-ifs
//                use it (forensics/diagnosis.cpp).
enum class SyncSource : uint8_t { kRecorded = 0, kCorrection = 1 };

struct ReplayPolicy {
  std::set<int> disabled_events;              // indices into ReplayInput::events
  std::vector<ReplayEvent> injected_events;   // applied at their t_us (after recorded ones at equal t)
  bool disturbances = true;                   // re-apply recorded disturbances (ZOH)
  std::map<std::string, float> thresholds;    // param name -> value, set at t = 0 and kept (recorded
                                              // sets of that name are ignored)
  SensorSources sensors;
  bool state_sync = true;
  int sync_every = 1;                         // K: synchronise at every K-th state record (>= 1)
  SyncSource sync_source = SyncSource::kRecorded;
  std::string controller_variant;             // "" = reference code; see controller_variant.hpp

  bool operator==(const ReplayPolicy& o) const;
  bool operator!=(const ReplayPolicy& o) const { return !(*this == o); }
};

// The policy synchronises by the vanilla replay's corrections (needs them: vanilla_corrections).
inline bool syncs_by_correction(const ReplayPolicy& p) {
  return p.state_sync && p.sync_source == SyncSource::kCorrection;
}

// Canonical one-line text, e.g. "vanilla" or
// "disable=[1,3] no-disturbance sensors{gps=recorded} threshold{FS_CRASH_ANGLE=45} sync=off".
std::string to_string(const ReplayPolicy& p);
// FNV-1a 64 of to_string(p): equal policies hash equal on every run and machine.
uint64_t hash(const ReplayPolicy& p);

const char* sensor_source_name(SensorSource s);
const char* sync_source_name(SyncSource s);
// "recorded" | "correction"; throws std::invalid_argument otherwise.
SyncSource parse_sync_source(const std::string& s);
// "synthesised" | "recorded" | "off"; throws std::invalid_argument otherwise.
SensorSource parse_sensor_source(const std::string& s);
// "gps=recorded,imu=off" into p.sensors; sensor names imu gps baro mag rangefinder.
// Throws std::invalid_argument naming the bad item.
void parse_sensor_sources(const std::string& spec, SensorSources* out);
// Why the autopilot would refuse one of p.thresholds: a name that is no parameter of this vehicle,
// or a value outside the parameter's range (what ParamTable::set checks); "" if it takes them all.
// A replay with a refused threshold runs as if it were not there, so callers reject the policy.
std::string refused_threshold(const ReplayPolicy& p, bool quad);

}  // namespace rvp::replay

template <>
struct std::hash<rvp::replay::ReplayPolicy> {
  size_t operator()(const rvp::replay::ReplayPolicy& p) const noexcept {
    return static_cast<size_t>(rvp::replay::hash(p));
  }
};
