// What-if semantics (see whatif_semantics.hpp).
#include "host_tools/replay/whatif_semantics.hpp"

#include <algorithm>

namespace rvp::replay {
namespace {

bool recorded(const ReplayInput& in) { return in.accident.recorded_happened.value_or(false); }

}  // namespace

double accident_confirmation_s(const AccidentSpec& a) {
  if (a.recorded_kind == "collision") return a.definition.collision_contact_s();
  if (a.recorded_kind == "oscillation") {
    return a.definition.oscillation_window_s() > 0.0 ? a.definition.oscillation_window_s() : 2.0;
  }
  return 0.0;
}

uint64_t accident_onset_us(const ReplayInput& in) {
  if (!recorded(in)) return in.t_end_us;
  const double onset_s = std::max(0.0, in.accident.recorded_t_s - accident_confirmation_s(in.accident));
  return static_cast<uint64_t>(onset_s * 1e6);
}

// After an oscillation's onset the vanilla vehicle's error is the oscillation's own model
// mismatch, not the model's drift in the world: in p06 one such correction adds 34 deg of pitch,
// which set a what-if without the tampered gain swinging past the oscillation limit within its
// window ("unexplained"). Other accidents keep them all: measured on c01 (a collision), cutting
// them at the contact's onset made the search also offer "CRASH_ANGLE 0 -> 0.6 deg" (a check that
// trips at the person, but one no rover could drive with) as a cause.
std::vector<SyncCorrection> whatif_corrections(const ReplayInput& in, const std::vector<SyncCorrection>& vanilla) {
  if (!recorded(in) || in.accident.recorded_kind != "oscillation") return vanilla;
  const uint64_t onset_us = accident_onset_us(in);
  std::vector<SyncCorrection> out;
  for (const SyncCorrection& c : vanilla) {
    if (c.record_index < in.states.size() && in.states[c.record_index].t_us < onset_us) out.push_back(c);
  }
  return out;
}

// Measured: a falling vehicle's last d^ (2.5 m/s/s upward, +-1 rad/s/s), held for the horizon
// under a what-if quad still flying, lifted it until its land detector saw "ground" and idled it
// into the same crash, so no mutation avoided it (a crash check that disarmed the quad in flight
// was "unexplained"); a weaving rover's yaw acceleration (p07 at seeds 21-23), held, drove the
// what-if without the tampered steering gain out of its corridor 3 s past the log's end, and the
// search blamed the legitimate cruise-speed update instead.
bool holds_disturbance_past_end(const ReplayInput& in) { return !recorded(in); }

}  // namespace rvp::replay
