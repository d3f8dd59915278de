#include "platform/stm32/bxcan_port.hpp"

namespace rvp::platform::stm32 {
namespace {

using namespace bxcan;

constexpr uint32_t kMaxStdId = 0x7FFu;
constexpr uint32_t kMaxExtId = 0x1FFF'FFFFu;
constexpr uint32_t kMaxBitrate = 1'000'000;  // ISO 11898 classic CAN
constexpr uint32_t kMaxPrescaler = kBtrBrpMask + 1u;
// Bit time in tq = 1 (sync) + BS1 + BS2. BS1 1..16, BS2 2..8 (>= 2: the CAN information
// processing time); 8 tq minimum keeps the sample point adjustable in 12.5 % steps or finer.
constexpr uint32_t kMinTq = 8, kMaxTq = 25;
constexpr uint32_t kMinBs2 = 2, kMaxBs2 = 8, kMaxBs1 = 16;
constexpr uint32_t kTargetSamplePermille = 875;
constexpr uint32_t kTxMailboxes = 3;
// Banks 0..13 are CAN1's: FMR.CAN2SB's reset value, which nothing in this tree changes. A
// constant, not a read of FMR, so a bad filter is refused before any register is touched.
constexpr uint32_t kCan1FilterBanks = 14;

// The TIxR/RIxR/FiRx identifier word (without TXRQ/RTR).
constexpr uint32_t id_word(uint32_t id, bool extended) noexcept {
  return extended ? (id << kIdExtShift) | kIdIde : id << kIdStdShift;
}

constexpr uint32_t sample_error_permille(uint32_t tq, uint32_t bs2) noexcept {
  const uint32_t sample = (tq - bs2) * 1000u / tq;  // sample point after sync + BS1
  return sample > kTargetSamplePermille ? sample - kTargetSamplePermille : kTargetSamplePermille - sample;
}

uint32_t pack(const uint8_t* b) noexcept {
  return uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
}

void unpack(uint32_t w, uint8_t* b) noexcept {
  for (uint32_t i = 0; i < 4; ++i) b[i] = static_cast<uint8_t>(w >> (8u * i));
}

bool filter_valid(const BxCanFilter& f) noexcept {
  if (f.bank >= kCan1FilterBanks) return false;
  switch (f.format) {
    case BxCanFilter::Format::kStandard: return f.id <= kMaxStdId && f.mask <= kMaxStdId;
    case BxCanFilter::Format::kExtended: return f.id <= kMaxExtId && f.mask <= kMaxExtId;
    case BxCanFilter::Format::kAny: return true;
  }
  return false;
}

}  // namespace

Status BxCanPort::bit_timing(uint32_t bitrate, uint32_t pclk1_hz, uint32_t* btr) noexcept {
  if (bitrate == 0u || bitrate > kMaxBitrate) return Status::kInvalidArgument;
  uint32_t best_tq = 0, best_bs2 = 0, best_err = ~0u;
  // Descending tq: on equal sample-point error the finer resolution wins.
  for (uint32_t tq = kMaxTq; tq >= kMinTq; --tq) {
    const uint32_t tq_rate = bitrate * tq;  // <= 25 MHz: no overflow
    if (pclk1_hz % tq_rate != 0u || pclk1_hz / tq_rate == 0u || pclk1_hz / tq_rate > kMaxPrescaler) continue;
    for (uint32_t bs2 = kMinBs2; bs2 <= kMaxBs2; ++bs2) {
      const uint32_t bs1 = tq - 1u - bs2;
      if (bs1 < 1u || bs1 > kMaxBs1) continue;
      const uint32_t err = sample_error_permille(tq, bs2);
      if (err < best_err) {
        best_tq = tq;
        best_bs2 = bs2;
        best_err = err;
      }
    }
  }
  if (best_tq == 0u) return Status::kInvalidArgument;
  const uint32_t prescaler = pclk1_hz / (bitrate * best_tq);
  const uint32_t bs1 = best_tq - 1u - best_bs2;
  *btr = (prescaler - 1u) | (bs1 - 1u) << kBtrTs1Shift | (best_bs2 - 1u) << kBtrTs2Shift |
         0u << kBtrSjwShift /* SJW = 1 tq */;
  return Status::kOk;
}

Status BxCanPort::wait_msr(uint32_t mask, uint32_t want) noexcept {
  for (uint32_t i = 0; i < poll_limit_; ++i) {
    if ((regs_.msr & mask) == want) return Status::kOk;
    if (hook_ != nullptr) hook_(hook_ctx_);
  }
  return (regs_.msr & mask) == want ? Status::kOk : Status::kTimeout;
}

void BxCanPort::program_filter(const BxCanFilter& f) noexcept {
  const uint32_t bit = 1u << f.bank;
  regs_.fmr = regs_.fmr | kFmrFinit;  // bank registers are writable only in filter init mode
  regs_.fa1r = regs_.fa1r & ~bit;
  regs_.fm1r = regs_.fm1r & ~bit;    // mask mode
  regs_.fs1r = regs_.fs1r | bit;     // one 32-bit filter
  regs_.ffa1r = regs_.ffa1r & ~bit;  // into FIFO 0
  // IDE and RTR are always compared (mask bits set), except IDE for kAny.
  switch (f.format) {
    case BxCanFilter::Format::kStandard:
      regs_.filter[f.bank].fr1 = id_word(f.id, false);
      regs_.filter[f.bank].fr2 = id_word(f.mask, false) | kIdIde | kIdRtr;
      break;
    case BxCanFilter::Format::kExtended:
      regs_.filter[f.bank].fr1 = id_word(f.id, true);
      regs_.filter[f.bank].fr2 = id_word(f.mask, true) | kIdRtr;  // IDE already in id_word
      break;
    case BxCanFilter::Format::kAny:
      regs_.filter[f.bank].fr1 = 0u;
      regs_.filter[f.bank].fr2 = kIdRtr;
      break;
  }
  regs_.fa1r = regs_.fa1r | bit;
  regs_.fmr = regs_.fmr & ~kFmrFinit;
}

Status BxCanPort::init(uint32_t bitrate, uint32_t pclk1_hz, const BxCanFilter& filter) noexcept {
  up_ = false;
  uint32_t btr = 0;
  if (!ok(bit_timing(bitrate, pclk1_hz, &btr)) || !filter_valid(filter)) {
    return Status::kInvalidArgument;
  }
  const uint32_t keep = regs_.mcr & kMcrDbf;  // debug freeze: keep the reset choice
  // Out of sleep (the reset state) into initialization mode.
  regs_.mcr = keep | kMcrInrq;
  if (!ok(wait_msr(kMsrInak | kMsrSlak, kMsrInak))) return Status::kTimeout;
  regs_.mcr = keep | kMcrInrq | kMcrAbom | kMcrAwum | kMcrTxfp;
  regs_.btr = btr;  // writable only in initialization mode
  program_filter(filter);
  // Normal mode: INAK clears once the controller has seen 11 recessive bits on RX.
  regs_.mcr = keep | kMcrAbom | kMcrAwum | kMcrTxfp;
  if (!ok(wait_msr(kMsrInak | kMsrSlak, 0u))) return Status::kTimeout;
  up_ = true;
  return Status::kOk;
}

Status BxCanPort::send(const hal::CanFrame& f) noexcept {
  if (f.len > 8u || f.id > (f.extended ? kMaxExtId : kMaxStdId)) return Status::kInvalidArgument;
  if (!up_ || (regs_.esr & kEsrBoff) != 0u) return Status::kIoError;
  const uint32_t tsr = regs_.tsr;
  uint32_t m = 0;
  while (m < kTxMailboxes && (tsr & tsr_tme(m)) == 0u) ++m;
  if (m == kTxMailboxes) return Status::kNoSpace;
  uint8_t bytes[8] = {};
  for (uint32_t i = 0; i < f.len; ++i) bytes[i] = f.data[i];
  BxCanTxMailbox& box = regs_.tx[m];
  box.tdtr = f.len;  // DLC; TGT = 0 (no time stamp in the frame)
  box.tdlr = pack(bytes);
  box.tdhr = pack(bytes + 4);
  // Identifier and TXRQ in one write, last: the mailbox is pending from here on.
  box.tir = id_word(f.id, f.extended) | kIdTxrq;
  return Status::kOk;
}

bool BxCanPort::receive(hal::CanFrame* out) noexcept {
  if (!up_) return false;
  const uint32_t rf0r = regs_.rf0r;
  // One RF0R write per call: FOVR0 is write-1-to-clear, RFOM0 releases; zeros leave the rest.
  uint32_t release = 0;
  if ((rf0r & kRfFovr) != 0u) {
    ++rx_overruns_;
    release |= kRfFovr;
  }
  if ((rf0r & kRfFmpMask) == 0u) {
    if (release != 0u) regs_.rf0r = release;
    return false;
  }
  const BxCanRxMailbox& box = regs_.rx[0];
  const uint32_t rir = box.rir;
  const uint32_t dlc = box.rdtr & kDlcMask;
  const uint32_t lo = box.rdlr, hi = box.rdhr;
  regs_.rf0r = release | kRfRfom;
  if ((rir & kIdRtr) != 0u) return false;  // the filter excludes remote frames; defensive
  out->extended = (rir & kIdIde) != 0u;
  out->id = out->extended ? rir >> kIdExtShift : rir >> kIdStdShift;
  out->len = static_cast<uint8_t>(dlc > 8u ? 8u : dlc);  // DLC 9..15 means 8 bytes in classic CAN
  uint8_t bytes[8];
  unpack(lo, bytes);
  unpack(hi, bytes + 4);
  for (uint32_t i = 0; i < 8u; ++i) out->data[i] = i < out->len ? bytes[i] : uint8_t{0};
  return true;
}

hal::CanBusState BxCanPort::state() const noexcept {
  const uint32_t esr = regs_.esr;
  if ((esr & kEsrBoff) != 0u) return hal::CanBusState::kBusOff;
  if ((esr & kEsrEpvf) != 0u) return hal::CanBusState::kPassive;
  return hal::CanBusState::kActive;
}

}  // namespace rvp::platform::stm32
