// Board facts for QEMU's mps2-an386 (Cortex-M4F). The test board: no SD, no CAN; storage is
// semihosting file I/O.
#pragma once
#include <cstdint>

namespace rvp::platform::stm32::boards {

struct Mps2An386 {
  static constexpr const char* kName = "mps2-an386";
  static constexpr uint32_t kCoreClockHz = 25'000'000;  // QEMU's nominal SYSCLK for this machine
  static constexpr uint32_t kFlashBytes = 4u << 20;
  static constexpr uint32_t kRamBytes = 4u << 20;
};

}  // namespace rvp::platform::stm32::boards
