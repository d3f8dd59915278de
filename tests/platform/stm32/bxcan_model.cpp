#include "bxcan_model.hpp"

#include <gtest/gtest.h>

namespace rvp::test {
namespace {

using namespace platform::stm32::bxcan;

constexpr uint32_t kPattern = 0xA5A5'A5A4u;  // "undefined at reset" (TXRQ clear)
constexpr uint32_t kMaxFifo = 3;
constexpr uint32_t kMsrSamp = 1u << 10, kMsrRx = 1u << 11;  // recessive when the bus idles

bool differs(const platform::stm32::BxCanTxMailbox& box, const WireFrame& w) {
  return box.tir != w.tir || box.tdtr != w.tdtr || box.tdlr != w.tdlr || box.tdhr != w.tdhr;
}

// Arbitration order of a TIxR word: lower wins. The fields in wire order: base id (11 bits),
// RTR (standard) or SRR = 1 (extended), IDE, 18 extension bits, RTR (extended).
uint32_t arbitration_key(uint32_t tir) {
  const uint32_t base = tir >> 21, rtr = (tir & kIdRtr) != 0u ? 1u : 0u;
  if ((tir & kIdIde) == 0u) return base << 21 | rtr << 20;
  return base << 21 | 1u << 20 | 1u << 19 | ((tir >> 3) & 0x3FFFFu) << 1 | rtr;
}

uint32_t pack(const uint8_t* b) {
  return uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
}

}  // namespace

BxCanModel::BxCanModel(platform::stm32::BxCanRegisters& regs) : r_(regs) {
  r_.mcr = 0x0001'0002u;  // DBF | SLEEP
  r_.msr = 0x0000'0C02u;  // RX | SAMP | SLAK
  r_.tsr = 0x1C00'0000u;  // TME0..2
  r_.rf0r = r_.rf1r = r_.ier = r_.esr = 0u;
  r_.btr = btr_ = 0x0123'0000u;
  for (auto& box : r_.tx) box.tir = box.tdtr = box.tdlr = box.tdhr = kPattern;
  for (auto& box : r_.rx) box.rir = box.rdtr = box.rdlr = box.rdhr = kPattern;
  r_.fmr = 0x2A1C'0E01u;  // CAN2SB = 14, FINIT (and reserved bits as the manual gives them)
  r_.fm1r = r_.fs1r = r_.ffa1r = r_.fa1r = 0u;
  for (auto& bank : r_.filter) bank.fr1 = bank.fr2 = kPattern;
  published_tsr_ = r_.tsr;
}

void BxCanModel::step() {
  if (!clock_enabled) {
    auto* word = reinterpret_cast<volatile uint32_t*>(&r_);
    for (size_t i = 0; i < sizeof(r_) / sizeof(uint32_t); ++i) word[i] = 0u;
    return;
  }
  take_writes();
  advance_mode();
  advance_error_state();
  publish();
}

void BxCanModel::take_writes() {
  if ((r_.mcr & kMcrReset) != 0u) ADD_FAILURE() << "MCR.RESET is not modelled";
  if ((r_.mcr & kMcrTtcm) != 0u) ADD_FAILURE() << "time-triggered mode is not modelled";
  if ((r_.btr & (kBtrLbkm | kBtrSilm)) != 0u) ADD_FAILURE() << "loop-back/silent not modelled";
  if (r_.btr != btr_) {
    if (mode_ == Mode::kInit) {
      btr_ = r_.btr;
    } else {
      ++btr_writes_outside_init_;  // hardware ignores it
      r_.btr = btr_;
    }
  }
  for (uint32_t m = 0; m < 3; ++m) {
    auto& box = r_.tx[m];
    if (pending_[m]) {
      if (differs(box, snapshot_[m])) {  // write-protected while pending
        ++busy_mailbox_writes_;
        box.tir = snapshot_[m].tir, box.tdtr = snapshot_[m].tdtr;
        box.tdlr = snapshot_[m].tdlr, box.tdhr = snapshot_[m].tdhr;
      }
    } else if ((box.tir & kIdTxrq) != 0u) {
      pending_[m] = true;
      request_seq_[m] = seq_++;
      snapshot_[m] = WireFrame{box.tir, box.tdtr, box.tdlr, box.tdhr};
      // A new request clears the mailbox's previous completion status (RQCP and with it the rest).
      tsr_flags_ &= ~(tsr_rqcp(m) | tsr_txok(m) | tsr_alst(m) | tsr_terr(m));
    }
  }
  const uint32_t tsr = r_.tsr;
  if (tsr != published_tsr_) {
    for (uint32_t m = 0; m < 3; ++m) {
      if ((tsr & tsr_rqcp(m)) != 0u) tsr_flags_ &= ~(tsr_rqcp(m) | tsr_txok(m) | tsr_alst(m) | tsr_terr(m));
      if ((tsr & tsr_abrq(m)) != 0u) ADD_FAILURE() << "ABRQ is not modelled";
    }
  }
  const uint32_t rf0r = r_.rf0r;
  if (rf0r != published_rf0r_) {
    if ((rf0r & kRfFull) != 0u) full_ = false;
    if ((rf0r & kRfFovr) != 0u) overrun_ = false;
    if ((rf0r & kRfRfom) != 0u && !fifo_.empty()) fifo_.pop_front();  // no effect when empty
  }
}

void BxCanModel::advance_mode() {
  const bool inrq = (r_.mcr & kMcrInrq) != 0u, sleep = (r_.mcr & kMcrSleep) != 0u;
  Mode target = mode_;  // RM0090 figure 336 (bxCAN operating modes)
  if (inrq && !sleep) target = Mode::kInit;
  if (!inrq && !sleep) target = Mode::kNormal;
  if (!inrq && sleep) target = Mode::kSleep;
  if (target == mode_) {
    mode_countdown_ = mode_change_steps;
    return;
  }
  // Into normal mode only after 11 recessive bits; every change after the current activity.
  if (target == Mode::kNormal && !bus_idle) return;
  if (mode_countdown_ > 0u) --mode_countdown_;
  if (mode_countdown_ > 0u) return;
  if (target == Mode::kInit && tec_ > 255u) bus_off_saw_init_ = true;
  mode_ = target;
  mode_countdown_ = mode_change_steps;
}

void BxCanModel::advance_error_state() {
  if (tec_ <= 255u || mode_ != Mode::kNormal || !bus_idle) return;
  // ABOM: recovery starts by itself; without it, only after an init-mode request.
  if ((r_.mcr & kMcrAbom) == 0u && !bus_off_saw_init_) return;
  if (recovery_countdown_ > 0u) --recovery_countdown_;
  if (recovery_countdown_ == 0u) tec_ = rec_ = 0u;
}

void BxCanModel::publish() {
  r_.msr = (mode_ == Mode::kInit ? kMsrInak : 0u) | (mode_ == Mode::kSleep ? kMsrSlak : 0u) |
           (bus_idle ? kMsrSamp | kMsrRx : 0u);
  uint32_t tsr = tsr_flags_;
  uint32_t code = 3;
  for (uint32_t m = 0; m < 3; ++m) {
    if (pending_[m]) continue;
    tsr |= tsr_tme(m);
    if (code == 3u) code = m;  // the next free mailbox
  }
  if (code == 3u) {  // all pending: the one with the lowest priority
    code = 0;
    for (uint32_t m = 1; m < 3; ++m) {
      if (arbitration_key(snapshot_[m].tir) >= arbitration_key(snapshot_[code].tir)) code = m;
    }
  }
  r_.tsr = published_tsr_ = tsr | code << kTsrCodeShift;
  r_.rf0r = published_rf0r_ = static_cast<uint32_t>(fifo_.size()) | (full_ ? kRfFull : 0u) |
                              (overrun_ ? kRfFovr : 0u);
  if (!fifo_.empty()) {
    const RxFrame& f = fifo_.front();
    r_.rx[0].rir = f.rir, r_.rx[0].rdtr = f.rdtr, r_.rx[0].rdlr = f.rdlr, r_.rx[0].rdhr = f.rdhr;
  }
  const uint32_t tec = tec_, rec = rec_;
  r_.esr = (tec >= 96u || rec >= 96u ? kEsrEwgf : 0u) | (tec > 127u || rec > 127u ? kEsrEpvf : 0u) |
           (tec > 255u ? kEsrBoff : 0u) | (tec & 0xFFu) << kEsrTecShift | (rec & 0xFFu) << kEsrRecShift;
}

bool BxCanModel::transmit_one() {
  take_writes();
  if (mode_ != Mode::kNormal || tec_ > 255u) return false;
  const bool by_request = (r_.mcr & kMcrTxfp) != 0u;
  int best = -1;
  for (uint32_t m = 0; m < 3; ++m) {
    if (!pending_[m]) continue;
    if (best < 0) {
      best = static_cast<int>(m);
      continue;
    }
    const auto b = static_cast<uint32_t>(best);
    const bool earlier = by_request ? request_seq_[m] < request_seq_[b]
                                    : arbitration_key(snapshot_[m].tir) < arbitration_key(snapshot_[b].tir);
    if (earlier) best = static_cast<int>(m);  // equal: the lower mailbox number stays
  }
  if (best < 0) return false;
  const auto m = static_cast<uint32_t>(best);
  WireFrame sent = snapshot_[m];
  sent.tir &= ~kIdTxrq;
  wire_.push_back(sent);
  r_.tx[m].tir = sent.tir;  // hardware clears TXRQ
  pending_[m] = false;
  tsr_flags_ |= tsr_rqcp(m) | tsr_txok(m);
  publish();
  return true;
}

bool BxCanModel::passes_filters(uint32_t id_word, uint32_t* match_index) const {
  const uint32_t banks = (r_.fmr & kFmrCan2sbMask) >> kFmrCan2sbShift;  // CAN1's
  // Priority (RM0090 32.7.4): list mode before mask mode, then the lower bank.
  for (uint32_t pass = 0; pass < 2; ++pass) {
    const bool want_list = pass == 0u;
    uint32_t index[2] = {0, 0};  // FMI numbering per FIFO, over all banks, active or not
    for (uint32_t b = 0; b < banks; ++b) {
      const uint32_t bit = 1u << b;
      const bool list = (r_.fm1r & bit) != 0u;
      const uint32_t fifo = (r_.ffa1r & bit) != 0u ? 1u : 0u;
      const uint32_t first = index[fifo];
      index[fifo] += list ? 2u : 1u;
      if ((r_.fa1r & bit) == 0u || list != want_list) continue;
      if ((r_.fs1r & bit) == 0u) {
        ADD_FAILURE() << "16-bit filter scale is not modelled (bank " << b << ")";
        continue;
      }
      const uint32_t fr1 = r_.filter[b].fr1, fr2 = r_.filter[b].fr2;
      bool hit = false;
      uint32_t fmi = first;
      if (list) {
        hit = (id_word & ~1u) == (fr1 & ~1u) || (id_word & ~1u) == (fr2 & ~1u);
        if ((id_word & ~1u) != (fr1 & ~1u)) fmi = first + 1u;
      } else {
        hit = ((id_word ^ fr1) & fr2 & ~1u) == 0u;
      }
      if (!hit) continue;
      *match_index = fmi;
      return fifo == 0u;  // a FIFO 1 filter takes the frame away from FIFO 0
    }
  }
  return false;
}

bool BxCanModel::inject(const hal::CanFrame& f, bool remote) {
  take_writes();
  if (mode_ != Mode::kNormal || tec_ > 255u || (r_.fmr & kFmrFinit) != 0u) return false;
  const uint32_t id_word = (f.extended ? (f.id << kIdExtShift) | kIdIde : f.id << kIdStdShift) |
                           (remote ? kIdRtr : 0u);
  uint32_t fmi = 0;
  if (!passes_filters(id_word, &fmi)) return false;
  const RxFrame frame{id_word, uint32_t{f.len} | fmi << 8, pack(f.data), pack(f.data + 4)};
  if (fifo_.size() < kMaxFifo) {
    fifo_.push_back(frame);
    if (fifo_.size() == kMaxFifo) full_ = true;
  } else {
    overrun_ = true;
    if ((r_.mcr & kMcrRflm) == 0u) fifo_.back() = frame;  // unlocked: the newest replaces the last
  }
  publish();
  return true;
}

void BxCanModel::set_error_counters(uint32_t tec, uint32_t rec) {
  take_writes();
  if (tec > 255u && tec_ <= 255u) {
    recovery_countdown_ = bus_off_recovery_steps;
    bus_off_saw_init_ = false;
  }
  tec_ = tec;
  rec_ = rec;
  publish();
}

}  // namespace rvp::test
