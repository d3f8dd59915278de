// Board facts for an STM32F427 flight controller (Pixhawk 1 / 2.4-class).
#pragma once
#include <cstdint>

namespace rvp::platform::stm32::boards {

struct Stm32F427 {
  static constexpr const char* kName = "stm32f427";
  static constexpr uint32_t kCoreClockHz = 168'000'000;
  static constexpr uint32_t kFlashBytes = 2048u * 1024u;
  static constexpr uint32_t kRamBytes = 192u * 1024u;  // + 64 KiB CCM
  static constexpr uint32_t kCcmBytes = 64u * 1024u;
  static constexpr uint32_t kCanBitrate = 1'000'000;   // CAN1, UAVCAN-style 1 Mbit/s
  static constexpr uint32_t kSdSectorBytes = 512;
};

}  // namespace rvp::platform::stm32::boards
