// Holds core/proto's encoder to libprotobuf (host only): for randomised records of every kind,
// our bytes == libprotobuf's SerializeToString of the equal message, in all three forms, and
// libprotobuf parses our bytes back to an equal message (bit-equal floats, -0.0 included).
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "core/proto/log_encoder.hpp"
#include "tests/core/proto/random_records.hpp"
#include "tests/core/proto/to_libprotobuf.hpp"

namespace {

using google::protobuf::util::MessageDifferencer;
namespace cpb = rvp::core::pb;
namespace lp = rvp::proto;
using rvp::Status;
using rvp::test::Rng;

constexpr int kRecordsPerKind = 5000;
constexpr uint64_t kSeed = 0x5EED0F2026ULL;

template <class Record>
std::string ours(const Record& r, cpb::Form form) {
  std::vector<uint8_t> buf(cpb::kMaxFramedRecordBytes);
  cpb::Writer w(buf.data(), buf.size());
  const Status st = cpb::encode(r, w, form);
  EXPECT_EQ(st, Status::kOk);
  return std::string(reinterpret_cast<const char*>(buf.data()), w.size());
}

std::string hex(const std::string& s) {
  static const char* d = "0123456789abcdef";
  std::string out;
  for (unsigned char c : s) {
    out += d[c >> 4U];
    out += d[c & 15U];
  }
  return out;
}

std::string delimited(const google::protobuf::MessageLite& m) {
  std::string out;
  google::protobuf::io::StringOutputStream os(&out);
  google::protobuf::io::CodedOutputStream cos(&os);
  EXPECT_TRUE(google::protobuf::util::SerializeDelimitedToCodedStream(m, &cos));
  cos.Trim();
  return out;
}

// Returns the number of records checked; fails the test on the first few mismatches.
template <class Record>
int check_kind(uint64_t seed) {
  Rng rng(seed);
  int failures = 0;
  for (int i = 0; i < kRecordsPerKind && failures < 5; ++i) {
    Record r;
    rvp::test::random_record(rng, r);
    const auto want_msg = rvp::test::to_pb(r);
    const auto want_log = rvp::test::to_pb_log_record(r);

    const std::string msg = ours(r, cpb::Form::kMessage);
    const std::string log = ours(r, cpb::Form::kLogRecord);
    const std::string framed = ours(r, cpb::Form::kFramed);
    bool good = true;
    good &= msg == want_msg.SerializeAsString();
    good &= log == want_log.SerializeAsString();
    good &= framed == delimited(want_log);
    good &= cpb::encoded_size(r, cpb::Form::kMessage) == want_msg.ByteSizeLong();
    good &= cpb::encoded_size(r, cpb::Form::kLogRecord) == want_log.ByteSizeLong();
    good &= cpb::encoded_size(r, cpb::Form::kFramed) == framed.size();

    // libprotobuf parses our bytes back to an equal message, floats bit-equal.
    std::remove_const_t<decltype(want_msg)> parsed;
    good &= parsed.ParseFromString(msg);
    good &= MessageDifferencer::Equals(parsed, want_msg);
    good &= parsed.SerializeAsString() == msg;
    lp::LogRecord parsed_log;
    good &= parsed_log.ParseFromString(log);
    good &= MessageDifferencer::Equals(parsed_log, want_log);

    if (!good) {
      ++failures;
      ADD_FAILURE() << "record " << i << "\n ours: " << hex(msg)
                    << "\n libprotobuf: " << hex(want_msg.SerializeAsString()) << "\n"
                    << want_msg.DebugString();
    }
  }
  return kRecordsPerKind;
}

TEST(ProtoLibprotobufMatch, RandomBoot) { EXPECT_EQ(check_kind<cpb::BootRecord>(kSeed + 1), kRecordsPerKind); }
TEST(ProtoLibprotobufMatch, RandomState) { EXPECT_EQ(check_kind<cpb::StateRecord>(kSeed + 2), kRecordsPerKind); }
TEST(ProtoLibprotobufMatch, RandomDisturbance) {
  EXPECT_EQ(check_kind<cpb::DisturbanceRecord>(kSeed + 3), kRecordsPerKind);
}
TEST(ProtoLibprotobufMatch, RandomRawSensors) {
  EXPECT_EQ(check_kind<cpb::RawSensorsRecord>(kSeed + 4), kRecordsPerKind);
}
TEST(ProtoLibprotobufMatch, RandomEvent) { EXPECT_EQ(check_kind<cpb::EventRecord>(kSeed + 5), kRecordsPerKind); }
TEST(ProtoLibprotobufMatch, RandomGap) { EXPECT_EQ(check_kind<cpb::GapRecord>(kSeed + 6), kRecordsPerKind); }

// The libprotobuf 3.21 behaviours the encoder relies on, observed directly (so a protobuf
// upgrade that changes them fails here, not silently in a log).
TEST(ProtoLibprotobufMatch, LibprotobufWritesNegativeZeroAndOmitsPositiveZero) {
  lp::Disturbance m;
  m.set_alpha(-0.0F);
  EXPECT_EQ(hex(m.SerializeAsString()), "2500000080");  // field 4 fixed32, bits 0x80000000
  m.set_alpha(0.0F);
  EXPECT_EQ(m.SerializeAsString(), "");

  cpb::DisturbanceRecord r{};
  r.alpha = -0.0F;
  EXPECT_EQ(hex(ours(r, cpb::Form::kMessage)), "120c000000000000000000000000" "1a0c000000000000000000000000" "2500000080");
}

TEST(ProtoLibprotobufMatch, PackedZerosAreWrittenEmptyRepeatedOmitted) {
  lp::State m;
  for (int i = 0; i < 3; ++i) m.add_pos_ned_m(0.0F);
  EXPECT_EQ(hex(m.SerializeAsString()), "120c000000000000000000000000");
  lp::Disturbance d;
  EXPECT_EQ(d.SerializeAsString(), "");  // pred_err empty -> nothing
}

TEST(ProtoLibprotobufMatch, PresentEmptySubMessageIsWritten) {
  lp::LogEvent m;
  m.mutable_arm();
  EXPECT_EQ(hex(m.SerializeAsString()), "2a00");
  cpb::EventRecord r{};
  r.kind = cpb::EventKind::kArm;
  r.arm = cpb::ArmEvent{};
  EXPECT_EQ(hex(ours(r, cpb::Form::kMessage)), "2a00");
  cpb::EventRecord none{};
  none.kind = cpb::EventKind::kNone;
  EXPECT_EQ(ours(none, cpb::Form::kMessage), "");
}

TEST(ProtoLibprotobufMatch, NegativeSint32IsZigzagAndUnknownEnumSurvives) {
  cpb::EventRecord r{};
  r.kind = cpb::EventKind::kMissionItem;
  r.mission_item = cpb::MissionItemEvent{};
  r.mission_item.x = INT32_MIN;
  r.mission_item.y = -1;
  const auto want = rvp::test::to_pb(r);
  EXPECT_EQ(ours(r, cpb::Form::kMessage), want.SerializeAsString());
  EXPECT_EQ(hex(ours(r, cpb::Form::kMessage)), "2208" "40ffffffff0f" "4801");

  cpb::GapRecord g{};
  g.reason = static_cast<cpb::GapReason>(200);  // not in the enum: proto3 keeps it
  lp::Gap parsed;
  ASSERT_TRUE(parsed.ParseFromString(ours(g, cpb::Form::kMessage)));
  EXPECT_EQ(static_cast<int>(parsed.reason()), 200);
}

// A stream of framed records of mixed kinds reads back record by record with libprotobuf's
// delimited reader, as the host log reader will.
TEST(ProtoLibprotobufMatch, FramedStreamParsesWithDelimitedReader) {
  Rng rng(kSeed + 7);
  std::vector<uint8_t> buf(3000U * cpb::kMaxFramedRecordBytes);
  cpb::Writer w(buf.data(), buf.size());
  std::vector<std::string> expected;
  for (int i = 0; i < 3000; ++i) {
    Status st = Status::kOk;
    switch (rng.below(6)) {
#define RVP_CASE(n, T)                                          \
  case n: {                                                     \
    T r;                                                        \
    rvp::test::random_record(rng, r);                           \
    st = cpb::encode(r, w);                                     \
    expected.push_back(rvp::test::to_pb_log_record(r).SerializeAsString()); \
    break;                                                      \
  }
      RVP_CASE(0, cpb::BootRecord)
      RVP_CASE(1, cpb::StateRecord)
      RVP_CASE(2, cpb::DisturbanceRecord)
      RVP_CASE(3, cpb::RawSensorsRecord)
      RVP_CASE(4, cpb::EventRecord)
      default: RVP_CASE(5, cpb::GapRecord)
#undef RVP_CASE
    }
    ASSERT_EQ(st, Status::kOk);
  }
  google::protobuf::io::ArrayInputStream in(buf.data(), static_cast<int>(w.size()));
  size_t n = 0;
  for (;; ++n) {
    lp::LogRecord rec;
    bool clean_eof = false;
    if (!google::protobuf::util::ParseDelimitedFromZeroCopyStream(&rec, &in, &clean_eof)) {
      EXPECT_TRUE(clean_eof) << "record " << n;
      break;
    }
    ASSERT_LT(n, expected.size());
    EXPECT_EQ(rec.SerializeAsString(), expected[n]) << "record " << n;
  }
  EXPECT_EQ(n, expected.size());
}

}  // namespace
