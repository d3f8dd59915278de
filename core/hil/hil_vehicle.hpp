// HilVehicle — the vehicle side of hardware-in-the-loop playback: the reference copter autopilot
// (core/control) with the on-board AdaptiveLogger as its event sink, driven by recorded commands
// and sensor frames. The M4 image (timer ISR), the Linux firmware build (SCHED_FIFO thread) and
// tests run exactly this code, so the call sequence the logger sees is the one `rvplayer fly`
// produced: commands of tick k (events into the logger), then update(frame k), then
// logger.tick(t_us, frame, estimate, command).
// Copter only (the quad is the 400 Hz loop the firmware images are sized for); a rover stream is
// rejected by the composition root.
// Calling context: the control context only (it is the ring's producer through the logger).
// RAM: the Mission being assembled (~0.8 KB) + two references. Complexity: step() O(1);
// apply() O(1), O(name lookup) for parameters, O(items) for kMissionLoad. Allocates no.
#pragma once
#include <cstdint>

#include "core/control/copter_autopilot.hpp"
#include "core/hil/hil_command.hpp"
#include "core/logger/adaptive_logger.hpp"

namespace rvp::core::hil {

class HilVehicle {
 public:
  HilVehicle(CopterAutopilot& autopilot, AdaptiveLogger& logger) noexcept;

  // Re-issues one recorded command. Autopilot refusals are not errors (they were refused on the
  // host too and are refused again identically); kCorrupt for an impossible mission sequence or
  // an unknown mode name.
  [[nodiscard]] Status apply(const HilCommand& c) noexcept;

  // One control tick = autopilot_update() then logger_tick(); returns the actuator command
  // (for HIL comparison with sensors.bin). The halves exist separately for cost measurement.
  ActuatorCommand step(const SensorFrame& frame) noexcept {
    const ActuatorCommand u = autopilot_update(frame);
    logger_tick(frame, u);
    return u;
  }
  ActuatorCommand autopilot_update(const SensorFrame& frame) noexcept { return ap_.update(frame); }
  void logger_tick(const SensorFrame& frame, const ActuatorCommand& u) noexcept {
    logger_.tick(frame.t_us, frame, ap_.estimate(), u);
  }

  const CopterAutopilot& autopilot() const noexcept { return ap_; }

 private:
  CopterAutopilot& ap_;
  AdaptiveLogger& logger_;
  Mission pending_{};
};

// ArduCopter mode names as `rvplayer fly` scenarios spell them ("AUTO", "LOITER"/"HOLD", "LAND",
// "RTL", "GUIDED"). false for an unknown name.
bool copter_mode_from_name(const char* name, CopterMode* out) noexcept;

}  // namespace rvp::core::hil
