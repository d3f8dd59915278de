// PriorityRing single-thread behaviour: lanes, acceptance order across lanes, drops counted per
// kind, gap records coalesced and published at the right place, gap lane overflow coalescing.
#include "core/logger/priority_ring.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using rvp::core::GapInfo;
using rvp::core::GapReason;
using rvp::core::Lane;
using rvp::core::PriorityRing;
using rvp::core::RingRecord;

constexpr uint8_t kEvent = 5;
constexpr uint8_t kState = 2;
constexpr uint8_t kDist = 3;

using Ring = PriorityRing<8, 4, 4, 2>;

bool push(Ring& r, Lane lane, uint8_t kind, uint64_t t, uint16_t size = 10) {
  uint8_t b[RingRecord::kMaxPayloadBytes];
  for (uint16_t i = 0; i < size; ++i) {
    b[i] = static_cast<uint8_t>(t + i);
  }
  return r.try_push(lane, kind, t, b, size);
}

std::vector<RingRecord> drain(Ring& r) {
  std::vector<RingRecord> out;
  RingRecord rec{};
  while (r.try_pop(rec)) {
    out.push_back(rec);
  }
  return out;
}

TEST(PriorityRing, PopsInAcceptanceOrderAcrossLanes) {
  Ring r;
  ASSERT_TRUE(push(r, Lane::kBulk, kDist, 1));
  ASSERT_TRUE(push(r, Lane::kEvent, kEvent, 2));
  ASSERT_TRUE(push(r, Lane::kState, kState, 3));
  ASSERT_TRUE(push(r, Lane::kBulk, kDist, 4, 0));
  ASSERT_TRUE(push(r, Lane::kEvent, kEvent, 5, 112));
  const auto out = drain(r);
  ASSERT_EQ(out.size(), 5u);
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].t_us, i + 1);
    EXPECT_EQ(out[i].seq, i);
  }
  EXPECT_EQ(out[1].lane, Lane::kEvent);
  EXPECT_EQ(out[4].size_bytes, 112u);
  EXPECT_EQ(out[4].bytes[111], static_cast<uint8_t>(5 + 111));
  EXPECT_EQ(out[3].size_bytes, 0u);
}

TEST(PriorityRing, FullLaneDropsAreCountedAndReportedBeforeTheNextAcceptedRecord) {
  Ring r;
  for (uint64_t t = 0; t < 4; ++t) {
    ASSERT_TRUE(push(r, Lane::kBulk, kDist, t));
  }
  EXPECT_FALSE(push(r, Lane::kBulk, kDist, 10, 20));  // dropped
  EXPECT_FALSE(push(r, Lane::kBulk, 4, 11, 30));      // dropped, other kind
  EXPECT_TRUE(push(r, Lane::kEvent, kEvent, 12));     // other lane: accepted, gap stays pending
  auto d = r.diagnostics();
  EXPECT_EQ(d.dropped_by_kind[kDist], 1u);
  EXPECT_EQ(d.dropped_by_kind[4], 1u);
  EXPECT_EQ(d.lanes[static_cast<int>(Lane::kBulk)].dropped, 2u);
  EXPECT_EQ(d.pending_gap_records, 2u);
  EXPECT_EQ(d.gaps_published, 0u);
  EXPECT_FALSE(r.flush_gap());  // bulk lane still full: episode not over

  RingRecord rec{};
  ASSERT_TRUE(r.try_pop(rec));  // bulk t=0 frees one slot
  EXPECT_EQ(rec.t_us, 0u);
  ASSERT_TRUE(push(r, Lane::kBulk, kDist, 13));  // gap first, then this record

  auto out = drain(r);
  ASSERT_EQ(out.size(), 6u);  // bulk 1,2,3, event 12, gap, bulk 13
  EXPECT_EQ(out[3].t_us, 12u);
  ASSERT_EQ(out[4].lane, Lane::kGap);
  const GapInfo g = Ring::gap_of(out[4]);
  EXPECT_EQ(g.t_first_us, 10u);
  EXPECT_EQ(g.t_last_us, 11u);
  EXPECT_EQ(g.dropped[kDist], 1u);
  EXPECT_EQ(g.dropped[4], 1u);
  EXPECT_EQ(g.total(), 2u);
  EXPECT_EQ(g.dropped_bytes, 50u);
  EXPECT_EQ(g.reason, GapReason::kRingFull);
  EXPECT_EQ(g.lanes_mask, 1u << 3);
  EXPECT_EQ(out[5].t_us, 13u);
  d = r.diagnostics();
  EXPECT_EQ(d.gaps_published, 1u);
  EXPECT_EQ(d.pending_gap_records, 0u);
  EXPECT_TRUE(r.flush_gap());
}

TEST(PriorityRing, FlushGapPublishesOnceTheLaneHasRoom) {
  Ring r;
  for (uint64_t t = 0; t < 4; ++t) {
    ASSERT_TRUE(push(r, Lane::kState, kState, t));
  }
  EXPECT_FALSE(push(r, Lane::kState, kState, 4));
  EXPECT_FALSE(r.flush_gap());
  auto out = drain(r);
  EXPECT_EQ(out.size(), 4u);
  EXPECT_TRUE(r.flush_gap());
  out = drain(r);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(Ring::gap_of(out[0]).dropped[kState], 1u);
  EXPECT_EQ(Ring::gap_of(out[0]).t_first_us, 4u);
}

TEST(PriorityRing, FullGapLaneCoalescesWithoutLosingCounts) {
  Ring r;  // gap lane holds 2
  uint64_t t = 0;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(push(r, Lane::kBulk, kDist, t++));
  }
  uint32_t dropped = 0;
  uint32_t max_gaps_queued = 0;
  RingRecord rec{};
  std::vector<RingRecord> all;
  // Each round: one drop, the consumer frees the oldest slot, the next bulk push publishes a gap
  // while older gaps are still queued behind older bulk records -> the gap lane fills up.
  for (int round = 0; round < 8; ++round) {
    if (!push(r, Lane::kBulk, kDist, t++)) {
      ++dropped;
    }
    ASSERT_TRUE(r.try_pop(rec));
    if (rec.lane == Lane::kGap) {
      all.push_back(rec);
    }
    if (!push(r, Lane::kBulk, kDist, t++)) {
      ++dropped;
    }
    max_gaps_queued = std::max(max_gaps_queued, r.lane_size_approx(Lane::kGap));
  }
  EXPECT_EQ(max_gaps_queued, 2u);  // the gap lane really was full at some point
  for (int i = 0; i < 10; ++i) {
    auto out = drain(r);
    all.insert(all.end(), out.begin(), out.end());
    (void)r.flush_gap();
  }
  uint32_t reported = 0;
  uint64_t last_t = 0;
  for (const auto& x : all) {
    if (x.lane == Lane::kGap) {
      const GapInfo g = Ring::gap_of(x);
      EXPECT_LE(last_t, g.t_first_us);  // gaps do not overlap and come in time order
      last_t = g.t_last_us;
      reported += g.total();
    }
  }
  const auto d = r.diagnostics();
  EXPECT_GT(dropped, 4u);
  EXPECT_EQ(d.pending_gap_records, 0u);
  EXPECT_EQ(d.dropped_by_kind[kDist], dropped);
  EXPECT_EQ(reported, dropped);  // every drop reported exactly once
}

TEST(PriorityRing, EventBeyondBudgetIsCountedNotSilent) {
  Ring r;
  for (uint64_t t = 0; t < 8; ++t) {
    ASSERT_TRUE(push(r, Lane::kEvent, kEvent, t));
  }
  EXPECT_FALSE(push(r, Lane::kEvent, kEvent, 8));
  EXPECT_EQ(r.diagnostics().dropped_by_kind[kEvent], 1u);
  (void)drain(r);
  ASSERT_TRUE(push(r, Lane::kEvent, kEvent, 9));
  auto out = drain(r);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(Ring::gap_of(out[0]).dropped[kEvent], 1u);
}

}  // namespace
