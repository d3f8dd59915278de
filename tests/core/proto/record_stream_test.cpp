// The cross-target encoder stream (record_stream.hpp, printed by tests/cross/encoder_stream.cpp)
// decoded with libprotobuf on the host: every record in the sectors parses back equal to the
// record that was encoded, in order, with nothing left over. Host only. Together with the
// cross-target comparison of the stream digests this shows that the A7 and M4 streams decode to
// equal messages too.
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/core/proto/record_stream.hpp"
#include "tests/core/proto/to_libprotobuf.hpp"

namespace {

TEST(ProtoRecordStream, EverySectorDecodesToTheEncodedRecords) {
  std::vector<std::string> expected;
  std::vector<std::string> sectors;
  const auto on_record = [&](rvp::core::pb::RecordKind, const auto& rec) {
    expected.push_back(rvp::test::to_pb_log_record(rec).SerializeAsString());
  };
  const auto on_sector = [&](const uint8_t* p, size_t n) {
    EXPECT_LE(n, rvp::test::kStreamSectorBytes);
    sectors.emplace_back(reinterpret_cast<const char*>(p), n);
  };
  const rvp::test::StreamStats st =
      rvp::test::encode_record_stream(0xE5C0DE5EEDULL, 20000, on_record, on_sector);
  ASSERT_TRUE(st.ok);
  ASSERT_EQ(st.records, 20000U);
  ASSERT_EQ(sectors.size(), st.sectors);

  // Records never straddle sectors: each sector parses on its own to a whole number of records.
  size_t next = 0;
  uint64_t bytes = 0;
  for (size_t s = 0; s < sectors.size(); ++s) {
    bytes += sectors[s].size();
    google::protobuf::io::ArrayInputStream in(sectors[s].data(), static_cast<int>(sectors[s].size()));
    for (;;) {
      rvp::proto::LogRecord rec;
      bool eof = false;
      if (!google::protobuf::util::ParseDelimitedFromZeroCopyStream(&rec, &in, &eof)) {
        ASSERT_TRUE(eof) << "sector " << s << " has a partial or corrupt record";
        break;
      }
      ASSERT_LT(next, expected.size());
      ASSERT_EQ(rec.SerializeAsString(), expected[next]) << "record " << next << ", sector " << s;
      ++next;
    }
  }
  EXPECT_EQ(next, expected.size());
  EXPECT_EQ(bytes, st.bytes);
  for (size_t s = 0; s + 1 < sectors.size(); ++s) {
    // A sector is handed over only when the next record does not fit.
    EXPECT_GT(sectors[s].size() + rvp::core::pb::kMaxFramedRecordBytes, rvp::test::kStreamSectorBytes);
  }
}

}  // namespace
