// BxCanModel — a register-level model of the STM32F4 bxCAN (RM0090 ch. 32) over a RAM
// BxCanRegisters block, so platform/stm32/bxcan_port can be tested on the host.
//
// How it sees the driver: the block is plain memory, so the model cannot trap accesses. step()
// compares each register it owns with the value it last published: a difference is a software
// write, interpreted with the register's RM0090 semantics (rw, rc_w1, set-by-software /
// cleared-by-hardware); then it advances the hardware one step and publishes the read-only and
// hardware-owned bits. Consequences, kept visible rather than papered over:
//  - a write of exactly the published value is invisible (harmless for rw bits; for an rc_w1
//    flag it would be a missed clear — the driver's writes carry zeros in FMP0, so RF0R writes
//    differ from what is shown unless the FIFO is empty with only FOVR0 set);
//  - only the last write to a register between two steps counts;
//  - the hardware reacts at step(), not at the write (TME clears at the step after TXRQ).
//    Tests step after every driver call; init() steps the model through its poll hook.
// Modelled: sleep/init/normal mode transitions and INAK/SLAK (MCR INRQ/SLEEP), BTR writable only
// in init mode, TX mailboxes (TXRQ -> pending, TME, RQCP/TXOK, CODE, writes to a pending
// mailbox ignored and counted), priority by identifier or request order (TXFP), FIFO 0 with
// FMP0/FULL0/FOVR0/RFOM0 and RFLM, 32-bit filter banks (mask and list mode, FIFO assignment,
// activation, FINIT stops reception), ESR counters/flags, bus-off and ABOM recovery.
// Not modelled (a driver using them fails loudly or sees nothing): FIFO 1 reception, 16-bit
// filter scale, interrupts, time-triggered mode, LOW bits, ABRQ, MCR.RESET, loop-back/silent,
// wake-up from sleep by bus activity (AWUM), error counting (the test sets TEC/REC), the bus
// itself (frames are injected and taken off the "wire" by the test).
#pragma once
#include <cstdint>
#include <deque>
#include <vector>

#include "hal/can_port.hpp"
#include "platform/stm32/bxcan_registers.hpp"

namespace rvp::test {

// A frame as the transmitting mailbox held it when it went on the wire (TXRQ already clear).
struct WireFrame {
  uint32_t tir, tdtr, tdlr, tdhr;
};

class BxCanModel {
 public:
  enum class Mode : uint8_t { kSleep, kInit, kNormal };

  explicit BxCanModel(platform::stm32::BxCanRegisters& regs);  // puts the RM0090 reset values

  // Knobs for the environment (not for the driver).
  uint32_t mode_change_steps = 2;  // steps until the current bus activity ends / 11 recessive bits
  bool clock_enabled = true;       // false: RCC CAN1EN off: every register reads 0, writes lost
  bool bus_idle = true;            // false: never 11 recessive bits: no leaving init, no recovery
  uint32_t bus_off_recovery_steps = 4;  // stands for 128 x 11 recessive bits

  void step();
  static void step_hook(void* self) noexcept { static_cast<BxCanModel*>(self)->step(); }

  // The bus events below first take the driver's pending writes, as step() does.
  // The bus: arbitration picks one pending mailbox, it is sent and acknowledged. False if none
  // is pending, or the controller is not in normal mode or is bus-off.
  bool transmit_one();
  // A data (or remote) frame from another node. True if a filter routed it to FIFO 0 (it may
  // still be lost to an overrun).
  bool inject(const hal::CanFrame& f, bool remote = false);
  void set_error_counters(uint32_t tec, uint32_t rec);

  Mode mode() const { return mode_; }
  uint32_t fifo0_pending() const { return static_cast<uint32_t>(fifo_.size()); }
  uint32_t busy_mailbox_writes() const { return busy_mailbox_writes_; }  // driver bugs
  uint32_t btr_writes_outside_init() const { return btr_writes_outside_init_; }
  const std::vector<WireFrame>& wire() const { return wire_; }

 private:
  struct RxFrame {
    uint32_t rir, rdtr, rdlr, rdhr;
  };
  void take_writes();
  void advance_mode();
  void advance_error_state();
  void publish();
  bool passes_filters(uint32_t id_word, uint32_t* match_index) const;

  platform::stm32::BxCanRegisters& r_;
  Mode mode_ = Mode::kSleep;
  uint32_t mode_countdown_ = 0;
  bool pending_[3] = {};
  uint32_t request_seq_[3] = {};  // step at which TXRQ was seen, for TXFP
  WireFrame snapshot_[3] = {};    // a pending mailbox's content (writes to it are ignored)
  uint32_t seq_ = 0;
  uint32_t tsr_flags_ = 0;  // RQCP/TXOK bits
  std::deque<RxFrame> fifo_;
  bool full_ = false, overrun_ = false;
  uint32_t tec_ = 0, rec_ = 0, recovery_countdown_ = 0;
  bool bus_off_saw_init_ = false;  // without ABOM, recovery needs an init-mode request
  uint32_t busy_mailbox_writes_ = 0, btr_writes_outside_init_ = 0;
  uint32_t btr_ = 0;
  uint32_t published_rf0r_ = 0, published_tsr_ = 0;
  std::vector<WireFrame> wire_;
};

}  // namespace rvp::test
