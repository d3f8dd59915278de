// core/proto/wire_writer.hpp + wire_fields.hpp: primitives against hand-computed bytes, and the
// bounded-buffer contract (never a byte past the end, nothing partial, sticky kNoSpace).
// No libprotobuf: runs on the host and on the Cortex-A7 under qemu-arm.
#include "core/proto/wire_writer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

#include "core/proto/fixed_string.hpp"
#include "core/proto/wire_fields.hpp"

namespace {

namespace pb = rvp::core::pb;
using rvp::Status;

std::string hex(const uint8_t* p, size_t n) {
  static const char* d = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < n; ++i) {
    out += d[p[i] >> 4U];
    out += d[p[i] & 15U];
  }
  return out;
}

template <class F>
std::string bytes_of(F f) {
  std::array<uint8_t, 64> buf{};
  pb::Writer w(buf.data(), buf.size());
  f(w);
  EXPECT_EQ(w.status(), Status::kOk);
  pb::SizeCounter c;
  f(c);
  EXPECT_EQ(c.size(), w.size());  // counter and writer agree
  return hex(buf.data(), w.size());
}

TEST(ProtoWireWriter, VarintVectors) {
  struct V {
    uint64_t v;
    const char* hex;
  };
  const V vs[] = {
      {0U, "00"},
      {1U, "01"},
      {127U, "7f"},
      {128U, "8001"},
      {300U, "ac02"},
      {16383U, "ff7f"},
      {16384U, "808001"},
      {0xFFFFFFFFULL, "ffffffff0f"},
      {1ULL << 63U, "80808080808080808001"},
      {~0ULL, "ffffffffffffffffff01"},
  };
  for (const V& v : vs) {
    EXPECT_EQ(bytes_of([&](auto& s) { s.put_varint(v.v); }), v.hex) << v.v;
  }
  for (unsigned bits = 0; bits <= 64U; ++bits) {
    // Largest value with `bits` significant bits needs ceil(bits/7) bytes (at least 1).
    const uint64_t v = bits == 64U ? ~0ULL : (1ULL << bits) - 1U;
    const size_t want = bits == 0U ? 1U : (bits + 6U) / 7U;
    EXPECT_EQ(pb::varint_size(v), want) << bits;
  }
}

TEST(ProtoWireWriter, Zigzag) {
  EXPECT_EQ(pb::zigzag32(0), 0U);
  EXPECT_EQ(pb::zigzag32(-1), 1U);
  EXPECT_EQ(pb::zigzag32(1), 2U);
  EXPECT_EQ(pb::zigzag32(-2), 3U);
  EXPECT_EQ(pb::zigzag32(INT32_MAX), 0xFFFFFFFEU);
  EXPECT_EQ(pb::zigzag32(INT32_MIN), 0xFFFFFFFFU);
  EXPECT_EQ(pb::zigzag64(-1), 1U);
  EXPECT_EQ(pb::zigzag64(INT64_MAX), 0xFFFFFFFFFFFFFFFEULL);
  EXPECT_EQ(pb::zigzag64(INT64_MIN), 0xFFFFFFFFFFFFFFFFULL);
}

TEST(ProtoWireWriter, FixedAreLittleEndian) {
  EXPECT_EQ(bytes_of([](auto& s) { s.put_fixed32(0x12345678U); }), "78563412");
  EXPECT_EQ(bytes_of([](auto& s) { s.put_fixed64(0x0102030405060708ULL); }), "0807060504030201");
}

TEST(ProtoWireWriter, FieldsOmitDefaultsAsProto3) {
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_uint32(s, 1, 0U); }), "");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_uint32(s, 1, 150U); }), "089601");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_bool(s, 2, false); }), "");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_bool(s, 2, true); }), "1001");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_float(s, 3, 0.0F); }), "");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_float(s, 3, -0.0F); }), "1d00000080");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_float(s, 3, 1.0F); }), "1d0000803f");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_fixed64(s, 4, 0U); }), "");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_fixed64(s, 4, 1U); }), "210100000000000000");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_int32(s, 5, -1); }), "28ffffffffffffffffff01");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_sint32(s, 5, -1); }), "2801");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_sint64(s, 5, -2); }), "2803");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_int64(s, 5, -2); }), "28feffffffffffffffff01");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_bytes(s, 6, "", 0U); }), "");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_bytes(s, 6, "hi", 2U); }), "32026869");
  const float v[2] = {1.0F, -2.0F};
  EXPECT_EQ(bytes_of([&](auto& s) { pb::field_packed_floats(s, 7, v, 0U); }), "");
  EXPECT_EQ(bytes_of([&](auto& s) { pb::field_packed_floats(s, 7, v, 2U); }), "3a080000803f000000c0");
  // Field numbers >= 16 take two tag bytes.
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_uint32(s, 16, 1U); }), "800101");
}

struct Inner {
  uint32_t a;
};
constexpr auto kInnerBody = [](auto& s, const Inner& m) { pb::field_uint32(s, 1, m.a); };

TEST(ProtoWireWriter, NestedMessageLengthIsMinimalVarint) {
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_message(s, 3, Inner{0U}, kInnerBody); }), "1a00");
  EXPECT_EQ(bytes_of([](auto& s) { pb::field_message(s, 3, Inner{300U}, kInnerBody); }), "1a0308ac02");
  // A 200-byte body needs a 2-byte length.
  std::array<uint8_t, 256> buf{};
  pb::Writer w(buf.data(), buf.size());
  static const char kBlob[200] = {};
  const auto blob_body = [](auto& s, const char (&b)[200]) { pb::field_bytes(s, 1, b, sizeof(b)); };
  pb::field_message(w, 2, kBlob, blob_body);
  ASSERT_EQ(w.status(), Status::kOk);
  EXPECT_EQ(hex(buf.data(), 5), "12cb010ac8");  // len 203 = cb 01; inner len 200 = c8 01
  EXPECT_EQ(w.size(), 3U + 203U);
}

// A buffer of `cap` bytes followed by a guard; nothing may ever touch the guard.
struct Guarded {
  static constexpr size_t kGuard = 16;
  std::array<uint8_t, 64 + kGuard> mem;
  size_t cap;
  explicit Guarded(size_t c) : cap(c) { mem.fill(0xA5U); }
  bool guard_intact() const {
    for (size_t i = cap; i < mem.size(); ++i) {
      if (mem[i] != 0xA5U) return false;
    }
    return true;
  }
};

TEST(ProtoWireWriter, OverflowWritesNothingAndIsSticky) {
  for (size_t cap = 0; cap < 12; ++cap) {
    Guarded g(cap);
    pb::Writer w(g.mem.data(), cap);
    w.put_varint(~0ULL);  // 10 bytes
    if (cap < 10U) {
      EXPECT_EQ(w.status(), Status::kNoSpace) << cap;
      EXPECT_EQ(w.size(), 0U);
      for (size_t i = 0; i < cap; ++i) EXPECT_EQ(g.mem[i], 0xA5U) << "partial varint, cap " << cap;
      w.put_fixed32(1U);  // would fit, but the writer has failed: ignored
      EXPECT_EQ(w.size(), 0U);
      w.reset();
      EXPECT_EQ(w.status(), Status::kOk);
    } else {
      EXPECT_EQ(w.status(), Status::kOk);
      EXPECT_EQ(w.size(), 10U);
    }
    w.put_fixed64(~0ULL);
    w.put_fixed32(~0U);
    w.put_bytes("abcdef", 6U);
    EXPECT_LE(w.size(), cap);
    EXPECT_TRUE(g.guard_intact()) << cap;
  }
  pb::Writer empty(nullptr, 0);
  empty.put_bytes("", 0U);
  EXPECT_EQ(empty.status(), Status::kOk);
  empty.put_varint(0U);
  EXPECT_EQ(empty.status(), Status::kNoSpace);
}

TEST(ProtoFixedString, AcceptsPrintableAsciiUpToCapacity) {
  pb::FixedString<16> s{};
  EXPECT_EQ(s.assign("ATC_RAT_RLL_P"), Status::kOk);
  EXPECT_EQ(std::string(s.data(), s.size()), "ATC_RAT_RLL_P");
  EXPECT_EQ(s.assign("0123456789ABCDEF"), Status::kOk);  // exactly 16
  EXPECT_EQ(s.size(), 16U);
  EXPECT_EQ(s.assign("0123456789ABCDEFG"), Status::kInvalidArgument);
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(s.assign("tab\there"), Status::kInvalidArgument);
  EXPECT_EQ(s.assign("caf\xc3\xa9"), Status::kInvalidArgument);  // non-ASCII refused
  EXPECT_EQ(s.assign(nullptr), Status::kOk);
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(s.assign(" ~"), Status::kOk);  // both ends of the range
}

}  // namespace
