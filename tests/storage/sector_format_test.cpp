// Decodes the hex vector copied from storage/SPEC.md §6, and checks that the store writes exactly
// those bytes. If this test changes, SPEC.md changes with it (and possibly the format version).
#include "storage/sector_format.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "storage/log_reader.hpp"
#include "storage/log_store.hpp"
#include "storage/ram_block_device.hpp"

namespace {

using namespace rvp;
using namespace rvp::storage;

// storage/SPEC.md §6, verbatim (first 48 bytes of sector 0; bytes 48..511 are 0xFF).
const char* const kSpecVector =
    "52 56 50 53 01 18 00 00 00 00 00 00 00 00 00 00\n"
    "01 00 00 00 4a 14 2f c3 02 68 69 03 52 56 50 00\n"
    "02 00 fc d5 97 c3 ff ff ff ff ff ff ff ff ff ff\n";

std::vector<uint8_t> spec_sector() {
  std::vector<uint8_t> s(kSectorBytes, 0xFF);
  size_t n = 0;
  for (const char* p = kSpecVector; *p != '\0';) {
    if (*p == ' ' || *p == '\n') {
      ++p;
      continue;
    }
    s[n++] = static_cast<uint8_t>(std::stoul(std::string(p, 2), nullptr, 16));
    p += 2;
  }
  EXPECT_EQ(n, 48u);
  return s;
}

TEST(SectorFormat, DecodesTheSpecVector) {
  const auto s = spec_sector();
  SectorHeader h{};
  ASSERT_TRUE(parse_header(s.data(), &h));
  EXPECT_EQ(h.seq, 0u);
  EXPECT_EQ(h.boot_id, 1u);
  const SectorInfo info = parse_sector(s.data());
  ASSERT_TRUE(info.header_valid);
  EXPECT_EQ(info.committed_records, 2u);
  EXPECT_EQ(info.committed_end, 24u + 3u + 4u + 7u);
  // Through the reader, from a medium holding the vector in sector 0.
  std::vector<uint8_t> img(4 * kSectorBytes, 0xFF);
  std::memcpy(img.data(), s.data(), kSectorBytes);
  RamBlockDevice dev(img.data(), 4, 1);
  LogReader r(dev);
  ASSERT_EQ(r.open(), Status::kOk);
  RecordView v{};
  ASSERT_EQ(r.next(&v), Status::kOk);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(v.data), v.len), "hi");
  ASSERT_EQ(r.next(&v), Status::kOk);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(v.data), v.len), "RVP");
  EXPECT_EQ(r.next(&v), Status::kNotFound);
}

TEST(SectorFormat, StoreWritesTheSpecVector) {
  std::vector<uint8_t> img(4 * kSectorBytes, 0x00);
  RamBlockDevice dev(img.data(), 4, 1);
  StaticLogStore<1> store(dev, LogStoreConfig{});
  ASSERT_EQ(store.mount(), Status::kOk);
  const uint8_t a[] = {'h', 'i'};
  const uint8_t b[] = {'R', 'V', 'P'};
  ASSERT_EQ(store.append(a, 2), Status::kOk);
  ASSERT_EQ(store.append(b, 3), Status::kOk);
  ASSERT_EQ(store.sync(), Status::kOk);
  EXPECT_EQ(std::vector<uint8_t>(img.begin(), img.begin() + kSectorBytes), spec_sector());
}

TEST(SectorFormat, EveryCorruptionOfTheVectorIsRejectedOrHarmless) {
  // Flip each bit of the used bytes: either the header is rejected or no record is committed;
  // a corrupted record is never returned.
  const auto good = spec_sector();
  for (size_t byte = 0; byte < 38; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      auto s = good;
      s[byte] = static_cast<uint8_t>(s[byte] ^ (1u << bit));
      const SectorInfo info = parse_sector(s.data());
      EXPECT_TRUE(!info.header_valid || info.committed_records == 0u) << "byte " << byte << " bit " << bit;
    }
  }
}

TEST(SectorFormat, RejectsNonCanonicalAndOversizedLengths) {
  std::vector<uint8_t> s(kSectorBytes, 0xFF);
  format_sector(s.data(), SectorHeader{5, 2});
  SectorHeader h{};
  ASSERT_TRUE(parse_header(s.data(), &h));
  EXPECT_EQ(h.seq, 5u);
  s[24] = 0x85;  // 2-byte varint with a zero high byte: non-canonical
  s[25] = 0x00;
  EXPECT_EQ(parse_sector(s.data()).committed_records, 0u);
  s[24] = 0xE0;  // 480 > kMaxRecordBytes
  s[25] = 0x03;
  EXPECT_EQ(parse_sector(s.data()).committed_records, 0u);
  s[5] = 25;  // header size field
  EXPECT_FALSE(parse_header(s.data(), &h));
}

}  // namespace
