#include "platform/linux/monotonic_clock.hpp"

#include <cerrno>
#include <ctime>

namespace rvp::platform::linux_os {

uint64_t MonotonicClock::now_us() const noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000u + static_cast<uint64_t>(ts.tv_nsec) / 1000u;
}

void sleep_until_us(uint64_t t_us) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_us / 1000000u);
  ts.tv_nsec = static_cast<long>((t_us % 1000000u) * 1000u);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace rvp::platform::linux_os
