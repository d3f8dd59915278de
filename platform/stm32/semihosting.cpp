#include "platform/stm32/semihosting.hpp"

extern "C" void initialise_monitor_handles(void);  // newlib rdimon

namespace rvp::platform::stm32 {
namespace {
constexpr uint32_t kSysExitExtended = 0x20;  // SYS_EXIT_EXTENDED: carries a full exit code
constexpr uint32_t kAdpStoppedApplicationExit = 0x20026;

}  // namespace

uint32_t semihost_call(uint32_t op, const void* arg) noexcept {
  register uint32_t r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void semihost_init_stdio() noexcept { initialise_monitor_handles(); }

void semihost_exit(int code) noexcept {
  const uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<uint32_t>(code)};
  static_cast<void>(semihost_call(kSysExitExtended, block));
  for (;;) {
  }
}

}  // namespace rvp::platform::stm32
