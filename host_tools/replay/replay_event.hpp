// ReplayEvent: one discrete event the replayer re-applies to the reference autopilot at its
// timestamp (paper Algorithm 1, lines 2-5): a parameter set, a commanded mode change, a commanded
// arm/disarm, or a mission upload (all items of one upload form one event, as a GCS uploads a
// mission in one transaction). Events the autopilot raised itself (crash-check disarm, land
// complete, mission item started) are NOT replay events: the replayed autopilot raises its own.
// Host only; value type.
#pragma once
#include <cstdint>
#include <string>

#include "core/control/mission.hpp"

namespace rvp::replay {

enum class ReplayEventKind : uint8_t { kParamSet, kModeChange, kArm, kMissionUpload };

struct ReplayEvent {
  uint64_t t_us = 0;
  ReplayEventKind kind = ReplayEventKind::kParamSet;
  std::string name;    // kParamSet: ArduPilot name; kModeChange: mode name ("AUTO", "LOITER"...)
  float value = 0.0f;  // kParamSet: new value; kArm: 1 arm, 0 disarm
  rvp::core::Mission mission;  // kMissionUpload

  static ReplayEvent param_set(uint64_t t_us, std::string name, float value);
  static ReplayEvent mode_change(uint64_t t_us, std::string mode);
  static ReplayEvent arm(uint64_t t_us, bool armed);
  static ReplayEvent mission_upload(uint64_t t_us, const rvp::core::Mission& mission);
};

// One line, e.g. "t=9.000000s param_set PSC_VELXY_P=19"; stable (used in policy printing).
std::string describe(const ReplayEvent& e);
const char* kind_name(ReplayEventKind k);

// Copter/rover mode number (ArduPilot numbering, as logged) to the mode name the autopilot port
// takes; "" when the vehicle has no such mode. quad: true for the copter numbering.
std::string mode_name_from_number(bool quad, uint32_t mode);

}  // namespace rvp::replay
