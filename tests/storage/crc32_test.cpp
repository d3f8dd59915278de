// CRC-32/ISO-HDLC parameters (storage/SPEC.md §4): check value and incremental use.
#include "storage/crc32.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace {

using namespace rvp::storage;

TEST(Crc32, CheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const uint8_t*>(s), std::strlen(s)), 0xCBF43926u);
  EXPECT_EQ(kCrc32Check, 0xCBF43926u);
}

TEST(Crc32, EmptyAndKnownVectors) {
  EXPECT_EQ(crc32(nullptr, 0), 0x00000000u);
  const uint8_t zero = 0;
  EXPECT_EQ(crc32(&zero, 1), 0xD202EF8Du);
  const char* fox = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(crc32(reinterpret_cast<const uint8_t*>(fox), std::strlen(fox)), 0x414FA339u);
}

TEST(Crc32, IncrementalEqualsOneShot) {
  uint8_t buf[300];
  for (unsigned i = 0; i < sizeof buf; ++i) {
    buf[i] = static_cast<uint8_t>(i * 37u + 11u);
  }
  for (size_t cut = 0; cut <= sizeof buf; cut += 17) {
    uint32_t st = crc32_update(kCrc32Init, buf, cut);
    st = crc32_update(st, buf + cut, sizeof buf - cut);
    EXPECT_EQ(crc32_final(st), crc32(buf, sizeof buf));
  }
}

}  // namespace
