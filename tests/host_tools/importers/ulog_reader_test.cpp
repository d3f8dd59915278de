// The ULog reader against byte-exact files of tests/host_tools/importers/ulog_writer.hpp:
//   - every basic type, arrays, nested formats and padding decode to the right values and names;
//   - parameters (initial, changed in the data section with the time of the data before them,
//     defaults), info / multi-info, logged strings, dropouts;
//   - a torn last message, a corrupt size field (resync at the sync message), an unknown type and
//     a msg_id never added are skipped and counted, and the messages after them still read;
//   - a file that is not a ULog is refused with the byte offset and what was expected there;
//   - hostile formats (empty nested structs, huge padding in many topics) cost bounded work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "host_tools/importers/ulog_reader.hpp"
#include "tests/host_tools/importers/ulog_writer.hpp"

namespace rvp::importers {
namespace {

using rvp::test::UlogPayload;
using rvp::test::UlogWriter;

double value(const UlogTopic& t, size_t sample, const std::string& column) {
  const int c = t.column(column);
  EXPECT_GE(c, 0) << "no column " << column;
  return c < 0 ? std::nan("") : t.samples.at(sample).values.at(static_cast<size_t>(c));
}

// A log with one topic "pos" (timestamp, x) logged as msg_id 3; `n` samples at 1000 + 100 i us.
UlogWriter pos_log(int n) {
  UlogWriter w(123);
  w.flag_bits();
  w.format("pos:uint64_t timestamp;float x;");
  w.add_logged(0, 3, "pos");
  for (int i = 0; i < n; ++i) w.data(3, UlogPayload().u64(1000u + 100u * static_cast<uint64_t>(i)).f32(static_cast<float>(i)));
  return w;
}

TEST(UlogReader, EveryBasicTypeDecodes) {
  UlogWriter w(42);
  w.flag_bits();
  w.format("all:uint64_t timestamp;int8_t a;uint8_t b;int16_t c;uint16_t d;int32_t e;uint32_t f;"
           "int64_t g;uint64_t h;float i;double j;bool k;char l;");
  w.add_logged(0, 1, "all");
  UlogPayload p;
  p.u64(5000).put<int8_t>(-128).put<uint8_t>(255).put<int16_t>(-32768).put<uint16_t>(65535);
  p.put<int32_t>(-2147483647 - 1).put<uint32_t>(4294967295u).put<int64_t>(-(int64_t{1} << 53));
  p.put<uint64_t>(uint64_t{1} << 52).put<float>(-1.5f).put<double>(3.141592653589793).put<uint8_t>(1).put<char>('Z');
  w.data(1, p);
  const UlogFile f = parse_ulog(w.bytes, "all.ulg");
  EXPECT_EQ(f.version, 1);
  EXPECT_EQ(f.start_us, 42u);
  const UlogTopic* t = f.topic("all");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->samples.size(), 1u);
  EXPECT_EQ(t->samples[0].t_us, 5000u);
  EXPECT_EQ(value(*t, 0, "a"), -128.0);
  EXPECT_EQ(value(*t, 0, "b"), 255.0);
  EXPECT_EQ(value(*t, 0, "c"), -32768.0);
  EXPECT_EQ(value(*t, 0, "d"), 65535.0);
  EXPECT_EQ(value(*t, 0, "e"), -2147483648.0);
  EXPECT_EQ(value(*t, 0, "f"), 4294967295.0);
  EXPECT_EQ(value(*t, 0, "g"), -9007199254740992.0);
  EXPECT_EQ(value(*t, 0, "h"), 4503599627370496.0);
  EXPECT_EQ(value(*t, 0, "i"), -1.5);
  EXPECT_EQ(value(*t, 0, "j"), 3.141592653589793);
  EXPECT_EQ(value(*t, 0, "k"), 1.0);
  EXPECT_EQ(value(*t, 0, "l"), static_cast<double>('Z'));
  EXPECT_EQ(f.stats.data_short + f.stats.data_long, 0u);
}

TEST(UlogReader, ArraysNestedFormatsAndPaddingDecode) {
  UlogWriter w;
  w.flag_bits();
  // The nested type is defined after its user, as the logger may order them.
  w.format("top:uint64_t timestamp;vec3[2] v;uint8_t[3] _padding0;float[4] q;uint8_t n;uint8_t[7] _padding1;");
  w.format("vec3:float x;float y;float z;");
  w.add_logged(0, 7, "top");
  UlogPayload p;
  p.u64(77);
  for (int i = 0; i < 6; ++i) p.f32(10.0f + static_cast<float>(i));
  p.zeros(3);
  for (int i = 0; i < 4; ++i) p.f32(0.5f * static_cast<float>(i));
  p.u8(9).zeros(7);
  w.data(7, p);
  p.bytes.resize(p.bytes.size() - 7);  // PX4 leaves out the trailing padding
  w.data(7, p);
  const UlogFile f = parse_ulog(w.bytes, "nested.ulg");
  const UlogTopic* t = f.topic("top");
  ASSERT_NE(t, nullptr);
  const std::vector<std::string> want = {"timestamp", "v[0].x", "v[0].y", "v[0].z", "v[1].x", "v[1].y", "v[1].z",
                                         "q[0]",      "q[1]",   "q[2]",   "q[3]",   "n"};
  EXPECT_EQ(t->columns, want);
  ASSERT_EQ(t->samples.size(), 2u);
  for (size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(value(*t, s, "v[0].x"), 10.0);
    EXPECT_EQ(value(*t, s, "v[1].z"), 15.0);
    EXPECT_EQ(value(*t, s, "q[3]"), 1.5);
    EXPECT_EQ(value(*t, s, "n"), 9.0);
  }
  EXPECT_EQ(f.stats.data_short, 1u);  // counted, yet every leaf was there
}

TEST(UlogReader, ParametersInfoStringsAndDropouts) {
  UlogWriter w;
  w.flag_bits();
  w.info("char[9] sys_name", "PX4 test!");
  w.info("uint32_t ver_sw_release", std::string("\x01\x02\x00\x00", 4));
  w.multi_info("char[5] perf", "first", false);
  w.multi_info("char[6] perf", " again", true);
  w.param_float("MPC_XY_CRUISE", 5.0f);
  w.param_int("SYS_AUTOSTART", 4001);
  w.default_param_float(1, "MPC_XY_CRUISE", 5.0f);
  w.format("pos:uint64_t timestamp;float x;");
  w.add_logged(0, 3, "pos");
  w.data(3, UlogPayload().u64(2000000).f32(1.0f));
  w.param_float("MPC_XY_CRUISE", 8.0f);
  w.logged_string('6', 2100000, "Takeoff detected");
  w.tagged_string('3', 17, 2200000, "tagged");
  w.dropout(35);
  w.data(3, UlogPayload().u64(2500000).f32(2.0f));
  const UlogFile f = parse_ulog(w.bytes, "params.ulg");
  EXPECT_EQ(f.info.at("sys_name"), "PX4 test!");
  EXPECT_EQ(f.info.at("ver_sw_release"), "513");
  EXPECT_EQ(f.info.at("perf"), "first again");
  EXPECT_EQ(f.initial_params.at("MPC_XY_CRUISE"), 5.0);
  EXPECT_EQ(f.initial_params.at("SYS_AUTOSTART"), 4001.0);
  EXPECT_EQ(f.default_params.at("MPC_XY_CRUISE"), 5.0);
  ASSERT_EQ(f.param_changes.size(), 1u);
  EXPECT_EQ(f.param_changes[0].name, "MPC_XY_CRUISE");
  EXPECT_EQ(f.param_changes[0].value, 8.0);
  EXPECT_EQ(f.param_changes[0].t_us, 2000000u);  // the data before it
  ASSERT_EQ(f.strings.size(), 2u);
  EXPECT_EQ(f.strings[0].text, "Takeoff detected");
  EXPECT_EQ(f.strings[0].tag, -1);
  EXPECT_EQ(f.strings[1].tag, 17);
  EXPECT_EQ(f.strings[1].t_us, 2200000u);
  ASSERT_EQ(f.dropouts.size(), 1u);
  EXPECT_EQ(f.dropouts[0].duration_ms, 35);
  EXPECT_EQ(f.topic("pos")->samples.size(), 2u);
}

TEST(UlogReader, MultiInstancesAndReusedMsgIdsKeepTheirTopics) {
  UlogWriter w;
  w.flag_bits();
  w.format("gps:uint64_t timestamp;float alt;");
  w.add_logged(0, 0, "gps");
  w.add_logged(1, 1, "gps");
  w.data(0, UlogPayload().u64(10).f32(1.0f));
  w.data(1, UlogPayload().u64(11).f32(2.0f));
  w.remove_logged(1);
  w.data(1, UlogPayload().u64(12).f32(3.0f));  // removed: counted, not decoded
  w.add_logged(1, 1, "gps");
  w.data(1, UlogPayload().u64(13).f32(4.0f));
  const UlogFile f = parse_ulog(w.bytes, "multi.ulg");
  ASSERT_EQ(f.topics.size(), 2u);
  EXPECT_EQ(f.topic("gps", 0)->samples.size(), 1u);
  ASSERT_EQ(f.topic("gps", 1)->samples.size(), 2u);
  EXPECT_EQ(value(*f.topic("gps", 1), 1, "alt"), 4.0);
  EXPECT_EQ(f.stats.data_unknown_msg_id, 1u);
}

TEST(UlogReader, OnlyTheRequestedTopicsAreDecoded) {
  UlogWriter w = pos_log(3);
  w.format("other:uint64_t timestamp;float y;");
  w.add_logged(0, 4, "other");
  w.data(4, UlogPayload().u64(5000).f32(1.0f));
  UlogReadOptions opt;
  opt.topics = {"pos"};
  const UlogFile f = parse_ulog(w.bytes, "filter.ulg", opt);
  EXPECT_EQ(f.topic("pos")->samples.size(), 3u);
  EXPECT_TRUE(f.topic("other")->samples.empty());
  EXPECT_EQ(f.topic("other")->messages, 1u);
}

TEST(UlogReader, ATornLastMessageIsDroppedAndTheRestRead) {
  UlogWriter w = pos_log(5);
  w.bytes.resize(w.bytes.size() - 3);
  const UlogFile f = parse_ulog(w.bytes, "torn.ulg");
  EXPECT_EQ(f.topic("pos")->samples.size(), 4u);
  EXPECT_GT(f.stats.truncated_at, 0);
  EXPECT_TRUE(f.stats.resync_offsets.empty());
}

TEST(UlogReader, ACorruptSizeResyncsAtTheNextSyncMessage) {
  UlogWriter w = pos_log(2);
  const size_t bad = w.bytes.size();
  w.data(3, UlogPayload().u64(1200).f32(2.0f));
  w.bytes[bad] = 0xF0;  // size 0x??F0: runs far past the end of the file
  w.bytes[bad + 1] = 0xFF;
  w.sync();
  w.data(3, UlogPayload().u64(1300).f32(3.0f));
  const UlogFile f = parse_ulog(w.bytes, "corrupt.ulg");
  const UlogTopic* t = f.topic("pos");
  ASSERT_EQ(t->samples.size(), 3u);
  EXPECT_EQ(value(*t, 2, "x"), 3.0);
  ASSERT_EQ(f.stats.resync_offsets.size(), 1u);
  EXPECT_EQ(f.stats.resync_offsets[0], bad);
  EXPECT_EQ(f.stats.truncated_at, -1);
}

TEST(UlogReader, ADataMessageFarLongerThanItsFormatIsCorruptNotSwallowing) {
  UlogWriter w = pos_log(2);
  const size_t bad = w.bytes.size();
  w.data(3, UlogPayload().u64(1200).f32(2.0f));
  for (int i = 0; i < 3; ++i) w.data(3, UlogPayload().u64(1250).f32(9.0f));  // would be swallowed
  w.sync();
  w.data(3, UlogPayload().u64(1300).f32(3.0f));
  w.bytes[bad] = 40;  // 40 payload bytes: inside the file, 28 more than pos' 12 + msg_id
  const UlogFile f = parse_ulog(w.bytes, "long.ulg");
  ASSERT_EQ(f.stats.resync_offsets.size(), 1u);
  EXPECT_EQ(f.stats.resync_offsets[0], bad);
  const UlogTopic* t = f.topic("pos");
  ASSERT_EQ(t->samples.size(), 3u);  // the two before, the one after the sync
  EXPECT_EQ(value(*t, 2, "x"), 3.0);
}

TEST(UlogReader, GarbageWithoutASyncIsScannedPastToTheNextPlausibleData) {
  UlogWriter w = pos_log(2);
  const size_t bad = w.bytes.size();
  w.bytes.insert(w.bytes.end(), {0x05, 0x00, 0x01, 1, 2, 3, 4, 5, 'D', 0x44});  // type 0x01: no message type
  w.data(3, UlogPayload().u64(1300).f32(3.0f));
  w.data(3, UlogPayload().u64(1400).f32(4.0f));
  const UlogFile f = parse_ulog(w.bytes, "garbage.ulg");
  const UlogTopic* t = f.topic("pos");
  ASSERT_EQ(t->samples.size(), 4u);
  EXPECT_EQ(value(*t, 2, "x"), 3.0);
  ASSERT_EQ(f.stats.resync_offsets.size(), 1u);
  EXPECT_EQ(f.stats.resync_offsets[0], bad);
  EXPECT_EQ(f.stats.resyncs_by_scan, 1u);
  EXPECT_EQ(f.stats.skipped_bytes, 10u);
  EXPECT_EQ(f.stats.unread_from, -1);
}

TEST(UlogReader, GarbageWithNothingPlausibleAfterLeavesTheRestUnreadAndSaysWhere) {
  UlogWriter w = pos_log(2);
  const size_t bad = w.bytes.size();
  w.bytes.insert(w.bytes.end(), {0x05, 0x00, 0x01, 1, 2, 3, 4, 5});
  w.data(9, UlogPayload().u64(1300).f32(3.0f));  // a msg_id never added: not taken for the stream
  const UlogFile f = parse_ulog(w.bytes, "garbage.ulg");
  EXPECT_EQ(f.topic("pos")->samples.size(), 2u);
  EXPECT_EQ(f.stats.unread_from, static_cast<int64_t>(bad));
}

TEST(UlogReader, AnUnknownMessageTypeIsSkippedAndCounted) {
  UlogWriter w = pos_log(1);
  w.message('X', {1, 2, 3, 4});
  w.message('X', {});
  w.data(3, UlogPayload().u64(1300).f32(3.0f));
  const UlogFile f = parse_ulog(w.bytes, "unknown.ulg");
  EXPECT_EQ(f.topic("pos")->samples.size(), 2u);
  EXPECT_EQ(f.stats.unknown_types.at('X'), 2u);
  EXPECT_EQ(f.stats.messages.at('D'), 2u);
}

TEST(UlogReader, AFileThatIsNoULogIsRefusedWithTheOffset) {
  std::vector<uint8_t> dataflash(64, 0xA3);  // an ArduPilot .bin starts A3 95
  dataflash[1] = 0x95;
  try {
    (void)parse_ulog(dataflash, "flight.bin");
    FAIL() << "no error";
  } catch (const UlogError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("flight.bin: byte offset 0"), std::string::npos) << m;
    EXPECT_NE(m.find("ULog magic"), std::string::npos) << m;
    EXPECT_NE(m.find("a3 95"), std::string::npos) << m;
  }
  try {
    (void)parse_ulog({'U', 'L', 'o', 'g'}, "short.ulg");
    FAIL() << "no error";
  } catch (const UlogError& e) {
    EXPECT_NE(std::string(e.what()).find("16-byte ULog header"), std::string::npos) << e.what();
  }
}

TEST(UlogReader, UnknownIncompatibleFlagsAreRefused) {
  UlogWriter w;
  w.flag_bits(0x00, 0, 0x04);
  try {
    (void)parse_ulog(w.bytes, "future.ulg");
    FAIL() << "no error";
  } catch (const UlogError& e) {
    EXPECT_NE(std::string(e.what()).find("byte offset 27"), std::string::npos) << e.what();
  }
}

// An empty format in an array in an array ("hollow") once made the reader expand 999999 x 999999
// fields: a hang on a 60-byte file (found reading the reader while fuzzing; ulog_fuzz reproduces it).
TEST(UlogReader, ACyclicUnknownOrEmptyNestedFormatIsCountedNotFollowed) {
  UlogWriter w;
  w.flag_bits();
  w.format("loop:uint64_t timestamp;loop inner;");
  w.format("orphan:uint64_t timestamp;missing m;");
  w.format("empty:");
  w.format("mid:empty[999999] e;");
  w.format("hollow:uint64_t timestamp;mid[999999] m;");
  w.add_logged(0, 1, "loop");
  w.add_logged(0, 2, "orphan");
  w.add_logged(0, 3, "hollow");
  w.data(1, UlogPayload().u64(5));
  w.data(2, UlogPayload().u64(6));
  w.data(3, UlogPayload().u64(7));
  const UlogFile f = parse_ulog(w.bytes, "cyclic.ulg");
  EXPECT_EQ(f.stats.bad_formats, 3u);
  EXPECT_EQ(f.topic("loop")->messages, 1u);
  EXPECT_TRUE(f.topic("loop")->samples.empty());
  EXPECT_EQ(f.topic("hollow")->messages, 1u);
  EXPECT_TRUE(f.topic("hollow")->columns.empty());
}

// Every topic added is expanded anew, and a struct of padding only adds no leaf: without a bound
// over the file, a 1 MB file of such topics costs ~10^10 field expansions (a hang). The first
// topics expand as usual; once the file's budget is spent, the rest are counted bad.
TEST(UlogReader, TheFieldsAFileExpandsAreBounded) {
  UlogWriter w;
  w.flag_bits();
  w.format("pad:uint8_t _padding0;");
  w.format("top:uint64_t timestamp;pad[65000] p;");
  for (int i = 0; i < 40; ++i) w.add_logged(static_cast<uint8_t>(i), static_cast<uint16_t>(i), "top");
  const UlogFile f = parse_ulog(w.bytes, "padded.ulg");
  ASSERT_EQ(f.topics.size(), 40u);
  EXPECT_EQ(f.topics.front().columns, std::vector<std::string>{"timestamp"});
  EXPECT_GT(f.stats.bad_formats, 0u);
  EXPECT_LT(f.stats.bad_formats, 40u);
  EXPECT_TRUE(f.topics.back().columns.empty());
}

// A 64 KB file once built 3 GB of column names: 4000 leaves of a 60000-byte field name, expanded
// again for each of 16 instances. A name longer than 255 bytes makes the format unreadable; one of
// 255 bytes still reads.
TEST(UlogReader, AFormatWithANameLongerThan255BytesIsUnreadable) {
  UlogWriter w;
  w.flag_bits();
  w.format("mid:uint8_t x");
  w.format("wide:uint64_t timestamp;mid[4000] " + std::string(60000, 'n'));
  w.format("longtype:uint64_t timestamp;" + std::string(256, 't') + " x");
  w.format(std::string(256, 'T') + ":uint64_t timestamp");
  w.format("edge:uint64_t timestamp;uint8_t " + std::string(255, 'e'));
  for (int m = 0; m < 16; ++m) w.add_logged(static_cast<uint8_t>(m), static_cast<uint16_t>(m), "wide");
  w.add_logged(0, 20, "longtype");
  w.add_logged(0, 21, "edge");
  w.data(0, UlogPayload().u64(1000).zeros(4000));
  w.data(21, UlogPayload().u64(1000).u8(7));
  const UlogFile f = parse_ulog(w.bytes, "names.ulg");
  EXPECT_EQ(f.formats.count("wide"), 0u);
  EXPECT_EQ(f.formats.count("longtype"), 0u);
  EXPECT_EQ(f.formats.size(), 2u);  // mid, edge
  for (const UlogTopic& t : f.topics) {
    EXPECT_EQ(t.columns.empty(), t.name != "edge") << t.name << " " << int(t.multi_id);
  }
  EXPECT_GE(f.stats.bad_formats, 3u);
  ASSERT_NE(f.topic("edge"), nullptr);
  EXPECT_EQ(value(*f.topic("edge"), 0, std::string(255, 'e')), 7.0);
}

// Names of 255 bytes are allowed, so the leaf caps alone would still let a file build 2^20 such
// names (16 nested: 4 KB each). The column names of a file are bounded in all (8 MiB): here each
// instance of "wide" is ~1 MB of names and 64 are logged; the first read, the ones past the budget
// are counted bad and get no columns.
TEST(UlogReader, TheColumnNameBytesOfAFileAreBounded) {
  UlogWriter w;
  w.flag_bits();
  w.format("mid:uint8_t x");
  w.format("wide:uint64_t timestamp;mid[4000] " + std::string(250, 'n'));
  for (int m = 0; m < 64; ++m) w.add_logged(static_cast<uint8_t>(m), static_cast<uint16_t>(m), "wide");
  const UlogFile f = parse_ulog(w.bytes, "budget.ulg");
  ASSERT_EQ(f.topics.size(), 64u);
  size_t name_bytes = 0, max_topic_bytes = 0;
  for (const UlogTopic& t : f.topics) {
    size_t topic_bytes = 0;
    for (const std::string& c : t.columns) topic_bytes += c.size();
    name_bytes += topic_bytes;
    max_topic_bytes = std::max(max_topic_bytes, topic_bytes);
  }
  EXPECT_EQ(f.topics.front().columns.size(), 4001u);
  EXPECT_GT(max_topic_bytes, 1000000u);
  EXPECT_LE(name_bytes, size_t{8} << 20);
  EXPECT_TRUE(f.topics.back().columns.empty());
  EXPECT_GT(f.stats.bad_formats, 0u);
}

// A 5-byte data message of a 4001-leaf topic was stored as 4001 doubles (2400x the file's bytes: a
// 260 KB file took 635 MB). PX4 writes every data message at its format's size less the trailing
// padding: one shorter than that is damage and is counted, not decoded; within the padding's
// slack it still decodes, the missing leaves NaN.
TEST(UlogReader, ADataMessageTruncatedBelowItsFormatIsCountedNotStored) {
  UlogWriter w;
  w.flag_bits();
  w.format("sensor_combined:uint64_t timestamp;float[4000] gyro_rad");
  w.add_logged(0, 0, "sensor_combined");
  UlogPayload full;
  full.u64(1000);
  for (int i = 0; i < 4000; ++i) full.f32(static_cast<float>(i));
  w.data(0, full);
  for (uint64_t i = 0; i < 100; ++i) w.data(0, UlogPayload().u64(2000 + i));
  UlogPayload slack = full;
  slack.bytes.resize(slack.bytes.size() - 4);  // the last float missing: within the 8-byte slack
  w.data(0, slack);
  const UlogFile f = parse_ulog(w.bytes, "short.ulg");
  const UlogTopic* t = f.topic("sensor_combined");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->messages, 102u);
  ASSERT_EQ(t->samples.size(), 2u);
  EXPECT_EQ(f.stats.data_truncated, 100u);
  EXPECT_EQ(f.stats.data_short, 1u);
  EXPECT_EQ(value(*t, 1, "gyro_rad[3998]"), 3998.0);
  EXPECT_TRUE(std::isnan(value(*t, 1, "gyro_rad[3999]")));
  size_t doubles = 0;
  for (const UlogSample& s : t->samples) doubles += s.values.size();
  EXPECT_LE(doubles, w.bytes.size());
}

// 100k add-logged messages of distinct names without formats made 100k topics, each found by a
// scan of all before it (14.6 s for 1.4 MB). They make none now (a topic is looked up by name and
// instance in an index), and a msg_id such a message reuses no longer decodes as its old topic.
TEST(UlogReader, AddLoggedMessagesWithoutAFormatMakeNoTopic) {
  UlogWriter w = pos_log(1);
  for (int i = 0; i < 20000; ++i) w.add_logged(0, static_cast<uint16_t>(10 + i % 500), "t" + std::to_string(i));
  w.add_logged(0, 3, "nothing");                  // msg_id 3 was pos'
  w.data(3, UlogPayload().u64(5000).f32(9.0f));   // no longer pos
  w.add_logged(1, 4, "pos");
  w.data(4, UlogPayload().u64(6000).f32(4.0f));
  const UlogFile f = parse_ulog(w.bytes, "adds.ulg");
  ASSERT_EQ(f.topics.size(), 2u);
  EXPECT_EQ(f.stats.adds_without_format, 20001u);
  EXPECT_EQ(f.topic("pos", 0)->samples.size(), 1u);
  EXPECT_EQ(f.stats.data_unknown_msg_id, 1u);
  EXPECT_EQ(value(*f.topic("pos", 1), 0, "x"), 4.0);
}

}  // namespace
}  // namespace rvp::importers
