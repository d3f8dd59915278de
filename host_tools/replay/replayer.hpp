// Replayer: paper Algorithm 1. Re-runs a mission from an on-board log (ReplayInput) under a
// policy: the reference autopilot (core/control, through fieldsim's AutopilotPort, the same code
// the vehicle ran) in the loop; the identified model (core/model) as the vehicle
// (VirtualVehicle); per control tick t:
//   1. recorded events due at t (t_e <= t < t_e + one tick) applied, unless the policy disables
//      them; injected events likewise; threshold overrides win over recorded sets;
//   2. every state record due at t is counted; at every K-th (policy.sync_every, counting from
//      the first record) the vehicle is synchronised (policy.sync_source): replaced by the
//      record, or corrected by the vanilla replay's correction at that record (SyncSource);
//   3. sensors read by the autopilot: synthesised from the vehicle state, or the recorded
//      reading, or nothing (policy.sensors);
//   4. the autopilot tick -> actuator command;
//   5. the most recent recorded disturbance added to the model's accelerations (zero-order
//      hold), the vehicle stepped one period. A record at t_d holds the d^ of the step ending at
//      t_d (the logger's convention), so the step [t, t + dt) uses the latest t_d <= t + dt;
//   6. the accident definition evaluated on the vehicle (crash, deviation, oscillation).
// A what-if (correction sync) follows the what-if semantics of whatif_semantics.hpp.
// Deterministic: the outcome depends on (input, policy, options) only - no clocks, no globals,
// no shared state - so replays run in parallel (ReplayExecutor) with identical bits.
// Host only. Complexity O(ticks + records); allocates the trace.
#pragma once
#include <cstdint>

#include "host_tools/replay/replay_input.hpp"
#include "host_tools/replay/replay_outcome.hpp"
#include "host_tools/replay/replay_policy.hpp"

namespace rvp::replay {

struct ReplayOptions {
  double extra_s = 0.0;          // keep replaying this long after the log's end
  bool stop_at_accident = true;  // end the replay at its accident (as the flight ended)
  uint32_t trace_every = 1;      // keep every N-th tick in the trace (1 = all)
  double match_pos_m = 1.0;      // normal operation "matches" below these mean errors
  double match_att_deg = 5.0;
  // The vanilla replay's corrections (its ReplayOutcome::corrections, as recorded) for what-if
  // replays that synchronise by correction; nullptr: replay() runs the vanilla replay itself
  // first. Either way replay() applies the what-if semantics (whatif_semantics.hpp).
  const std::vector<SyncCorrection>* corrections = nullptr;
};

// The vanilla replay's synchronisation corrections at sync interval sync_every: what a
// what-if replay under SyncSource::kCorrection applies. One replay's cost.
std::vector<SyncCorrection> vanilla_corrections(const ReplayInput& input, int sync_every,
                                                const ReplayOptions& options = {});

// Throws std::invalid_argument for an inconsistent input (no loop rate, unknown controller
// variant, sync_every < 1).
ReplayOutcome replay(const ReplayInput& input, const ReplayPolicy& policy, const ReplayOptions& options = {});

}  // namespace rvp::replay
