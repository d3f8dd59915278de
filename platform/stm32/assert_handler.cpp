// Cortex-M4F composition roots: a violated contract prints where (semihosting console) and ends
// the session with a distinctive code. A flight build would latch a fault record and enter the
// vehicle's failsafe instead; that hook lands with the firmware image.
#include <cstdio>

#include "hal/assert.hpp"
#include "platform/stm32/semihosting.hpp"

namespace {
constexpr int kExitAssert = 0xF2;
}

extern "C" void rvp_assert_failed(const char* file, int line, const char* expr) noexcept {
  std::printf("%s:%d: RVP_ASSERT(%s) failed\n", file, line, expr);
  rvp::platform::stm32::semihost_exit(kExitAssert);
}
