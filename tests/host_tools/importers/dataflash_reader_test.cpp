// The DataFlash reader on byte-exact files from the test writer (dataflash_writer.hpp):
//   - every field type decodes to the value written, with its scale (c/C/e/E x0.01, L x1e-7);
//   - a card's damage (torn tail, garbage, a type without FMT, a FMT with a wrong length) is
//     skipped and counted, and the messages after it are still read;
//   - a file that is not DataFlash is an error naming the file and the offset.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "host_tools/importers/dataflash_reader.hpp"
#include "tests/host_tools/importers/dataflash_writer.hpp"

namespace rvp::importers::dataflash {
namespace {

using rvp::test::DataflashWriter;

constexpr uint8_t kSeq = 10;  // a small message: TimeUS + a sequence number

DataflashWriter with_seq_type() {
  DataflashWriter w;
  w.define(kSeq, "SEQ", "QI", "TimeUS,N");
  return w;
}

struct Collected {
  std::vector<double> seq;  // N of every SEQ message, in order
  ReadStats stats;
};

Collected read_seq(const std::vector<uint8_t>& bytes) {
  Collected c;
  c.stats = read_dataflash(bytes, "test.bin", [&](const MessageView& m) {
    if (m.name() == "SEQ") c.seq.push_back(m.get("N"));
  });
  return c;
}

std::vector<double> range(int from, int to) {
  std::vector<double> v;
  for (int i = from; i < to; ++i) v.push_back(i);
  return v;
}

TEST(DataflashReader, EveryNumericFieldTypeDecodesToItsValueAndScale) {
  DataflashWriter w;
  const std::string fmt = "bBhHiIqQfdgcCeEL";  // 16 chars, the most a FMT holds
  w.define(20, "NUM", fmt, "b,B,h,H,i,I,q,Q,f,d,g,c,C,e,E,L");
  const std::vector<double> want = {-100, 200, -30000, 60000, -2000000000, 4000000000.0, -5000000000.0, 9000000000.0,
                                    1.5, -2.25e100, 0.375, -123.45, 543.21, -98765.43, 98765.43, -35.3632621};
  w.write(20, std::vector<rvp::test::DfValue>(want.begin(), want.end()));
  std::vector<double> got;
  read_dataflash(w.bytes(), "num.bin", [&](const MessageView& m) {
    if (m.name() != "NUM") return;
    for (size_t i = 0; i < m.field_count(); ++i) got.push_back(m.number(i));
  });
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], std::fabs(want[i]) * 1e-12 + 1e-9) << fmt[i];
}

TEST(DataflashReader, TextArrayAndModeFieldsDecode) {
  DataflashWriter w;
  w.define(21, "TXT", "MnNZa", "M,n,N,Z,a");
  std::vector<int16_t> arr(32);
  for (int i = 0; i < 32; ++i) arr[static_cast<size_t>(i)] = static_cast<int16_t>(i * 1000 - 16000);
  w.write(21, {9, "ab", "PSC_VELXY_P", "ArduCopter V4.5.7", arr});
  bool seen = false;
  read_dataflash(w.bytes(), "txt.bin", [&](const MessageView& m) {
    if (m.name() != "TXT") return;
    seen = true;
    EXPECT_EQ(m.number(0), 9.0);
    EXPECT_EQ(m.text(1), "ab");
    EXPECT_EQ(m.text(2), "PSC_VELXY_P");  // 11 of 16 chars, NUL-padded
    EXPECT_EQ(m.text(3), "ArduCopter V4.5.7");
    EXPECT_EQ(m.array(4), arr);
    EXPECT_TRUE(std::isnan(m.number(4)));
    EXPECT_EQ(m.text(0), "");
  });
  EXPECT_TRUE(seen);
}

TEST(DataflashReader, FlightModeFieldIsItsNumber) {
  DataflashWriter w;
  w.define(21, "MODE", "QMBB", "TimeUS,Mode,ModeNum,Rsn");
  w.write(21, {uint64_t{5}, 6, 6, 2});
  double mode = -1;
  read_dataflash(w.bytes(), "m.bin", [&](const MessageView& m) {
    if (m.name() == "MODE") mode = m.get("Mode");
  });
  EXPECT_EQ(mode, 6.0);
}

TEST(DataflashReader, TornLastMessageIsCountedAndEarlierOnesKept) {
  DataflashWriter w = with_seq_type();
  for (int i = 0; i < 5; ++i) w.write(kSeq, {uint64_t(i), i});
  const size_t before = w.bytes().size();
  w.write(kSeq, {uint64_t{5}, 5});
  w.bytes().resize(before + 7);  // power lost 7 bytes into the last message
  const Collected c = read_seq(w.bytes());
  EXPECT_EQ(c.seq, range(0, 5));
  EXPECT_EQ(c.stats.torn_tail_bytes, 7u);
  EXPECT_EQ(c.stats.garbage_bytes, 0u);
}

TEST(DataflashReader, GarbageBetweenMessagesIsSkippedAndCounted) {
  DataflashWriter w = with_seq_type();
  for (int i = 0; i < 3; ++i) w.write(kSeq, {uint64_t(i), i});
  const uint64_t seq_bytes = DataflashWriter::length_of("QI");
  const uint64_t garbage_at = w.bytes().size();
  // A stale half sector, with a false header of a known type in it that no second header follows.
  std::vector<uint8_t> junk(300, 0xFF);
  junk[100] = 0xA3;
  junk[101] = 0x95;
  junk[102] = kSeq;
  w.raw(junk);
  for (int i = 3; i < 6; ++i) w.write(kSeq, {uint64_t(i), i});
  const Collected c = read_seq(w.bytes());
  // SEQ 2, right before the garbage, may be torn by it (no checksum to tell): skipped with it.
  EXPECT_EQ(c.seq, (std::vector<double>{0, 1, 3, 4, 5}));
  EXPECT_EQ(c.stats.garbage_bytes, 300u + seq_bytes);
  EXPECT_EQ(c.stats.garbage_runs, 1u);
  EXPECT_EQ(c.stats.first_garbage_offset, garbage_at - seq_bytes);
}

// The message right before garbage has a FMT: it is skipped for what follows it, not for its type.
TEST(DataflashReader, AMessageBeforeGarbageIsCountedApartFromUnknownTypes) {
  DataflashWriter w = with_seq_type();
  w.write(kSeq, {uint64_t{0}, 0});
  const uint64_t torn_at = w.bytes().size();
  w.write(kSeq, {uint64_t{1}, 1});
  w.raw(std::vector<uint8_t>(40, 0x00));
  w.write(kSeq, {uint64_t{2}, 2});
  w.write(kSeq, {uint64_t{3}, 3});
  w.raw(std::vector<uint8_t>(40, 0x00));
  w.write(kSeq, {uint64_t{4}, 4});
  const Collected c = read_seq(w.bytes());
  EXPECT_EQ(c.seq, (std::vector<double>{0, 2, 4}));
  EXPECT_EQ(c.stats.unknown_type_headers, 0u);
  EXPECT_EQ(c.stats.messages_before_garbage, 2u);
  EXPECT_EQ(c.stats.first_message_before_garbage_offset, torn_at);
  EXPECT_EQ(c.stats.first_message_before_garbage_name, "SEQ");
}

TEST(DataflashReader, MessageOfATypeWithoutFmtIsSkippedAndCounted) {
  DataflashWriter w = with_seq_type();
  w.write(kSeq, {uint64_t{0}, 0});
  w.raw({0xA3, 0x95, 200, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});  // type 200 was never defined
  w.write(kSeq, {uint64_t{1}, 1});
  const Collected c = read_seq(w.bytes());
  EXPECT_EQ(c.seq, range(0, 2));
  EXPECT_EQ(c.stats.unknown_type_headers, 1u);
  EXPECT_EQ(c.stats.garbage_bytes, 13u);
}

TEST(DataflashReader, MessagesOfAFmtWithAWrongLengthAreSkippedAndCounted) {
  DataflashWriter w = with_seq_type();
  // BAD declares 20 bytes but its format "QI" needs 15: framed by the 20 it says, not decoded.
  w.define(11, "BAD", "QI", "TimeUS,N", 20);
  w.write(kSeq, {uint64_t{0}, 0});
  for (int i = 0; i < 2; ++i) {
    w.raw({0xA3, 0x95, 11});
    w.raw(std::vector<uint8_t>(17, 0x11));
  }
  w.write(kSeq, {uint64_t{1}, 1});
  bool saw_bad = false;
  const ReadStats s = read_dataflash(w.bytes(), "t.bin", [&](const MessageView& m) { saw_bad |= m.name() == "BAD"; });
  EXPECT_FALSE(saw_bad);
  EXPECT_EQ(s.bad_length_messages, 2u);
  EXPECT_EQ(s.garbage_bytes, 0u);
  EXPECT_EQ(read_seq(w.bytes()).seq, range(0, 2));
}

TEST(DataflashReader, CountsMessagesPerType) {
  DataflashWriter w = with_seq_type();
  for (int i = 0; i < 4; ++i) w.write(kSeq, {uint64_t(i), i});
  const ReadStats s = read_seq(w.bytes()).stats;
  EXPECT_EQ(s.per_name.at("SEQ"), 4u);
  EXPECT_EQ(s.per_name.at("FMT"), 2u);  // FMT's own and SEQ's
  EXPECT_EQ(s.messages, 6u);
}

TEST(DataflashReader, NonDataflashFileIsAnErrorWithFileAndOffset) {
  const std::string text = "t_s,t_us,source\n0,0,autopilot\n";
  const std::vector<uint8_t> bytes(text.begin(), text.end());
  try {
    read_seq(bytes);
    FAIL() << "no error";
  } catch (const DataflashError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("test.bin: offset 0:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("74 5f 73"), std::string::npos) << msg;  // what was found: "t_s"
  }
  EXPECT_THROW(read_seq({}), DataflashError);
  EXPECT_THROW(read_dataflash_file("/nonexistent/x.bin", [](const MessageView&) {}), DataflashError);
}

TEST(DataflashReader, LeadingGarbageBeforeTheFirstFmtIsSkipped) {
  DataflashWriter w = with_seq_type();
  w.write(kSeq, {uint64_t{0}, 0});
  std::vector<uint8_t> b(17, 0x00);
  b.insert(b.end(), w.bytes().begin(), w.bytes().end());
  const Collected c = read_seq(b);
  EXPECT_EQ(c.seq, range(0, 1));
  EXPECT_EQ(c.stats.garbage_bytes, 17u);
  EXPECT_EQ(c.stats.first_garbage_offset, 0u);
}

}  // namespace
}  // namespace rvp::importers::dataflash
