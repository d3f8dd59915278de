// ReplayOutcome: what one replay produced - the replayed trace, the accident it reached (if any)
// and whether it matches the recording. Host only; value type.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "host_tools/fieldsim/accident_detector.hpp"
#include "host_tools/replay/trace_error.hpp"

namespace rvp::replay {

struct ReplaySample {
  uint64_t t_us = 0;
  rvp::core::VehicleState state{};   // the virtual vehicle at t_us (after any synchronisation)
  rvp::core::ActuatorCommand cmd{};  // the autopilot's command at t_us
  bool armed = false;
  bool synced = false;               // state synchronised from a record at this tick
};

// What one state synchronisation of a replay changed: record minus the vehicle just before it
// (Euler angles wrapped to (-pi, pi]).
// A what-if replay re-applies the vanilla replay's corrections (SyncSource::kCorrection).
struct SyncCorrection {
  uint64_t record_index = 0;  // into ReplayInput::states
  float pos_ned_m[3] = {0.0f, 0.0f, 0.0f};
  float vel_ned_mps[3] = {0.0f, 0.0f, 0.0f};
  float euler_rad[3] = {0.0f, 0.0f, 0.0f};
  float rates_body_radps[3] = {0.0f, 0.0f, 0.0f};
};

struct AppliedEvent {
  uint64_t t_us = 0;
  int index = -1;        // into ReplayInput::events; -1 for an injected event
  std::string what;      // describe() of the event
  std::string result;    // "ok", "disabled", "rejected: ...", "overridden by policy"
};

struct ReplayOutcome {
  std::string policy;        // to_string(policy)
  uint64_t policy_hash = 0;
  std::vector<ReplaySample> trace;  // every trace_every-th tick (ReplayOptions)
  std::vector<AppliedEvent> events;
  rvp::fieldsim::Accident accident;  // the accident of the replay (happened = false if none)
  // Accident reproduced: the replay's accident happened iff the recorded one did, with the
  // same kind (crash:* counts as one kind when the recorded kind is unknown). Unset when the
  // recorded accident is unknown.
  std::optional<bool> reproduced;
  // Replay vs. recorded states before the recorded accident (or the end) and before the
  // policy's first disabled or injected event (after it the what-if is meant to differ): the
  // replayed state just before each state record's synchronisation against the record.
  TraceError pre_accident;
  bool normal_matched = false;  // pre_accident within ReplayOptions' tolerances
  std::vector<SyncCorrection> corrections;  // every synchronisation, in record order
  // When the autopilot's own safety checks first acted in this replay: the first failsafe
  // event it raised (a mode change or disarm with reason crash check, thrust loss or GPS
  // glitch; not a commanded one, nor landing/mission completion). < 0: no check tripped.
  double check_trip_s = -1.0;
  uint64_t ticks = 0;
  double replayed_s = 0.0;
  uint64_t digest = 0;  // FNV-1a 64 over every tick's state and command bits
};

}  // namespace rvp::replay
