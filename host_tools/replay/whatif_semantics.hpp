// What-if semantics: how a replay that departs from the recording (a what-if: some event,
// threshold or disturbance changed, synchronised by the vanilla replay's corrections,
// SyncSource::kCorrection) treats what the log recorded ABOUT its own accident. Near and after
// the accident the log describes the accident's dynamics, not the world the what-if flies in:
//   - corrections: an oscillation's what-ifs re-apply only the vanilla corrections of the records
//     before its onset (whatif_corrections);
//   - disturbance past the log's end: a what-if of a log that ends with its recorded accident
//     holds no disturbance there (holds_disturbance_past_end; the replayer applies it).
// (The third rule lives in the replayer's correction step, where the arming state is: a what-if
// still armed takes no correction from a record of a disarmed recording.)
// The diagnosis (forensics/diagnosis.cpp), `rvplayer replay --sync-source correction` and the
// executor all get these through replay(), so a what-if tried by hand replays as the search's.
// Host only. Allocates the filtered correction list.
#pragma once
#include <cstdint>
#include <vector>

#include "host_tools/replay/replay_input.hpp"
#include "host_tools/replay/replay_outcome.hpp"

namespace rvp::replay {

// How long after its onset the recorded accident was confirmed (AccidentDetector): a collision
// after its contact time, an oscillation after its window; a crash or a deviation at once.
double accident_confirmation_s(const AccidentSpec& accident);

// When the recorded accident began: the recorded time less its confirmation delay. No recorded
// accident: the log's end.
uint64_t accident_onset_us(const ReplayInput& input);

// The vanilla corrections a what-if re-applies (see the header comment).
std::vector<SyncCorrection> whatif_corrections(const ReplayInput& input, const std::vector<SyncCorrection>& vanilla);

// False when the log ends with its recorded accident: its last d^ is then the accident's own
// model mismatch, which a what-if must not keep flying in past the log's end.
bool holds_disturbance_past_end(const ReplayInput& input);

}  // namespace rvp::replay
