// Cross-target proof for the log encoder: encodes a fixed pseudo-random stream of framed log
// records (tests/core/proto/record_stream.hpp) and prints, per 512-byte sector group and for the
// whole stream, FNV-1a 64 digests of the bytes plus counts. Built for x86-64, Cortex-A7 and
// Cortex-M4F; the ctest encoder_stream_cross compares the three outputs bit for bit. The host
// test proto_record_stream_test decodes the same stream with libprotobuf.
//
// Usage: encoder_stream [--hex]   (--hex also dumps every sector, for debugging a divergence)
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "tests/core/proto/record_stream.hpp"

namespace {

constexpr uint64_t kSeed = 0xE5C0DE5EEDULL;
constexpr uint32_t kRecords = 20000;
constexpr uint32_t kSectorsPerLine = 64;

// newlib-nano's printf (M4) has no %ll conversions: print 64-bit values as two 32-bit halves.
void print_hex64(uint64_t v) {
  std::printf("%08lx%08lx", static_cast<unsigned long>(v >> 32U),
              static_cast<unsigned long>(v & 0xFFFFFFFFU));
}

}  // namespace

int main(int argc, char** argv) {
  const bool dump_hex = argc > 1 && std::strcmp(argv[1], "--hex") == 0;
  rvp::test::Fnv1a64 all;
  rvp::test::Fnv1a64 group;
  uint32_t sector_index = 0;
  const auto on_record = [](rvp::core::pb::RecordKind, const auto&) {};
  const auto on_sector = [&](const uint8_t* p, size_t n) {
    all.add(p, n);
    group.add(p, n);
    if (dump_hex) {
      std::printf("sector %lu:", static_cast<unsigned long>(sector_index));
      for (size_t i = 0; i < n; ++i) {
        std::printf(" %02x", static_cast<unsigned>(p[i]));
      }
      std::printf("\n");
    }
    ++sector_index;
    if (sector_index % kSectorsPerLine == 0U) {
      std::printf("sectors %5lu..%5lu fnv1a64 ", static_cast<unsigned long>(sector_index - kSectorsPerLine),
                  static_cast<unsigned long>(sector_index - 1U));
      print_hex64(group.value());
      std::printf("\n");
      group = rvp::test::Fnv1a64{};
    }
  };
  const rvp::test::StreamStats st =
      rvp::test::encode_record_stream(kSeed, kRecords, on_record, on_sector);
  std::printf("records %lu boot %lu state %lu disturbance %lu raw_sensors %lu event %lu gap %lu\n",
              static_cast<unsigned long>(st.records), static_cast<unsigned long>(st.per_kind[1]),
              static_cast<unsigned long>(st.per_kind[2]), static_cast<unsigned long>(st.per_kind[3]),
              static_cast<unsigned long>(st.per_kind[4]), static_cast<unsigned long>(st.per_kind[5]),
              static_cast<unsigned long>(st.per_kind[6]));
  // bytes < 2^32 for this stream (about 1.3 MB).
  std::printf("digest stream sectors %lu bytes %lu fnv1a64 ", static_cast<unsigned long>(st.sectors),
              static_cast<unsigned long>(st.bytes));
  print_hex64(all.value());
  std::printf(" encode %s\n", st.ok ? "ok" : "FAILED");
  return st.ok ? 0 : 1;
}
