// MAYDAY-style controller back-trace (paper Table VIII "MAYDAY", after ref. [25]), the second
// baseline RVPlayer is compared with. MAYDAY instruments the control software to log every
// controller's reference and state (fieldsim/controller_trace.hpp: the vehicle-side tap), knows
// the dependency graph between controllers, and after an accident back-traces from the
// deviation through the graph to the controller whose tracking error turned abnormal first (the
// initial state corruption); the inspector is pointed at that controller's code region (its
// parameters). It replays nothing, so it cannot tell a tampered update from a gust or a code
// bug, and it has nothing to say about sensors or safety checks.
//
// "Abnormal": tracking error above kMaydayThresholdFactor x its 99th percentile over the normal
// part of the flight (the first half between the first active tick and the accident; at least the
// controller's floor), in the last kMaydayRecentS before the accident. Onset: the earliest
// abnormal tick of the episode that ends at the accident, the episode bridging quiet gaps up to
// kMaydayBridgeS (an oscillating error crosses zero). Host only. O(ticks x controllers).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "host_tools/fieldsim/controller_trace.hpp"

namespace rvp::forensics {

inline constexpr double kMaydayThresholdFactor = 3.0;
inline constexpr double kMaydayRecentS = 1.0;
inline constexpr double kMaydayBridgeS = 0.5;

struct MaydayControllerState {
  rvp::fieldsim::Controller controller = rvp::fieldsim::Controller::kPosition;
  double threshold = 0.0;
  bool abnormal = false;
  double onset_s = 0.0;  // valid when abnormal
};

struct MaydayResult {
  // The controller MAYDAY blames (none: no controller was abnormal at the accident).
  std::optional<rvp::fieldsim::Controller> root;
  double onset_s = 0.0;  // the root's onset, MAYDAY's attack start time
  std::vector<MaydayControllerState> traced;  // every controller of the vehicle, upstream first
};

// The back-trace over one flight's controller trace, up to the accident at accident_t_s.
MaydayResult mayday_baseline(const std::vector<rvp::fieldsim::ControllerSample>& trace, bool rover,
                             double accident_t_s);

// Whether ArduPilot parameter `name` belongs to the code region of controller `c`.
bool mayday_region_owns(rvp::fieldsim::Controller c, const std::string& name);

}  // namespace rvp::forensics
