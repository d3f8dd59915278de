// SysTick — the Cortex-M core timer, used as the 400 Hz control-loop interrupt of the firmware
// image on QEMU's mps2-an386 (processor clock 25 MHz: reload 62 499). A real STM32F427 build
// would run the loop from a general-purpose timer (TIM2/TIM5, 32-bit, on APB1: 42 MHz at a
// 168 MHz core, the timer clock doubled to 84 MHz; priority 0) and keep SysTick for the RTOS tick; the ISR body is the same.
// Also the cycle probe of the benchmarks: current_value() counts down at the processor clock.
// Callable from: any context. RAM: none. Allocates no.
#pragma once
#include <cstdint>

namespace rvp::platform::stm32 {

struct SysTick {
  static constexpr uintptr_t kCsr = 0xE000E010u;  // control and status
  static constexpr uintptr_t kRvr = 0xE000E014u;  // reload value
  static constexpr uintptr_t kCvr = 0xE000E018u;  // current value
  static constexpr uint32_t kEnable = 1u << 0;
  static constexpr uint32_t kTickInt = 1u << 1;
  static constexpr uint32_t kProcessorClock = 1u << 2;

  static volatile uint32_t& reg(uintptr_t a) noexcept { return *reinterpret_cast<volatile uint32_t*>(a); }

  // Starts the interrupt every `reload + 1` processor clocks.
  static void start(uint32_t reload) noexcept {
    reg(kRvr) = reload;
    reg(kCvr) = 0u;
    reg(kCsr) = kEnable | kTickInt | kProcessorClock;
  }
  static void stop() noexcept { reg(kCsr) = 0u; }
  static uint32_t current_value() noexcept { return reg(kCvr); }
  static uint32_t reload() noexcept { return reg(kRvr); }
  // Clocks elapsed between two current_value() reads within one period (counts down, wraps at reload).
  static uint32_t elapsed(uint32_t from, uint32_t to) noexcept {
    return from >= to ? from - to : from + (reload() + 1u) - to;
  }
};

inline void wait_for_interrupt() noexcept { __asm volatile("wfi" ::: "memory"); }

}  // namespace rvp::platform::stm32
