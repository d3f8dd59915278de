// Two-thread stress of PriorityRing (run it under the host-tsan preset too).
//
// Producer: full speed, random kinds and sizes, events limited to the event budget (an event is
// only "generated" while the event lane is at most half full — the sizing contract the logger
// relies on). Consumer: random stalls. After both finish, checks:
//  - the output is exactly the acceptance order (global t_us strictly increasing, seq dense);
//  - nothing is reordered within a kind and every payload arrives bit-identical;
//  - no event is dropped;
//  - the gap records partition the producer's ground-truth list of drops exactly: gap j reports
//    the next n_j drops, with matching per-kind counts and first/last t_us.
#include "core/logger/priority_ring.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace {

using rvp::core::GapInfo;
using rvp::core::Lane;
using rvp::core::PriorityRing;
using rvp::core::RingRecord;

constexpr uint8_t kKindEvent = 0;
constexpr uint8_t kKindState = 1;
constexpr uint8_t kKindDist = 2;
constexpr uint8_t kKindRaw = 3;
constexpr int kKinds = 4;

using Ring = PriorityRing<64, 8, 16, 4>;

struct Rng {
  uint64_t s;
  uint32_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return static_cast<uint32_t>(s >> 11);
  }
};

uint8_t pattern(uint8_t kind, uint32_t counter, uint32_t i) {
  return static_cast<uint8_t>((counter * 31u) ^ (i * 7u) ^ (static_cast<uint32_t>(kind) << 5));
}

struct Drop {
  uint8_t kind;
  uint32_t counter;
  uint64_t t_us;
};

struct Received {
  uint8_t kind;
  uint32_t counter;
  uint64_t t_us;
};

TEST(PriorityRingStress, TwoThreadsExactAccounting) {
  constexpr uint32_t kRecords = 400000;
  auto ring = std::make_unique<Ring>();
  std::vector<Drop> drops;
  drops.reserve(kRecords);
  std::vector<Received> received;
  received.reserve(kRecords);
  std::vector<GapInfo> gaps;
  std::atomic<bool> done{false};
  // Progress counter for the producer's drain barrier. Relaxed on purpose: it must not add
  // happens-before edges that could hide a race in the ring from TSan.
  std::atomic<uint32_t> consumed{0};
  uint32_t produced[kKinds] = {};
  bool seq_ok = true;
  bool payload_ok = true;

  std::thread consumer([&] {
    Rng rng{0x9E3779B97F4A7C15ull};
    uint32_t expected_seq = 0;
    RingRecord rec{};
    for (;;) {
      const bool finished = done.load(std::memory_order_acquire);
      bool got = false;
      while (ring->try_pop(rec)) {
        got = true;
        consumed.store(expected_seq + 1u, std::memory_order_relaxed);
        if (rec.seq != expected_seq++) {
          seq_ok = false;
        }
        if (rec.lane == Lane::kGap) {
          gaps.push_back(Ring::gap_of(rec));
          continue;
        }
        uint32_t counter = 0;
        std::memcpy(&counter, rec.bytes, 4);
        for (uint32_t i = 4; i < rec.size_bytes; ++i) {
          if (rec.bytes[i] != pattern(rec.kind, counter, i)) {
            payload_ok = false;
          }
        }
        received.push_back(Received{rec.kind, counter, rec.t_us});
        const uint32_t r = rng.next();
        if ((r & 0x7FFu) == 0u) {  // stall: spin 0..64k iterations
          volatile uint32_t sink = 0;
          for (uint32_t k = 0; k < (rng.next() & 0xFFFFu); ++k) {
            sink = sink + k;
          }
        } else if ((r & 0x7FFu) == 1u) {
          std::this_thread::yield();
        }
      }
      if (finished && !got) {
        break;
      }
    }
  });

  Rng rng{12345};
  uint32_t counters[kKinds] = {};
  uint8_t buf[RingRecord::kMaxPayloadBytes];
  for (uint32_t i = 0; i < kRecords; ++i) {
    const uint32_t r = rng.next();
    uint8_t kind = (r % 16u == 0u) ? kKindState : ((r & 1u) != 0u ? kKindDist : kKindRaw);
    if (r % 32u == 1u && ring->lane_size_approx(Lane::kEvent) < Ring::kEventCapacity / 2u) {
      kind = kKindEvent;
    }
    const Lane lane = kind == kKindEvent ? Lane::kEvent : (kind == kKindState ? Lane::kState : Lane::kBulk);
    const uint32_t counter = counters[kind]++;
    const uint16_t size = static_cast<uint16_t>(4u + (rng.next() % (RingRecord::kMaxPayloadBytes - 3u)));
    std::memcpy(buf, &counter, 4);
    for (uint32_t k = 4; k < size; ++k) {
      buf[k] = pattern(kind, counter, k);
    }
    ++produced[kind];
    if (!ring->try_push(lane, kind, i, buf, size)) {
      drops.push_back(Drop{kind, counter, i});
    }
    if ((i & 63u) == 0u) {
      (void)ring->flush_gap();
    }
    // Every 2048 records wait until the consumer has caught up, so that a consumer starved by
    // the OS scheduler (2 shared cores) still sees traffic; between barriers the producer runs
    // free and the consumer's random stalls cause drop episodes.
    if ((i & 2047u) == 2047u) {
      uint32_t accepted = 0;
      for (const auto& l : ring->diagnostics().lanes) {
        accepted += l.accepted;
      }
      while (consumed.load(std::memory_order_relaxed) < accepted) {
        std::this_thread::yield();
      }
    }
    // Pace the producer a little (a control tick does work between pushes) so that the consumer
    // keeps up most of the time and its stalls create many separate drop episodes.
    volatile uint32_t sink = 0;
    for (uint32_t k = 0; k < (r & 0xFFu); ++k) {
      sink = sink + k;
    }
  }
  while (!ring->flush_gap()) {
    std::this_thread::yield();
  }
  done.store(true, std::memory_order_release);
  consumer.join();

  EXPECT_TRUE(seq_ok);
  EXPECT_TRUE(payload_ok);
  // Acceptance order == production order (t_us = production index).
  for (size_t k = 1; k < received.size(); ++k) {
    ASSERT_LT(received[k - 1].t_us, received[k].t_us) << "reordered at " << k;
  }
  // Per kind: received counters increasing; received + dropped == produced.
  uint32_t got[kKinds] = {};
  uint32_t last[kKinds] = {};
  bool first[kKinds] = {true, true, true, true};
  for (const auto& x : received) {
    if (!first[x.kind]) {
      ASSERT_LT(last[x.kind], x.counter);
    }
    first[x.kind] = false;
    last[x.kind] = x.counter;
    ++got[x.kind];
  }
  uint32_t dropped[kKinds] = {};
  for (const auto& d : drops) {
    ++dropped[d.kind];
  }
  for (int k = 0; k < kKinds; ++k) {
    EXPECT_EQ(got[k] + dropped[k], produced[k]) << "kind " << k;
  }
  EXPECT_EQ(dropped[kKindEvent], 0u) << "an event was dropped";
  EXPECT_GT(produced[kKindEvent], 100u);
  // Enough traffic on both sides for the checks to mean something (holds under TSan, ~10x slower).
  EXPECT_GT(received.size(), 5000u);
  EXPECT_GT(gaps.size(), 10u);
  // The gaps partition the drop list in order.
  size_t di = 0;
  for (size_t gi = 0; gi < gaps.size(); ++gi) {
    const GapInfo& g = gaps[gi];
    const uint32_t n = g.total();
    ASSERT_GT(n, 0u);
    ASSERT_LE(di + n, drops.size()) << "gap " << gi << " reports more drops than happened";
    uint32_t per_kind[rvp::core::kRingKindCount] = {};
    for (size_t k = di; k < di + n; ++k) {
      ++per_kind[drops[k].kind];
    }
    for (uint32_t k = 0; k < rvp::core::kRingKindCount; ++k) {
      ASSERT_EQ(g.dropped[k], per_kind[k]) << "gap " << gi << " kind " << k;
    }
    ASSERT_EQ(g.t_first_us, drops[di].t_us) << "gap " << gi;
    ASSERT_EQ(g.t_last_us, drops[di + n - 1].t_us) << "gap " << gi;
    di += n;
  }
  EXPECT_EQ(di, drops.size()) << "drops not reported by any gap";
  const auto d = ring->diagnostics();
  for (int k = 0; k < kKinds; ++k) {
    EXPECT_EQ(d.dropped_by_kind[k], dropped[k]);
  }
  EXPECT_EQ(d.gaps_published, gaps.size());
  EXPECT_EQ(d.pending_gap_records, 0u);
  std::printf("records %u, dropped %zu, gaps %zu, events %u, bulk high-water %u\n", kRecords,
              drops.size(), gaps.size(), produced[kKindEvent],
              d.lanes[static_cast<int>(Lane::kBulk)].high_water);
}

}  // namespace
