// The STM32F427 board's half of CAN1 bring-up: what BxCanPort (platform/stm32/bxcan_port.hpp)
// deliberately leaves to the board — the peripheral clock, the pins, the register block's
// address and the APB1 clock the bit timing derives from.
//
// Pins: PD0 = CAN1_RX, PD1 = CAN1_TX, alternate function 9 (Pixhawk 1 / FMUv2 CAN1 to the
// transceiver). A board routing CAN1 to PB8/PB9 (also AF9) changes only can1_board_init().
// Clocks: SYSCLK 168 MHz, APB1 = SYSCLK / 4 = 42 MHz (assumes the RCC tree is set up by the
// clock start-up, which this tree does not have yet: under QEMU the core runs at reset clocks).
// Use (thread mode, once, before BxCanPort::init):
//   can1_board_init();
//   BxCanPort can(can1_registers());
//   Status s = can.init(Stm32F427::kCanBitrate, kCan1Pclk1Hz, filter);
// NOT RUN: QEMU has no bxCAN model and its netduinoplus2 RCC/GPIO models were not checked.
// RAM: none. Allocates no.
#pragma once
#include <cstdint>

#include "platform/stm32/bxcan_registers.hpp"

namespace rvp::platform::stm32::boards {

constexpr uintptr_t kCan1Base = 0x4000'6400u;  // RM0090 table 1, APB1
constexpr uint32_t kCan1Pclk1Hz = 42'000'000;

// Enables the GPIOD and CAN1 clocks and puts PD0/PD1 in AF9 (RX with pull-up, so an unpowered
// transceiver reads recessive). Read-modify-writes only the bits of those pins and clocks.
void can1_board_init() noexcept;

inline BxCanRegisters& can1_registers() noexcept {
  return *reinterpret_cast<BxCanRegisters*>(kCan1Base);
}

}  // namespace rvp::platform::stm32::boards
