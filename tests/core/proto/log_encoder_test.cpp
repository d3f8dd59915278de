// core/proto/log_encoder.hpp without libprotobuf (host and Cortex-A7): worst-case sizes, the
// all-or-nothing kNoSpace contract at every buffer size, argument checks, forms.
#include "core/proto/log_encoder.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <string>

#include "tests/core/proto/random_records.hpp"

namespace {

namespace pb = rvp::core::pb;
using rvp::Status;
using rvp::test::Rng;

template <size_t N>
void full(pb::FixedString<N>& s) {
  char buf[N];
  std::memset(buf, 'x', N);
  ASSERT_EQ(s.assign(buf, N), Status::kOk);
}

// Every field at its largest encoding.
pb::BootRecord max_boot() {
  pb::BootRecord r{};
  r.format_version = ~0U;
  r.vehicle = static_cast<pb::VehicleType>(255);
  full(r.model_id);
  r.model_digest = ~0ULL;
  r.loop_rate_hz = ~0U;
  r.state_rate_hz = 1.0F;
  full(r.firmware_build);
  r.boot_id = ~0ULL;
  r.t_us = ~0ULL;
  return r;
}
pb::StateRecord max_state() {
  pb::StateRecord r{};
  r.t_us = ~0ULL;
  return r;  // vectors are written whatever their values
}
pb::DisturbanceRecord max_disturbance() {
  pb::DisturbanceRecord r{};
  r.t_us = ~0ULL;
  r.alpha = 1.0F;
  r.rate_hz = 400.0F;
  r.pred_err_count = pb::kPredErrCount;
  return r;
}
pb::RawSensorsRecord max_raw() {
  pb::RawSensorsRecord r{};
  r.t_us = ~0ULL;
  r.has_gps = r.has_baro = r.has_mag = r.has_range = true;
  r.gps.fresh = true;
  r.gps.fix = static_cast<pb::GpsFixType>(255);
  r.gps.num_sats = ~0U;
  r.gps.hacc_m = 1.0F;
  r.baro.fresh = true;
  r.baro.alt_m = 1.0F;
  r.mag.fresh = true;
  r.range.fresh = r.range.healthy = true;
  r.range.dist_m = 1.0F;
  return r;
}
// The largest Event kind is MissionItem; the others are checked to be no larger.
pb::EventRecord max_event() {
  pb::EventRecord r{};
  r.t_us = ~0ULL;
  r.kind = pb::EventKind::kMissionItem;
  pb::MissionItemEvent& m = r.mission_item;
  m = pb::MissionItemEvent{};
  m.seq = m.command = m.frame = m.total = ~0U;
  m.param1 = m.param2 = m.param3 = m.param4 = m.z = 1.0F;
  m.x = m.y = INT32_MIN;
  m.started = true;
  return r;
}
pb::GapRecord max_gap() {
  pb::GapRecord r{};
  r.t_first_us = r.t_last_us = ~0ULL;
  r.reason = static_cast<pb::GapReason>(255);
  r.states = r.disturbances = r.raw_sensors = r.events = r.other = r.bytes = ~0U;
  return r;
}

TEST(ProtoLogEncoder, WorstCaseSizesArePinned) {
  EXPECT_EQ(pb::encoded_size(max_boot()), pb::kMaxFramedBootBytes);
  EXPECT_EQ(pb::encoded_size(max_state()), pb::kMaxFramedStateBytes);
  EXPECT_EQ(pb::encoded_size(max_disturbance()), pb::kMaxFramedDisturbanceBytes);
  EXPECT_EQ(pb::encoded_size(max_raw()), pb::kMaxFramedRawSensorsBytes);
  EXPECT_EQ(pb::encoded_size(max_event()), pb::kMaxFramedEventBytes);
  EXPECT_EQ(pb::encoded_size(max_gap()), pb::kMaxFramedGapBytes);

  pb::EventRecord e{};
  e.t_us = ~0ULL;
  e.kind = pb::EventKind::kParamSet;
  full(e.param_set.name);
  e.param_set.old_value = e.param_set.new_value = 1.0F;
  e.param_set.source = static_cast<pb::EventSource>(255);
  EXPECT_LE(pb::encoded_size(e), pb::kMaxFramedEventBytes);
  e.kind = pb::EventKind::kModeChange;
  e.mode_change = pb::ModeChangeEvent{};
  e.mode_change.old_mode = e.mode_change.new_mode = e.mode_change.reason = ~0U;
  full(e.mode_change.new_name);
  e.mode_change.source = static_cast<pb::EventSource>(255);
  EXPECT_LE(pb::encoded_size(e), pb::kMaxFramedEventBytes);
  e.kind = pb::EventKind::kArm;
  e.arm = pb::ArmEvent{};
  e.arm.armed = e.arm.forced = true;
  e.arm.method = ~0U;
  full(e.arm.reason);
  e.arm.source = static_cast<pb::EventSource>(255);
  EXPECT_LE(pb::encoded_size(e), pb::kMaxFramedEventBytes);

  size_t largest = 0;
  for (size_t s : {pb::kMaxFramedBootBytes, pb::kMaxFramedStateBytes, pb::kMaxFramedDisturbanceBytes,
                   pb::kMaxFramedRawSensorsBytes, pb::kMaxFramedEventBytes, pb::kMaxFramedGapBytes}) {
    largest = s > largest ? s : largest;
  }
  EXPECT_EQ(pb::kMaxFramedRecordBytes, largest);
}

TEST(ProtoLogEncoder, FormsNestAsDocumented) {
  const pb::StateRecord r = max_state();
  const size_t msg = pb::encoded_size(r, pb::Form::kMessage);
  const size_t log = pb::encoded_size(r, pb::Form::kLogRecord);
  EXPECT_EQ(log, 1U + pb::varint_size(msg) + msg);           // tag of LogRecord.state + length
  EXPECT_EQ(pb::encoded_size(r), pb::varint_size(log) + log);  // framed
  std::array<uint8_t, pb::kMaxFramedRecordBytes> buf{};
  pb::Writer w(buf.data(), buf.size());
  ASSERT_EQ(pb::encode(r, w), Status::kOk);
  EXPECT_EQ(buf[0], log);
  EXPECT_EQ(buf[1], 0x12U);  // LogRecord field 2 (state), length-delimited
  EXPECT_EQ(buf[2], msg);
}

// For `cap` from 0 to size - 1: kNoSpace, nothing written (buffer pattern untouched), guard
// intact, writer still usable. At cap == size: kOk, the same bytes as with a large buffer.
template <class Record>
void check_all_capacities(const Record& r, pb::Form form) {
  std::array<uint8_t, pb::kMaxFramedRecordBytes> ref{};
  pb::Writer big(ref.data(), ref.size());
  ASSERT_EQ(pb::encode(r, big, form), Status::kOk);
  const size_t n = big.size();
  ASSERT_EQ(n, pb::encoded_size(r, form));
  for (size_t cap = 0; cap <= n; ++cap) {
    std::array<uint8_t, pb::kMaxFramedRecordBytes + 16> mem;
    mem.fill(0xA5U);
    pb::Writer w(mem.data(), cap);
    const Status st = pb::encode(r, w, form);
    if (cap < n) {
      ASSERT_EQ(st, Status::kNoSpace) << cap;
      ASSERT_EQ(w.size(), 0U);
      ASSERT_EQ(w.status(), Status::kOk);  // record-level refusal leaves the writer usable
    } else {
      ASSERT_EQ(st, Status::kOk);
      ASSERT_EQ(w.size(), n);
      ASSERT_EQ(std::memcmp(mem.data(), ref.data(), n), 0);
    }
    for (size_t i = w.size(); i < mem.size(); ++i) {
      ASSERT_EQ(mem[i], 0xA5U) << "byte " << i << " touched, cap " << cap;
    }
  }
}

template <class Record>
void check_kind_capacities(uint64_t seed) {
  Rng rng(seed);
  for (int i = 0; i < 200; ++i) {
    Record r;
    rvp::test::random_record(rng, r);
    for (pb::Form f : {pb::Form::kMessage, pb::Form::kLogRecord, pb::Form::kFramed}) {
      check_all_capacities(r, f);
    }
  }
}

TEST(ProtoLogEncoder, TooSmallBufferIsNoSpaceWithoutOverrun) {
  check_all_capacities(max_boot(), pb::Form::kFramed);
  check_all_capacities(max_raw(), pb::Form::kFramed);
  check_all_capacities(max_event(), pb::Form::kFramed);
  check_kind_capacities<pb::BootRecord>(11);
  check_kind_capacities<pb::StateRecord>(12);
  check_kind_capacities<pb::DisturbanceRecord>(13);
  check_kind_capacities<pb::RawSensorsRecord>(14);
  check_kind_capacities<pb::EventRecord>(15);
  check_kind_capacities<pb::GapRecord>(16);
}

TEST(ProtoLogEncoder, SequentialRecordsFillThenRefuse) {
  std::array<uint8_t, 512> buf{};
  pb::Writer w(buf.data(), buf.size());
  const pb::StateRecord r = max_state();
  const size_t n = pb::encoded_size(r);
  size_t count = 0;
  while (pb::encode(r, w) == Status::kOk) {
    ++count;
  }
  EXPECT_EQ(count, buf.size() / n);
  EXPECT_EQ(w.size(), count * n);
  EXPECT_EQ(w.status(), Status::kOk);
}

TEST(ProtoLogEncoder, FailedWriterAndBadArgumentsAreReported) {
  std::array<uint8_t, 4> small{};
  pb::Writer w(small.data(), small.size());
  w.put_fixed64(1U);  // does not fit: writer fails
  ASSERT_EQ(w.status(), Status::kNoSpace);
  pb::GapRecord g{};
  EXPECT_EQ(pb::encode(g, w), Status::kNoSpace);

  std::array<uint8_t, pb::kMaxFramedRecordBytes> buf{};
  pb::Writer ok(buf.data(), buf.size());
  pb::DisturbanceRecord d{};
  d.pred_err_count = 5;  // neither 0 nor 12
  EXPECT_EQ(pb::encode(d, ok), Status::kInvalidArgument);
  EXPECT_EQ(ok.size(), 0U);
}

}  // namespace
