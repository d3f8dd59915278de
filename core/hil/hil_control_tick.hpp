// hil_control_tick — one period of the control context in HIL playback, shared by the M4 image
// (SysTick ISR) and the Linux firmware build (SCHED_FIFO thread) so both run the same sequence:
// lockstep check (hil_lockstep.hpp) -> next prefetched frame and its recorded commands
// (hil_feed.hpp) -> autopilot update -> logger tick -> release the tick to the writer.
// `stamp()` is the caller's cycle probe (SysTick current value on the M4, a no-op returning 0 on
// Linux); the three stamps bracket the autopilot and the logger so the caller can compute costs
// with its own counter arithmetic (the SysTick counts down).
// Calling context: the control context only (ring producer, feed consumer).
// Complexity: one autopilot update + one logger tick + the tick's commands. Allocates no.
#pragma once
#include <cstdint>

#include "core/hil/hil_lockstep.hpp"
#include "core/hil/hil_vehicle.hpp"

namespace rvp::core::hil {

enum class HilPeriod : uint8_t {
  kTicked,        // one control tick ran
  kWriterBehind,  // the writer has not stepped for the previous tick yet: period skipped
  kStarved,       // no frame prefetched yet: period skipped
};

struct HilTickStamps {
  uint32_t before_autopilot;
  uint32_t before_logger;
  uint32_t after_logger;
};

// Runs one period. The first command failure is kept in *command_status (sticky).
template <class Feed, class Stamp>
HilPeriod hil_control_tick(Feed& feed, HilVehicle& vehicle, HilLockstep& lock, Status* command_status,
                           Stamp&& stamp, HilTickStamps* stamps) noexcept {
  if (!lock.may_tick()) return HilPeriod::kWriterBehind;
  SensorFrame frame;
  Status st = Status::kOk;
  auto apply = [&vehicle](const HilCommand& cmd) noexcept { return vehicle.apply(cmd); };
  if (!feed.pop_tick(&frame, apply, &st)) return HilPeriod::kStarved;
  if (!ok(st) && ok(*command_status)) *command_status = st;
  stamps->before_autopilot = stamp();
  const ActuatorCommand u = vehicle.autopilot_update(frame);
  stamps->before_logger = stamp();
  vehicle.logger_tick(frame, u);
  stamps->after_logger = stamp();
  lock.ticked(frame.t_us);
  return HilPeriod::kTicked;
}

}  // namespace rvp::core::hil
