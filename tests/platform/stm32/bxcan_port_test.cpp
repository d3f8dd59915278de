// BxCanPort over a RAM register block animated by BxCanModel (RM0090 semantics): bit timing
// from the RM0090 formula, bounded init, identifier/data encoding byte for byte, mailbox
// exhaustion, bus-off, reception, filtering, overrun counting, argument checks.
// The expected register words are written out from RM0090's field layout, not from the driver.
#include "platform/stm32/bxcan_port.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "bxcan_model.hpp"

namespace {

using rvp::Status;
using rvp::hal::CanBusState;
using rvp::hal::CanFrame;
using rvp::platform::stm32::BxCanFilter;
using rvp::platform::stm32::BxCanPort;
using rvp::platform::stm32::BxCanRegisters;
using rvp::test::BxCanModel;
using rvp::test::WireFrame;

constexpr uint32_t kPclk1 = 42'000'000;
constexpr uint32_t kPollLimit = 1000;
constexpr uint32_t kTxrq = 1u, kTme0 = 1u << 26, kTmeAll = 7u << 26;

CanFrame frame(uint32_t id, bool extended, std::vector<uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.len = static_cast<uint8_t>(bytes.size());
  for (size_t i = 0; i < bytes.size() && i < 8; ++i) f.data[i] = bytes[i];
  return f;
}

// The RM0090 bit-timing fields of a CAN_BTR word (each stored minus one).
struct BtrFields {
  uint32_t prescaler, bs1, bs2, sjw;
  explicit BtrFields(uint32_t btr)
      : prescaler((btr & 0x3FFu) + 1u), bs1(((btr >> 16) & 0xFu) + 1u), bs2(((btr >> 20) & 0x7u) + 1u),
        sjw(((btr >> 24) & 0x3u) + 1u) {}
  uint32_t tq_per_bit() const { return 1u + bs1 + bs2; }  // sync segment + BS1 + BS2
  double sample_point() const { return (1.0 + bs1) / tq_per_bit(); }
};

// The driver over a register block and its model; every driver call is followed by a model
// step, as the hardware reacts between two accesses. init() steps the model through the hook.
struct Bench {
  BxCanRegisters regs{};
  BxCanModel model{regs};
  BxCanPort port{regs, &BxCanModel::step_hook, &model, kPollLimit};

  Status init(uint32_t bitrate = 1'000'000, const BxCanFilter& filter = BxCanFilter{}) {
    const Status s = port.init(bitrate, kPclk1, filter);
    model.step();
    return s;
  }
  Status send(const CanFrame& f) {
    const Status s = port.send(f);
    model.step();
    return s;
  }
  bool receive(CanFrame* f) {
    const bool r = port.receive(f);
    model.step();
    return r;
  }
  ~Bench() {  // the driver never wrote where the hardware would have ignored it
    EXPECT_EQ(model.busy_mailbox_writes(), 0u);
    EXPECT_EQ(model.btr_writes_outside_init(), 0u);
  }
};

void expect_same(const CanFrame& got, const CanFrame& want) {
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.extended, want.extended);
  ASSERT_EQ(got.len, want.len);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(got.data[i], i < want.len ? want.data[i] : 0) << "byte " << i;
}

TEST(BxCanPort, BitTimingAt42MHzGivesTheExactRateNearAn875PercentSamplePoint) {
  for (uint32_t bitrate : {1'000'000u, 500'000u}) {
    Bench b;
    ASSERT_EQ(b.init(bitrate), Status::kOk);
    const BtrFields t(b.regs.btr);  // as the model accepted it, in init mode
    EXPECT_EQ(kPclk1 % (t.prescaler * t.tq_per_bit()), 0u) << bitrate;
    EXPECT_EQ(kPclk1 / (t.prescaler * t.tq_per_bit()), bitrate);
    EXPECT_NEAR(t.sample_point(), 0.875, 0.025) << bitrate;
    EXPECT_EQ(t.sjw, 1u);
    EXPECT_GE(t.bs2, 2u);  // information processing time
    EXPECT_EQ(b.regs.btr & 0xC000'0000u, 0u);  // no loop-back, no silent mode
  }
}

TEST(BxCanPort, BitTimingIsExactOrRefusedAcrossClocksAndRates) {
  for (uint32_t pclk : {42'000'000u, 45'000'000u, 36'000'000u, 41'000'000u, 8'000'000u}) {
    for (uint32_t rate : {1'000'000u, 800'000u, 500'000u, 250'000u, 125'000u, 100'000u, 50'000u, 10'000u}) {
      uint32_t btr = 0;
      const Status s = BxCanPort::bit_timing(rate, pclk, &btr);
      if (s == Status::kOk) {
        const BtrFields t(btr);
        EXPECT_EQ(pclk, t.prescaler * t.tq_per_bit() * rate) << pclk << " " << rate;
        EXPECT_GE(t.tq_per_bit(), 8u);
        continue;
      }
      EXPECT_EQ(s, Status::kInvalidArgument);
      // Refused only if no prescaler 1..1024 and no 8..25 tq bit give the rate exactly.
      for (uint32_t tq = 8; tq <= 25; ++tq) {
        EXPECT_FALSE(pclk % (tq * rate) == 0 && pclk / (tq * rate) <= 1024) << pclk << " " << rate << " " << tq;
      }
    }
  }
  uint32_t btr = 0;
  EXPECT_EQ(BxCanPort::bit_timing(0, kPclk1, &btr), Status::kInvalidArgument);
  EXPECT_EQ(BxCanPort::bit_timing(2'000'000, kPclk1, &btr), Status::kInvalidArgument);
}

TEST(BxCanPort, InitWithoutAnExactPrescalerTouchesNoRegister) {
  Bench b;
  const uint32_t mcr = b.regs.mcr, btr = b.regs.btr;
  EXPECT_EQ(b.port.init(1'000'000, 41'000'000, BxCanFilter{}), Status::kInvalidArgument);
  EXPECT_EQ(b.regs.mcr, mcr);
  EXPECT_EQ(b.regs.btr, btr);
  EXPECT_EQ(b.model.mode(), BxCanModel::Mode::kSleep);
}

TEST(BxCanPort, InitTimesOutWhenInakNeverComes) {
  struct Counted {
    BxCanModel* model;
    uint32_t polls;
  };
  BxCanRegisters regs{};
  BxCanModel model(regs);
  model.clock_enabled = false;  // the board forgot RCC CAN1EN: everything reads 0
  model.step();
  Counted c{&model, 0};
  BxCanPort port(
      regs, [](void* p) noexcept {
        auto* cc = static_cast<Counted*>(p);
        ++cc->polls;
        cc->model->step();
      },
      &c, kPollLimit);
  EXPECT_EQ(port.init(1'000'000, kPclk1, BxCanFilter{}), Status::kTimeout);
  EXPECT_EQ(c.polls, kPollLimit);  // bounded: gave up after its budget, no hang
  EXPECT_EQ(port.send(frame(1, false, {1})), Status::kIoError);
  CanFrame f;
  EXPECT_FALSE(port.receive(&f));
}

TEST(BxCanPort, InitTimesOutWhenTheBusNeverIdles) {
  Bench b;
  b.model.bus_idle = false;  // no 11 recessive bits: the controller cannot leave init mode
  EXPECT_EQ(b.init(), Status::kTimeout);
  EXPECT_EQ(b.model.mode(), BxCanModel::Mode::kInit);
  EXPECT_EQ(b.send(frame(1, false, {1})), Status::kIoError);
}

TEST(BxCanPort, InitLeavesSleepSetsTheOptionsAndJoinsTheBus) {
  Bench b;
  b.model.mode_change_steps = 50;  // a slow acknowledge is waited for, within the budget
  ASSERT_EQ(b.init(), Status::kOk);
  EXPECT_EQ(b.model.mode(), BxCanModel::Mode::kNormal);
  const uint32_t mcr = b.regs.mcr;
  EXPECT_EQ(mcr & 0x3u, 0u);          // INRQ, SLEEP clear
  EXPECT_NE(mcr & (1u << 6), 0u);     // ABOM
  EXPECT_NE(mcr & (1u << 5), 0u);     // AWUM
  EXPECT_EQ(mcr & (1u << 4), 0u);     // NART clear: retransmit
  EXPECT_NE(mcr & (1u << 2), 0u);     // TXFP: request order
  EXPECT_NE(mcr & (1u << 16), 0u);    // DBF kept from reset
  EXPECT_EQ(b.regs.ier, 0u);          // polling: no interrupt
  EXPECT_EQ(b.regs.fmr & 1u, 0u);     // filters out of init mode: reception on
  EXPECT_EQ(b.regs.fmr >> 8 & 0x3Fu, 14u);  // CAN2SB untouched
  EXPECT_EQ(b.port.state(), CanBusState::kActive);
}

TEST(BxCanPort, StandardAndExtendedFramesAreEncodedByteExactly) {
  Bench b;
  ASSERT_EQ(b.init(), Status::kOk);
  CanFrame std_frame = frame(0x123, false, {0xA1, 0xB2, 0xC3});
  std_frame.data[5] = 0xEE;  // beyond len: must not reach the wire
  ASSERT_EQ(b.send(std_frame), Status::kOk);
  EXPECT_EQ(b.regs.tx[0].tir, 0x2460'0001u);  // STID 0x123 at 31:21, IDE 0, RTR 0, TXRQ
  EXPECT_EQ(b.regs.tx[0].tdtr & 0xFu, 3u);
  EXPECT_EQ(b.regs.tx[0].tdlr, 0x00C3'B2A1u);  // DATA0 in bits 7:0
  EXPECT_EQ(b.regs.tx[0].tdhr, 0u);
  ASSERT_EQ(b.send(frame(0x1ABC'DE12, true, {1, 2, 3, 4, 5, 6, 7, 8})), Status::kOk);
  EXPECT_EQ(b.regs.tx[1].tir, 0xD5E6'F095u);  // EXID at 31:3, IDE, TXRQ
  EXPECT_EQ(b.regs.tx[1].tdtr & 0xFu, 8u);
  EXPECT_EQ(b.regs.tx[1].tdlr, 0x0403'0201u);
  EXPECT_EQ(b.regs.tx[1].tdhr, 0x0807'0605u);
  ASSERT_TRUE(b.model.transmit_one());
  ASSERT_TRUE(b.model.transmit_one());
  ASSERT_EQ(b.model.wire().size(), 2u);
  EXPECT_EQ(b.model.wire()[0].tir, 0x2460'0000u);
  EXPECT_EQ(b.model.wire()[1].tir, 0xD5E6'F094u);
  EXPECT_EQ(b.regs.tsr & kTmeAll, kTmeAll);  // both mailboxes free again
  EXPECT_EQ(b.regs.tx[0].tir & kTxrq, 0u);
}

TEST(BxCanPort, ThreePendingMailboxesGiveNoSpaceUntilOneIsSent) {
  Bench b;
  ASSERT_EQ(b.init(), Status::kOk);
  for (uint8_t i = 0; i < 3; ++i) ASSERT_EQ(b.send(frame(0x10u + i, false, {i})), Status::kOk);
  EXPECT_EQ(b.regs.tsr & kTmeAll, 0u);
  EXPECT_EQ(b.send(frame(0x20, false, {9})), Status::kNoSpace);
  ASSERT_TRUE(b.model.transmit_one());  // mailbox 0 (the oldest request) leaves
  EXPECT_EQ(b.regs.tsr & kTmeAll, kTme0);
  EXPECT_EQ(b.send(frame(0x20, false, {9})), Status::kOk);
  EXPECT_EQ(b.regs.tx[0].tir, (0x20u << 21) | kTxrq);
}

TEST(BxCanPort, FramesLeaveInSendOrderWithEqualIdentifiers) {
  Bench b;
  ASSERT_EQ(b.init(), Status::kOk);
  for (uint8_t i = 0; i < 3; ++i) ASSERT_EQ(b.send(frame(0x55, false, {i})), Status::kOk);
  ASSERT_TRUE(b.model.transmit_one());
  ASSERT_EQ(b.send(frame(0x55, false, {3})), Status::kOk);  // reuses mailbox 0
  while (b.model.transmit_one()) {
  }
  ASSERT_EQ(b.model.wire().size(), 4u);
  // By identifier the reused mailbox 0 would win the tie and jump the queue (0, 3, 1, 2).
  for (uint32_t i = 0; i < 4; ++i) EXPECT_EQ(b.model.wire()[i].tdlr, i);
}

TEST(BxCanPort, BusOffRefusesFramesAndRecoversByItself) {
  Bench b;
  ASSERT_EQ(b.init(), Status::kOk);
  ASSERT_EQ(b.send(frame(0x42, false, {0x42})), Status::kOk);  // pending when the bus fails
  b.model.set_error_counters(256, 0);
  EXPECT_EQ(b.port.state(), CanBusState::kBusOff);
  EXPECT_EQ(b.send(frame(0x43, false, {0x43})), Status::kIoError);
  EXPECT_EQ(b.regs.tx[1].tir & kTxrq, 0u);  // nothing queued
  EXPECT_FALSE(b.model.transmit_one());
  for (uint32_t i = 0; i <= b.model.bus_off_recovery_steps; ++i) b.model.step();  // ABOM
  EXPECT_EQ(b.port.state(), CanBusState::kActive);
  ASSERT_TRUE(b.model.transmit_one());  // the frame pending at bus-off is retransmitted
  EXPECT_EQ(b.model.wire()[0].tdlr, 0x42u);
  EXPECT_EQ(b.send(frame(0x43, false, {0x43})), Status::kOk);
}

TEST(BxCanPort, ErrorPassiveFromEitherCounter) {
  Bench b;
  ASSERT_EQ(b.init(), Status::kOk);
  b.model.set_error_counters(96, 0);  // warning level only
  EXPECT_EQ(b.port.state(), CanBusState::kActive);
  b.model.set_error_counters(128, 0);
  EXPECT_EQ(b.port.state(), CanBusState::kPassive);
  b.model.set_error_counters(0, 128);
  EXPECT_EQ(b.port.state(), CanBusState::kPassive);
  EXPECT_EQ(b.send(frame(1, false, {})), Status::kOk);  // passive still sends
  b.model.set_error_counters(0, 0);
  EXPECT_EQ(b.port.state(), CanBusState::kActive);
}

TEST(BxCanPort, ReceiveDecodesStandardAndExtendedFramesAndReleasesThem) {
  Bench b;
  ASSERT_EQ(b.init(), Status::kOk);
  const CanFrame s = frame(0x7FF, false, {0xDE, 0xAD});
  const CanFrame e = frame(0x1FFF'FFFF, true, {8, 7, 6, 5, 4, 3, 2, 1});
  ASSERT_TRUE(b.model.inject(s));
  ASSERT_TRUE(b.model.inject(e));
  EXPECT_EQ(b.regs.rx[0].rir, 0xFFE0'0000u);  // the model's encoding, as RM0090 lays it out
  CanFrame got;
  got.data[7] = 0x99;  // stale bytes beyond len are cleared
  ASSERT_TRUE(b.receive(&got));
  expect_same(got, s);
  EXPECT_EQ(b.model.fifo0_pending(), 1u);  // released with RFOM0
  ASSERT_TRUE(b.receive(&got));
  expect_same(got, e);
  EXPECT_EQ(b.model.fifo0_pending(), 0u);
  EXPECT_FALSE(b.receive(&got));
  EXPECT_EQ(b.port.rx_overruns(), 0u);
}

TEST(BxCanPort, DlcAboveEightMeansEightBytes) {
  Bench b;
  ASSERT_EQ(b.init(), Status::kOk);
  CanFrame f = frame(0x100, false, {1, 2, 3, 4, 5, 6, 7, 8});
  f.len = 12;  // a classic-CAN node may send DLC 9..15: 8 data bytes
  ASSERT_TRUE(b.model.inject(f));
  CanFrame got;
  ASSERT_TRUE(b.receive(&got));
  EXPECT_EQ(got.len, 8u);
  EXPECT_EQ(got.data[7], 8u);
}

TEST(BxCanPort, TheFilterPassesOnlyMatchingDataFramesOfItsFormat) {
  Bench b;
  BxCanFilter std_filter;
  std_filter.format = BxCanFilter::Format::kStandard;
  std_filter.id = 0x100;
  std_filter.mask = 0x700;
  ASSERT_EQ(b.init(1'000'000, std_filter), Status::kOk);
  EXPECT_TRUE(b.model.inject(frame(0x123, false, {1})));
  EXPECT_FALSE(b.model.inject(frame(0x223, false, {2})));
  EXPECT_FALSE(b.model.inject(frame(0x123, true, {3})));          // extended
  EXPECT_FALSE(b.model.inject(frame(0x123, false, {}), true));    // remote
  CanFrame got;
  ASSERT_TRUE(b.receive(&got));
  EXPECT_EQ(got.id, 0x123u);
  EXPECT_FALSE(b.receive(&got));

  Bench x;
  BxCanFilter ext_filter;
  ext_filter.format = BxCanFilter::Format::kExtended;
  ext_filter.id = 0x18DA'0000;
  ext_filter.mask = 0x1FFF'0000;
  ext_filter.bank = 13;  // CAN1's last bank
  ASSERT_EQ(x.init(500'000, ext_filter), Status::kOk);
  EXPECT_TRUE(x.model.inject(frame(0x18DA'00F1, true, {1})));
  EXPECT_FALSE(x.model.inject(frame(0x18DB'00F1, true, {1})));
  EXPECT_FALSE(x.model.inject(frame(0x0DA, false, {1})));
}

TEST(BxCanPort, BadFiltersAreRefused) {
  Bench b;
  BxCanFilter f;
  f.format = BxCanFilter::Format::kStandard;
  f.id = 0x800;
  EXPECT_EQ(b.init(1'000'000, f), Status::kInvalidArgument);
  f.id = 0x100;
  f.bank = 14;  // CAN2's (FMR.CAN2SB = 14 at reset)
  EXPECT_EQ(b.init(1'000'000, f), Status::kInvalidArgument);
  f.bank = 0;
  f.format = BxCanFilter::Format::kExtended;
  f.mask = 0x2000'0000;
  EXPECT_EQ(b.init(1'000'000, f), Status::kInvalidArgument);
}

TEST(BxCanPort, OverrunsAreCountedAndTheNewestFrameReplacesTheLast) {
  Bench b;
  ASSERT_EQ(b.init(), Status::kOk);
  for (uint8_t i = 1; i <= 4; ++i) ASSERT_TRUE(b.model.inject(frame(i, false, {i})));
  EXPECT_NE(b.regs.rf0r & (1u << 4), 0u);  // FOVR0
  CanFrame got;
  std::vector<uint32_t> ids;
  // Bounded: a driver that never releases the mailbox would return the same frame forever.
  for (int n = 0; n < 8 && b.receive(&got); ++n) ids.push_back(got.id);
  EXPECT_EQ(ids, (std::vector<uint32_t>{1, 2, 4}));  // RFLM = 0: frame 3 was overwritten
  EXPECT_EQ(b.port.rx_overruns(), 1u);
  EXPECT_EQ(b.regs.rf0r & (1u << 4), 0u);  // cleared (rc_w1)
  for (uint8_t i = 1; i <= 5; ++i) ASSERT_TRUE(b.model.inject(frame(i, false, {i})));
  for (int n = 0; n < 8 && b.receive(&got); ++n) {
  }
  EXPECT_EQ(b.port.rx_overruns(), 2u);  // one FOVR0 episode, however many frames it lost
}

TEST(BxCanPort, BadFramesAreRefusedWithoutTouchingAMailbox) {
  Bench b;
  EXPECT_EQ(b.send(frame(1, false, {1})), Status::kIoError);  // not initialised
  ASSERT_EQ(b.init(), Status::kOk);
  CanFrame nine = frame(1, false, {1, 2, 3, 4, 5, 6, 7, 8});
  nine.len = 9;
  EXPECT_EQ(b.send(nine), Status::kInvalidArgument);
  EXPECT_EQ(b.send(frame(0x800, false, {1})), Status::kInvalidArgument);
  EXPECT_EQ(b.send(frame(0x2000'0000, true, {1})), Status::kInvalidArgument);
  EXPECT_EQ(b.send(frame(0x7FF, false, {1})), Status::kOk);  // the widest standard id is fine
  EXPECT_EQ(b.regs.tsr & kTmeAll, kTmeAll & ~kTme0);
}

TEST(BxCanModelSelfCheck, AWriteToAPendingMailboxIsIgnoredAndCounted) {
  BxCanRegisters regs{};
  BxCanModel model(regs);
  regs.tx[0].tdlr = 1u;
  regs.tx[0].tir = (0x10u << 21) | kTxrq;
  model.step();
  regs.tx[0].tdlr = 2u;  // what a driver ignoring TME would do
  model.step();
  EXPECT_EQ(model.busy_mailbox_writes(), 1u);
  EXPECT_EQ(regs.tx[0].tdlr, 1u);
}

}  // namespace
