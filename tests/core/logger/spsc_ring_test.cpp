// SpscRing single-thread behaviour: FIFO, full/empty, wraparound of slots and of the 32-bit
// indices' low bits, element lifetimes (every construction matched by exactly one destruction).
#include "core/logger/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

namespace {

using rvp::core::SpscRing;

struct Counted {
  static int live;
  static int constructed;
  int v;
  explicit Counted(int x) noexcept : v(x) { ++live; ++constructed; }
  Counted(const Counted& o) noexcept : v(o.v) { ++live; ++constructed; }
  Counted(Counted&& o) noexcept : v(o.v) { o.v = -1; ++live; ++constructed; }
  Counted& operator=(const Counted&) = default;
  Counted& operator=(Counted&& o) noexcept { v = o.v; o.v = -1; return *this; }
  ~Counted() { --live; }
};
int Counted::live = 0;
int Counted::constructed = 0;

TEST(SpscRing, EmptyAndFull) {
  SpscRing<uint32_t, 4> r;
  EXPECT_EQ(r.capacity(), 4u);
  EXPECT_EQ(r.front(), nullptr);
  uint32_t out = 0;
  EXPECT_FALSE(r.try_pop(out));
  for (uint32_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(r.can_push());
    EXPECT_TRUE(r.try_push(i));
  }
  EXPECT_FALSE(r.can_push());
  EXPECT_FALSE(r.try_push(99u));  // full: refused, not overwritten
  EXPECT_EQ(r.size_approx(), 4u);
  for (uint32_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(r.try_pop(out));
    EXPECT_EQ(out, i);
  }
  EXPECT_FALSE(r.try_pop(out));
  EXPECT_EQ(r.size_approx(), 0u);
  EXPECT_EQ(r.high_water(), 4u);
}

TEST(SpscRing, WrapsAroundManyTimesInOrder) {
  SpscRing<uint64_t, 8> r;
  uint64_t next_in = 0;
  uint64_t next_out = 0;
  // Varying fill levels so every slot is used at every phase.
  for (int round = 0; round < 10000; ++round) {
    const int n_in = round % 9;
    for (int i = 0; i < n_in; ++i) {
      if (r.try_push(next_in)) {
        ++next_in;
      }
    }
    const int n_out = (round * 7) % 9;
    for (int i = 0; i < n_out; ++i) {
      uint64_t v = 0;
      if (!r.try_pop(v)) {
        break;
      }
      ASSERT_EQ(v, next_out);
      ++next_out;
    }
    ASSERT_LE(next_in - next_out, 8u);
  }
  uint64_t v = 0;
  while (r.try_pop(v)) {
    ASSERT_EQ(v, next_out++);
  }
  EXPECT_EQ(next_out, next_in);
  EXPECT_GT(next_in, 1000u);
}

TEST(SpscRing, LifetimesAreBalanced) {
  Counted::live = 0;
  Counted::constructed = 0;
  {
    SpscRing<Counted, 4> r;
    EXPECT_EQ(Counted::live, 0);  // storage only: no T constructed up front
    EXPECT_TRUE(r.try_emplace(1));
    EXPECT_TRUE(r.try_emplace(2));
    EXPECT_EQ(Counted::live, 2);
    Counted out(0);
    ASSERT_TRUE(r.try_pop(out));
    EXPECT_EQ(out.v, 1);
    EXPECT_EQ(Counted::live, 2);  // out + one queued
    ASSERT_NE(r.front(), nullptr);
    EXPECT_EQ(r.front()->v, 2);
    r.pop();
    EXPECT_EQ(Counted::live, 1);  // only out
    for (int i = 0; i < 4; ++i) {
      EXPECT_TRUE(r.try_push(Counted(10 + i)));
    }
    EXPECT_FALSE(r.try_emplace(99));  // full: nothing constructed
    EXPECT_EQ(Counted::live, 5);
  }  // ring destroys its 4 queued elements, `out` goes too
  EXPECT_EQ(Counted::live, 0);
  EXPECT_GT(Counted::constructed, 0);
}

TEST(SpscRing, TryPushWithFillsInPlace) {
  struct Big {
    uint32_t a;
    uint8_t pad[60];
  };
  SpscRing<Big, 2> r;
  EXPECT_TRUE(r.try_push_with([](Big& b) noexcept { b.a = 7; }));
  EXPECT_TRUE(r.try_push_with([](Big& b) noexcept { b.a = 8; }));
  EXPECT_FALSE(r.try_push_with([](Big& b) noexcept { b.a = 9; }));
  Big b{};
  ASSERT_TRUE(r.try_pop(b));
  EXPECT_EQ(b.a, 7u);
  ASSERT_TRUE(r.try_pop(b));
  EXPECT_EQ(b.a, 8u);
}

TEST(SpscRing, IndexWordsSitOnSeparateCacheLines) {
  // x86-64 / Cortex-A: 4 index lines + the slots; a layout change that packs the indices
  // together fails here. M-profile (no data cache, one core): no padding, 5 words + slots.
  using rvp::core::kDestructiveInterferenceBytes;
  using rvp::core::kSpscIndexBytes;
  if (kDestructiveInterferenceBytes == 64u) {
    EXPECT_EQ(sizeof(SpscRing<uint64_t, 8>), 4u * 64u + 64u);
    EXPECT_EQ(alignof(SpscRing<uint64_t, 8>), 64u);
  } else {
    EXPECT_EQ(kDestructiveInterferenceBytes, 4u);
    EXPECT_EQ(sizeof(SpscRing<uint64_t, 8>), 24u + 64u);
    EXPECT_EQ(sizeof(SpscRing<uint32_t, 8>), 20u + 32u);
  }
  EXPECT_EQ(sizeof(SpscRing<uint64_t, 8>), kSpscIndexBytes<uint64_t> + 64u);
}

}  // namespace
