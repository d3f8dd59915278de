// ControllerVariant: a what-if change of controller code during replay (paper §IV-A: "changing
// controller code"), without rebuilding core/control: the variant switches the reference
// behaviour off through its parameter and runs its own host-side version around the autopilot's
// tick. Variants (policy.controller_variant):
//   ""                         the reference code
//   "no_crash_check"           crash check removed (FS_CRASH_CHECK = 0)
//   "crash_check_angle_only"   alternative crash-check predicate: trips when the thrust-vector
//                              angle error exceeds FS_CRASH_ANGLE for FS_CRASH_TIME, whatever the
//                              acceleration (the reference also requires low acceleration), and
//                              disarms as the reference does
// Host only.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "host_tools/fieldsim/autopilot_port.hpp"

namespace rvp::replay {

class ControllerVariant {
 public:
  virtual ~ControllerVariant() = default;
  // Once at t = 0, after the policy's thresholds are set.
  virtual void start(rvp::fieldsim::AutopilotPort& ap, float crash_angle_deg, float crash_time_s) = 0;
  // After every autopilot tick.
  virtual void after_tick(rvp::fieldsim::AutopilotPort& ap, float dt_s, uint64_t t_us) = 0;
};

// nullptr for "" (reference). Throws std::invalid_argument for an unknown name.
std::unique_ptr<ControllerVariant> make_controller_variant(const std::string& name);
const std::vector<std::string>& controller_variant_names();

}  // namespace rvp::replay
