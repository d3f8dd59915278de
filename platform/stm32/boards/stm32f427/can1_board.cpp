#include "platform/stm32/boards/stm32f427/can1_board.hpp"

namespace rvp::platform::stm32::boards {
namespace {

// RM0090: RCC at 0x40023800 (7.3), GPIOD at 0x40020C00 (8.4).
constexpr uintptr_t kRccAhb1Enr = 0x4002'3830u;
constexpr uintptr_t kRccApb1Enr = 0x4002'3840u;
constexpr uint32_t kGpioDEn = 1u << 3;
constexpr uint32_t kCan1En = 1u << 25;
constexpr uintptr_t kGpioD = 0x4002'0C00u;
constexpr uintptr_t kModer = 0x00, kOspeedr = 0x08, kPupdr = 0x0C, kAfrl = 0x20;
constexpr uint32_t kModeAf = 2u, kSpeedHigh = 2u, kPullUp = 1u, kAf9Can1 = 9u;
constexpr uint32_t kRxPin = 0, kTxPin = 1;

volatile uint32_t& reg(uintptr_t addr) noexcept { return *reinterpret_cast<volatile uint32_t*>(addr); }

// Sets the `width`-bit field of pin `pin` in the GPIO register at `addr` to `value`.
void set_pin_field(uintptr_t addr, uint32_t pin, uint32_t width, uint32_t value) noexcept {
  const uint32_t shift = pin * width;
  const uint32_t field = ((1u << width) - 1u) << shift;
  reg(addr) = (reg(addr) & ~field) | (value << shift);
}

}  // namespace

void can1_board_init() noexcept {
  reg(kRccAhb1Enr) = reg(kRccAhb1Enr) | kGpioDEn;
  reg(kRccApb1Enr) = reg(kRccApb1Enr) | kCan1En;
  // The read-back makes the enable take effect before the first peripheral access
  // (RM0090: a clock enable needs 2 bus cycles before the peripheral responds).
  const uint32_t readback = reg(kRccApb1Enr);
  (void)readback;
  for (uint32_t pin = kRxPin; pin <= kTxPin; ++pin) {  // PD0, PD1
    set_pin_field(kGpioD + kAfrl, pin, 4, kAf9Can1);
    set_pin_field(kGpioD + kOspeedr, pin, 2, kSpeedHigh);
    set_pin_field(kGpioD + kModer, pin, 2, kModeAf);
  }
  set_pin_field(kGpioD + kPupdr, kRxPin, 2, kPullUp);
}

}  // namespace rvp::platform::stm32::boards
