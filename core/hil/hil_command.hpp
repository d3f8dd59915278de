// HilCommand — one GCS-style command the autopilot received during `rvplayer fly` (parameter
// set, mode, arm/disarm, mission upload), with the tick before whose autopilot update it was
// applied. HIL playback re-issues them to the same core/control autopilot at the same point, so
// the autopilot emits the same events and the logger logs the same bytes. A command that was
// rejected on the host is recorded too (it is re-rejected identically).
// Mission uploads are one kMissionItem per item (seq 0..n-1) followed by one kMissionLoad(n).
// Plain data. Allocates no. Callable from any context.
#pragma once
#include <cstdint>

#include "core/control/mission.hpp"

namespace rvp::core::hil {

enum class HilCommandKind : uint8_t {
  kParamSet = 1,
  kSetMode = 2,
  kArm = 3,
  kMissionItem = 4,
  kMissionLoad = 5,
};

inline constexpr uint32_t kHilNameChars = 16;

struct HilCommand {
  uint64_t tick = 0;  // index of the sensors.bin frame whose update comes right after
  uint64_t t_us = 0;  // time passed to the autopilot call
  HilCommandKind kind = HilCommandKind::kParamSet;
  bool arm = false;                    // kArm: true = arm, false = disarm
  uint16_t index = 0;                  // kMissionItem: seq; kMissionLoad: item count
  char name[kHilNameChars + 1] = {};   // kParamSet: parameter; kSetMode: mode name ("AUTO", ...)
  float value = 0.0f;                  // kParamSet
  MissionItem item{};                  // kMissionItem
};

}  // namespace rvp::core::hil
