// MonotonicClock — hal::Clock on CLOCK_MONOTONIC (Linux host and Cortex-A7).
// Callable from any thread (clock_gettime is thread-safe and does not block). RAM: 8 B.
#pragma once
#include <cstdint>

#include "hal/clock.hpp"

namespace rvp::platform::linux_os {

class MonotonicClock final : public hal::Clock {
 public:
  // Complexity O(1) (vDSO). Allocates no. Blocks no. Callable from: any thread.
  uint64_t now_us() const noexcept override;
};

// Sleeps until the monotonic time reaches t_us (absolute; returns at once if already past).
// Used by the 400 Hz control loop on Linux. Blocks yes. Callable from: any thread.
void sleep_until_us(uint64_t t_us) noexcept;

}  // namespace rvp::platform::linux_os
