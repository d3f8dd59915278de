// BxCanPort — hal::CanPort on the STM32F4's bxCAN controller (CAN1), register level, polling.
//
// TESTED AGAINST A REGISTER MODEL, NOT ON SILICON: tests/platform/stm32/bxcan_port_test.cpp
// drives it over a RAM register block animated by tests/platform/stm32/bxcan_model.hpp, which
// implements the RM0090 register semantics the driver relies on. QEMU (netduinoplus2,
// mps2-an386) has no bxCAN model, so the M4 build only compiles it. First bring-up on a board
// must check: INAK/SLAK handshakes, the bit timing on a scope, the filter, bus-off recovery.
//
// Purpose: the vehicle side of the log offload (storage/OFFLOAD.md) over classic CAN.
// Design: polling only — no ISR, no IER bits set, so it adds no interrupt latency to the 400 Hz
// control ISR; the offload task calls send()/receive() at its own rate, and the hardware queues
// (3 TX mailboxes, 3-deep RX FIFO 0) absorb the gap. FIFO 1 is unused.
// Configuration set by init(): automatic bus-off recovery (ABOM), automatic wake-up (AWUM),
// automatic retransmission (NART = 0), transmit order = request order (TXFP = 1, so frames with
// equal identifiers leave in the order they were sent), FIFO not locked (RFLM = 0: on overrun
// the newest frame replaces the FIFO's last; rx_overruns() counts it), normal mode (no
// loop-back/silent), one 32-bit mask filter bank into FIFO 0.
// Integration: the board enables the CAN1 clock and the pins first (boards/stm32f427/
// can1_board.hpp) and passes the register block placed at CAN1's address.
// Calling context: one task (never the control ISR); not thread-safe. init() is start-up only.
// RAM: 28 B on the M4 (vtable pointer, register reference, poll hook + context, poll limit,
// overrun counter, state). Flash (M4 Release -O3): 1.55 KiB, of which bit_timing() is 628 B;
// 1.8 KiB linked into an image with the board hook and a minimal caller (2026-12-17).
// Allocates no. Blocks no, except init()'s bounded polling (poll_limit register reads).
#pragma once
#include <cstdint>

#include "hal/can_port.hpp"
#include "hal/status.hpp"
#include "platform/stm32/bxcan_registers.hpp"

namespace rvp::platform::stm32 {

// The one filter bank init() programs. A frame enters FIFO 0 when its format matches and
// (frame.id & mask) == (id & mask); remote frames never pass (hal::CanFrame cannot carry one).
struct BxCanFilter {
  enum class Format : uint8_t { kStandard, kExtended, kAny };
  uint32_t id = 0;
  uint32_t mask = 0;
  Format format = Format::kAny;  // kAny: every data frame of either format; id and mask unused
  uint8_t bank = 0;              // CAN1's banks: 0..13 (FMR.CAN2SB at reset; 14..27 are CAN2's)
};

class BxCanPort final : public hal::CanPort {
 public:
  // Called between two polls of a status register (init() only): on silicon nullptr (each
  // poll is one APB1 read) or a short delay; in the host test it advances the register model,
  // as time passing lets the hardware react.
  using PollHook = void (*)(void* ctx) noexcept;
  // ~100 000 APB1 reads is a few ms at 168 MHz: entering init waits for the frame on the bus
  // to end (< 0.3 ms at 500 kbit/s), leaving it for 11 recessive bits (22 us at 500 kbit/s).
  static constexpr uint32_t kDefaultPollLimit = 100'000;

  explicit BxCanPort(BxCanRegisters& regs, PollHook hook = nullptr, void* hook_ctx = nullptr,
                     uint32_t poll_limit = kDefaultPollLimit) noexcept
      : regs_(regs), hook_(hook), hook_ctx_(hook_ctx), poll_limit_(poll_limit) {}

  // Wakes the controller, programs bit timing, options and the filter, and joins the bus.
  // kInvalidArgument: no exact bit timing for (bitrate, pclk1_hz) (see bit_timing()) or a bad
  // filter (bank not CAN1's, id/mask wider than the format); the registers are then untouched.
  // kTimeout: the controller did not acknowledge entering or leaving initialization mode within
  // poll_limit polls (clock not enabled, RX pin held dominant, bus never idle). Start-up only.
  [[nodiscard]] Status init(uint32_t bitrate, uint32_t pclk1_hz, const BxCanFilter& filter) noexcept;

  // CAN_BTR for `bitrate` from the APB1 clock: SJW = 1 tq, prescaler exact (no rounding), bit of
  // 8..25 tq, BS2 >= 2 tq, sample point closest to 87.5 % (ties: more tq per bit). At 42 MHz:
  //   1 Mbit/s:   prescaler 3, 14 tq = 1 + BS1 11 + BS2 2, sample point 12/14 = 85.7 %
  //   500 kbit/s: prescaler 6, 14 tq = 1 + BS1 11 + BS2 2, sample point 85.7 %
  // (87.5 % itself needs 8, 16 or 24 tq per bit, which 42 MHz divides for neither rate.)
  // kInvalidArgument when no prescaler divides exactly or bitrate is 0 or above 1 Mbit/s.
  [[nodiscard]] static Status bit_timing(uint32_t bitrate, uint32_t pclk1_hz, uint32_t* btr) noexcept;

  [[nodiscard]] Status send(const hal::CanFrame& f) noexcept override;
  bool receive(hal::CanFrame* out) noexcept override;
  hal::CanBusState state() const noexcept override;

  // FIFO 0 overruns seen (FOVR0 flags cleared by receive()): each is >= 1 frame lost.
  uint32_t rx_overruns() const noexcept { return rx_overruns_; }

 private:
  // Polls MSR until (MSR & mask) == want; kTimeout after poll_limit_ reads.
  [[nodiscard]] Status wait_msr(uint32_t mask, uint32_t want) noexcept;
  void program_filter(const BxCanFilter& filter) noexcept;

  BxCanRegisters& regs_;
  PollHook hook_;
  void* hook_ctx_;
  uint32_t poll_limit_;
  uint32_t rx_overruns_ = 0;
  bool up_ = false;  // init() completed: send()/receive() touch the mailboxes only then
};

}  // namespace rvp::platform::stm32
