// BxCanRegisters — the STM32F4 bxCAN register block (RM0090 rev 19, ch. 32.9 "bxCAN registers"),
// as a struct of volatile words at the manual's offsets, plus the bit fields the driver uses.
//
// Purpose: one layout for silicon (the struct placed over CAN1 at 0x40006400, see
// boards/stm32f427/can1_board.hpp) and for the host test (a plain RAM instance driven by a
// register model, tests/platform/stm32/bxcan_model.hpp). The static_asserts pin every offset the
// driver touches to RM0090's register map, so a padding mistake fails the build, not the bus.
// Scope: CAN1 only. CAN2's block (0x40006800) has no filter registers: they live in CAN1's and
// are shared (banks from FMR.CAN2SB upwards belong to CAN2).
// RAM: none (the struct is the peripheral). Access: every member is a 32-bit volatile word, as
// the bxCAN registers must be accessed (RM0090: "by words (32 bits)").
#pragma once
#include <cstddef>
#include <cstdint>

namespace rvp::platform::stm32 {

struct BxCanTxMailbox {
  volatile uint32_t tir;   // identifier, RTR, IDE, TXRQ
  volatile uint32_t tdtr;  // DLC (bits 3:0), TGT, time stamp
  volatile uint32_t tdlr;  // data bytes 0..3, byte 0 in bits 7:0
  volatile uint32_t tdhr;  // data bytes 4..7
};

struct BxCanRxMailbox {
  volatile uint32_t rir;   // identifier, RTR, IDE (read-only)
  volatile uint32_t rdtr;  // DLC, filter match index, time stamp (read-only)
  volatile uint32_t rdlr;  // data bytes 0..3 (read-only)
  volatile uint32_t rdhr;  // data bytes 4..7 (read-only)
};

struct BxCanFilterBank {
  volatile uint32_t fr1;  // 32-bit mask mode: identifier
  volatile uint32_t fr2;  // 32-bit mask mode: mask (1 = bit must match)
};

struct BxCanRegisters {
  static constexpr uint32_t kFilterBanks = 28;  // STM32F4 (connectivity line with CAN2)

  volatile uint32_t mcr;   // 0x000 master control
  volatile uint32_t msr;   // 0x004 master status
  volatile uint32_t tsr;   // 0x008 transmit status
  volatile uint32_t rf0r;  // 0x00C receive FIFO 0
  volatile uint32_t rf1r;  // 0x010 receive FIFO 1
  volatile uint32_t ier;   // 0x014 interrupt enable
  volatile uint32_t esr;   // 0x018 error status
  volatile uint32_t btr;   // 0x01C bit timing
  uint32_t reserved0[88];  // 0x020..0x17F
  BxCanTxMailbox tx[3];    // 0x180, 0x190, 0x1A0
  BxCanRxMailbox rx[2];    // 0x1B0 (FIFO 0 output), 0x1C0 (FIFO 1 output)
  uint32_t reserved1[12];  // 0x1D0..0x1FF
  volatile uint32_t fmr;   // 0x200 filter master
  volatile uint32_t fm1r;  // 0x204 filter mode (0 = mask, 1 = list), one bit per bank
  uint32_t reserved2;      // 0x208
  volatile uint32_t fs1r;  // 0x20C filter scale (1 = single 32-bit)
  uint32_t reserved3;      // 0x210
  volatile uint32_t ffa1r;  // 0x214 filter FIFO assignment (0 = FIFO 0)
  uint32_t reserved4;       // 0x218
  volatile uint32_t fa1r;   // 0x21C filter activation
  uint32_t reserved5[8];    // 0x220..0x23F
  BxCanFilterBank filter[kFilterBanks];  // 0x240..0x31F
};

static_assert(sizeof(BxCanTxMailbox) == 0x10 && sizeof(BxCanRxMailbox) == 0x10, "mailbox stride");
static_assert(sizeof(BxCanFilterBank) == 0x8, "filter bank stride");
static_assert(offsetof(BxCanRegisters, mcr) == 0x000, "CAN_MCR");
static_assert(offsetof(BxCanRegisters, msr) == 0x004, "CAN_MSR");
static_assert(offsetof(BxCanRegisters, tsr) == 0x008, "CAN_TSR");
static_assert(offsetof(BxCanRegisters, rf0r) == 0x00C, "CAN_RF0R");
static_assert(offsetof(BxCanRegisters, rf1r) == 0x010, "CAN_RF1R");
static_assert(offsetof(BxCanRegisters, ier) == 0x014, "CAN_IER");
static_assert(offsetof(BxCanRegisters, esr) == 0x018, "CAN_ESR");
static_assert(offsetof(BxCanRegisters, btr) == 0x01C, "CAN_BTR");
static_assert(offsetof(BxCanRegisters, tx) == 0x180, "CAN_TI0R");
static_assert(offsetof(BxCanRegisters, rx) == 0x1B0, "CAN_RI0R");
static_assert(offsetof(BxCanRegisters, fmr) == 0x200, "CAN_FMR");
static_assert(offsetof(BxCanRegisters, fm1r) == 0x204, "CAN_FM1R");
static_assert(offsetof(BxCanRegisters, fs1r) == 0x20C, "CAN_FS1R");
static_assert(offsetof(BxCanRegisters, ffa1r) == 0x214, "CAN_FFA1R");
static_assert(offsetof(BxCanRegisters, fa1r) == 0x21C, "CAN_FA1R");
static_assert(offsetof(BxCanRegisters, filter) == 0x240, "CAN_F0R1");
static_assert(sizeof(BxCanRegisters) == 0x320, "CAN_F27R2 is the last word, at 0x31C");

// Bit fields (RM0090 32.9.2-32.9.5). Names follow the manual's.
namespace bxcan {
// CAN_MCR
constexpr uint32_t kMcrInrq = 1u << 0;   // initialization request
constexpr uint32_t kMcrSleep = 1u << 1;  // sleep request (set after reset)
constexpr uint32_t kMcrTxfp = 1u << 2;   // transmit priority by request order (not identifier)
constexpr uint32_t kMcrRflm = 1u << 3;   // receive FIFO locked against overrun
constexpr uint32_t kMcrNart = 1u << 4;   // no automatic retransmission
constexpr uint32_t kMcrAwum = 1u << 5;   // automatic wake-up on bus activity
constexpr uint32_t kMcrAbom = 1u << 6;   // automatic bus-off recovery
constexpr uint32_t kMcrTtcm = 1u << 7;   // time-triggered mode
constexpr uint32_t kMcrReset = 1u << 15;  // software master reset
constexpr uint32_t kMcrDbf = 1u << 16;    // freeze CAN during debug (set after reset)
// CAN_MSR
constexpr uint32_t kMsrInak = 1u << 0;  // in initialization mode
constexpr uint32_t kMsrSlak = 1u << 1;  // in sleep mode
// CAN_TSR: per mailbox m, RQCPm/TXOKm/ALSTm/TERRm/ABRQm at bits 8m+0/1/2/3/7; TMEm at 26+m.
constexpr uint32_t tsr_rqcp(uint32_t m) noexcept { return 1u << (8u * m); }
constexpr uint32_t tsr_txok(uint32_t m) noexcept { return 2u << (8u * m); }
constexpr uint32_t tsr_alst(uint32_t m) noexcept { return 4u << (8u * m); }
constexpr uint32_t tsr_terr(uint32_t m) noexcept { return 8u << (8u * m); }
constexpr uint32_t tsr_abrq(uint32_t m) noexcept { return 0x80u << (8u * m); }
constexpr uint32_t tsr_tme(uint32_t m) noexcept { return 1u << (26u + m); }
constexpr uint32_t kTsrCodeShift = 24;  // CODE[1:0]: next free mailbox
constexpr uint32_t kTsrCodeMask = 3u << kTsrCodeShift;
// CAN_RF0R
constexpr uint32_t kRfFmpMask = 3u;      // FMP0[1:0]: messages pending (read-only)
constexpr uint32_t kRfFull = 1u << 3;    // FULL0 (rc_w1)
constexpr uint32_t kRfFovr = 1u << 4;    // FOVR0 (rc_w1): a message was lost to a full FIFO
constexpr uint32_t kRfRfom = 1u << 5;    // RFOM0: release the output mailbox (hardware clears)
// CAN_ESR
constexpr uint32_t kEsrEwgf = 1u << 0;  // error warning (a counter >= 96)
constexpr uint32_t kEsrEpvf = 1u << 1;  // error passive (a counter > 127)
constexpr uint32_t kEsrBoff = 1u << 2;  // bus-off (TEC > 255)
constexpr uint32_t kEsrTecShift = 16;   // TEC[7:0]
constexpr uint32_t kEsrRecShift = 24;   // REC[7:0]
// CAN_BTR: every field holds its value minus one.
constexpr uint32_t kBtrBrpMask = 0x3FFu;  // BRP[9:0]: prescaler - 1
constexpr uint32_t kBtrTs1Shift = 16;     // TS1[3:0]: BS1 - 1 (BS1 1..16 tq)
constexpr uint32_t kBtrTs2Shift = 20;     // TS2[2:0]: BS2 - 1 (BS2 1..8 tq)
constexpr uint32_t kBtrSjwShift = 24;     // SJW[1:0]: SJW - 1
constexpr uint32_t kBtrLbkm = 1u << 30;   // loop-back
constexpr uint32_t kBtrSilm = 1u << 31;   // silent
// CAN_TIxR / CAN_RIxR / CAN_FiRx (32-bit scale): same identifier layout.
constexpr uint32_t kIdTxrq = 1u << 0;  // TIxR only: transmit request
constexpr uint32_t kIdRtr = 1u << 1;   // remote frame
constexpr uint32_t kIdIde = 1u << 2;   // extended identifier
constexpr uint32_t kIdStdShift = 21;   // STID[10:0] at 31:21
constexpr uint32_t kIdExtShift = 3;    // EXID[28:0] at 31:3
constexpr uint32_t kDlcMask = 0xFu;    // TDTxR / RDTxR DLC[3:0]
// CAN_FMR
constexpr uint32_t kFmrFinit = 1u << 0;  // filter initialization mode (reception off)
constexpr uint32_t kFmrCan2sbShift = 8;  // CAN2SB[5:0]: first bank of CAN2
constexpr uint32_t kFmrCan2sbMask = 0x3Fu << kFmrCan2sbShift;
}  // namespace bxcan

}  // namespace rvp::platform::stm32
