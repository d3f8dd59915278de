#include "host_tools/replay/replay_event.hpp"

#include <cstdio>

namespace rvp::replay {

ReplayEvent ReplayEvent::param_set(uint64_t t_us, std::string name, float value) {
  ReplayEvent e;
  e.t_us = t_us;
  e.kind = ReplayEventKind::kParamSet;
  e.name = std::move(name);
  e.value = value;
  return e;
}

ReplayEvent ReplayEvent::mode_change(uint64_t t_us, std::string mode) {
  ReplayEvent e;
  e.t_us = t_us;
  e.kind = ReplayEventKind::kModeChange;
  e.name = std::move(mode);
  return e;
}

ReplayEvent ReplayEvent::arm(uint64_t t_us, bool armed) {
  ReplayEvent e;
  e.t_us = t_us;
  e.kind = ReplayEventKind::kArm;
  e.value = armed ? 1.0f : 0.0f;
  return e;
}

ReplayEvent ReplayEvent::mission_upload(uint64_t t_us, const rvp::core::Mission& mission) {
  ReplayEvent e;
  e.t_us = t_us;
  e.kind = ReplayEventKind::kMissionUpload;
  e.mission = mission;
  return e;
}

const char* kind_name(ReplayEventKind k) {
  switch (k) {
    case ReplayEventKind::kParamSet: return "param_set";
    case ReplayEventKind::kModeChange: return "mode";
    case ReplayEventKind::kArm: return "arm";
    case ReplayEventKind::kMissionUpload: return "mission";
  }
  return "?";
}

std::string describe(const ReplayEvent& e) {
  char buf[96];
  const double t_s = static_cast<double>(e.t_us) * 1e-6;
  switch (e.kind) {
    case ReplayEventKind::kParamSet:
      std::snprintf(buf, sizeof buf, "t=%.6fs param_set %s=%.9g", t_s, e.name.c_str(), static_cast<double>(e.value));
      break;
    case ReplayEventKind::kModeChange:
      std::snprintf(buf, sizeof buf, "t=%.6fs mode %s", t_s, e.name.c_str());
      break;
    case ReplayEventKind::kArm:
      std::snprintf(buf, sizeof buf, "t=%.6fs arm %d", t_s, e.value > 0.5f ? 1 : 0);
      break;
    case ReplayEventKind::kMissionUpload:
      std::snprintf(buf, sizeof buf, "t=%.6fs mission %u items", t_s, static_cast<unsigned>(e.mission.size()));
      break;
  }
  return buf;
}

std::string mode_name_from_number(bool quad, uint32_t mode) {
  if (quad) {
    switch (mode) {
      case 3: return "AUTO";
      case 4: return "GUIDED";
      case 5: return "LOITER";
      case 6: return "RTL";
      case 9: return "LAND";
      default: return "";
    }
  }
  switch (mode) {
    case 4: return "HOLD";
    case 10: return "AUTO";
    case 11: return "RTL";
    case 15: return "GUIDED";
    default: return "";
  }
}

}  // namespace rvp::replay
