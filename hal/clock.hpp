// hal::Clock — the monotonic time source of a vehicle or simulation.
//
// Purpose: one place where target time comes from. Time is `uint64_t t_us`, microseconds since an
// arbitrary epoch (boot on target), never goes backwards, never wraps in practice (584 000 years).
// Implementations: platform/linux MonotonicClock (CLOCK_MONOTONIC), platform/stm32 (timer),
// simulated clocks in tests and in the field simulator (time advanced by the caller).
//
// Calling context: task level (writer, composition roots). The 400 Hz control ISR receives its
// time from the concrete platform timer, not through this interface (STYLE.md §17).
// RAM: one vtable pointer. Not thread-safe unless the implementation says so.
#pragma once
#include <cstdint>

namespace rvp::hal {

class Clock {
 public:
  // Microseconds since the clock's epoch; monotonic non-decreasing.
  // Complexity O(1). Allocates no. Blocks no. Callable from: any context the implementation names.
  virtual uint64_t now_us() const noexcept = 0;

 protected:
  Clock() = default;
  Clock(const Clock&) = default;
  Clock& operator=(const Clock&) = default;
  // Not virtual on purpose: no deleting destructor, so no operator delete pulled into the M4 image.
  // Objects are never destroyed through a Clock*.
  ~Clock() = default;
};

}  // namespace rvp::hal
