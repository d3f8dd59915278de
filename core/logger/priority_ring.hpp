// PriorityRing — the logger's lane-separated ring buffer between the control context and the
// log writer. Discrete events are never dropped within the event budget; lower-priority records
// are dropped when their lane is full, counted per kind, and reported by an in-band gap record.
//
// Calling context: exactly one producer (the 400 Hz control context: timer ISR on the M4,
// SCHED_FIFO thread on Linux) calls try_push() / flush_gap(); exactly one consumer (the writer)
// calls try_pop(). diagnostics() may be called from anywhere (relaxed snapshot).
//
// Lanes (template capacities, each a power of two; see ring_record.hpp for Lane):
//   kGap    kGapCap    gap records made by the ring itself; one pending gap is coalesced in the
//                      producer while the lane is full, so nothing is lost even then.
//   kEvent  kEventCap  discrete events. EVENT BUDGET (the sizing rule): the lane never fills as
//                      long as at most kEventCap events are produced in any interval in which the
//                      writer does not drain. Default 64 = worst-case event rate 40 events/s
//                      (MAVLink mission / parameter upload over a 57.6 kbit/s telemetry link with
//                      per-item handshakes; arming and mode changes are far rarer) x 1 s worst
//                      SD stall (issue 5) + 24 slots of margin for the writer's drain latency.
//                      Beyond the budget an event is dropped and counted (kind counter and
//                      GapInfo.dropped), so a violation is visible in the log, never silent.
//   kState     kStateCap  low-rate state (2 Hz): 8 slots ride out a 4 s stall.
//   kBulk      kBulkCap   disturbance / raw sensors at up to 400 Hz: 16 slots = 40 ms; dropped
//                      first — lane sizing is the priority rule (the producer cannot evict).
//
// Ordering: every accepted record gets a sequence number (producer-private counter) and the
// consumer pops strictly in sequence order across all lanes, so the output is exactly the
// acceptance order. Why this is race-free: the record with sequence n was published (release
// store of its lane's write index) before n+1 was even assigned; when the consumer has popped
// everything below n, record n is at the front of its lane and becomes visible to the consumer's
// acquire load; if it is not visible yet, try_pop() returns false and the consumer retries.
// Within a lane records are FIFO (SpscRing contract).
//
// Gap publication rule: drops accumulate in a producer-private pending GapInfo. The pending gap
// is published into the gap lane (taking the next sequence number) immediately before the first
// record accepted into a lane that had dropped since the last gap, or by flush_gap() once every
// lane that dropped has room again. So one congestion episode gives one gap record, placed in the
// stream where the lost records would have been. Every dropped record is in exactly one gap.
//
// Memory-order contract: each lane is an SpscRing (its contract applies verbatim). Counters in
// Diagnostics are written only by the producer with relaxed load+store (no read-modify-write:
// single writer; plain STR on the M4) and read relaxed: each is monotonic, but a snapshot of
// several counters is not mutually consistent. The pending gap and the sequence counters are
// private to their side. Not guaranteed: a second producer or consumer is undefined behaviour.
//
// RAM: sizeof(PriorityRing<>) with defaults (event 64, state 8, bulk 16, gap 4) = 92 slots of
// 128 B + 4 lane index blocks + producer/consumer state. x86-64 and A7 (64 B padding): 11 776 +
// 4 x 256 + 256 = 13 056 B. M4 (no padding, spsc_ring.hpp): 11 776 + 4 x 24 + 144 = 12 016 B.
// Both pinned below. Complexity of every call O(kLaneCount). Allocates no. Blocks no.
#pragma once
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "core/logger/ring_record.hpp"
#include "core/logger/spsc_ring.hpp"
#include "hal/assert.hpp"

namespace rvp::core {

struct LaneDiagnostics {
  uint32_t capacity;
  uint32_t high_water;  // largest occupancy the consumer saw (lower bound of the true peak)
  uint32_t accepted;    // monotonic
  uint32_t dropped;     // monotonic
};

struct PriorityRingDiagnostics {
  LaneDiagnostics lanes[kLaneCount];         // indexed by Lane
  uint32_t dropped_by_kind[kRingKindCount];  // monotonic, every drop counted here
  uint32_t gaps_published;                   // monotonic
  uint32_t pending_gap_records;              // drops not yet reported by a published gap
};

template <uint32_t kEventCap = 64, uint32_t kStateCap = 8, uint32_t kBulkCap = 16, uint32_t kGapCap = 4>
class PriorityRing {
 public:
  static constexpr uint32_t kGapCapacity = kGapCap;
  static constexpr uint32_t kEventCapacity = kEventCap;
  static constexpr uint32_t kStateCapacity = kStateCap;
  static constexpr uint32_t kBulkCapacity = kBulkCap;

  constexpr PriorityRing() noexcept = default;
  PriorityRing(const PriorityRing&) = delete;
  PriorityRing& operator=(const PriorityRing&) = delete;

  // ---- producer side -------------------------------------------------------------------------

  // Queues one record of `size` bytes (<= RingRecord::kMaxPayloadBytes) into `lane` (not kGap).
  // Returns false if the lane is full: the record is dropped and counted (never blocks, never
  // spins). Publishes the pending gap first when this lane had drops (see rule above).
  // Complexity O(size). Allocates no. Blocks no. Callable from: the producer only.
  bool try_push(Lane lane, uint8_t kind, uint64_t t_us, const uint8_t* bytes, uint16_t size) noexcept {
    RVP_ASSERT(lane != Lane::kGap);
    RVP_ASSERT(kind < kRingKindCount);
    RVP_ASSERT(size <= RingRecord::kMaxPayloadBytes);
    RVP_ASSERT(bytes != nullptr || size == 0u);
    const uint32_t li = static_cast<uint32_t>(lane);
    if (!lane_can_push(lane)) {
      pending_.add(kind, t_us, size, lane);
      bump(pending_count_);
      bump(dropped_[li]);
      bump(dropped_by_kind_[kind]);
      return false;
    }
    if ((pending_.lanes_mask & (1u << li)) != 0u) {
      (void)publish_gap();  // if the gap lane is full the gap stays pending (coalesces)
    }
    const uint32_t seq = producer_seq_;
    const auto fill = [&](RingRecord& r) noexcept {
      r.t_us = t_us;
      r.seq = seq;
      r.size_bytes = size;
      r.kind = kind;
      r.lane = lane;
      if (size != 0u) {
        std::memcpy(r.bytes, bytes, size);
      }
    };
    const bool ok = push_lane(lane, fill);
    RVP_ASSERT(ok);  // lane_can_push() said yes and only this producer fills the lane
    ++producer_seq_;
    bump(accepted_[li]);
    return true;
  }

  // Publishes the pending gap if there is one and every lane that dropped has room again.
  // Returns true when no gap is pending afterwards. Call once per control tick (cheap when idle).
  // Complexity O(kLaneCount). Allocates no. Blocks no. Callable from: the producer only.
  bool flush_gap() noexcept {
    if (pending_.lanes_mask == 0u) {
      return true;
    }
    for (uint32_t li = 1; li < kLaneCount; ++li) {
      if ((pending_.lanes_mask & (1u << li)) != 0u && !lane_can_push(static_cast<Lane>(li))) {
        return false;
      }
    }
    return publish_gap();
  }

  // ---- consumer side -------------------------------------------------------------------------

  // Copies the next record in acceptance order into out; false if it is not visible yet.
  // A record with lane == Lane::kGap carries a GapInfo in its bytes (use gap_of()).
  // Complexity O(kLaneCount). Allocates no. Blocks no. Callable from: the consumer only.
  bool try_pop(RingRecord& out) noexcept {
    if (pop_if_next(gap_, out) || pop_if_next(event_, out) || pop_if_next(state_, out) ||
        pop_if_next(bulk_, out)) {
      ++consumer_seq_;
      return true;
    }
    return false;
  }

  static GapInfo gap_of(const RingRecord& r) noexcept {
    RVP_ASSERT(r.lane == Lane::kGap);
    GapInfo g;
    std::memcpy(&g, r.bytes, sizeof g);
    return g;
  }

  // ---- any context ---------------------------------------------------------------------------

  // Occupancy snapshot of one lane (stale when it returns). Callable from: any context.
  uint32_t lane_size_approx(Lane lane) const noexcept {
    switch (lane) {
      case Lane::kGap: return gap_.size_approx();
      case Lane::kEvent: return event_.size_approx();
      case Lane::kState: return state_.size_approx();
      case Lane::kBulk: return bulk_.size_approx();
    }
    return 0;
  }

  // Relaxed snapshot; each counter monotonic, the set not mutually consistent.
  // Complexity O(kLaneCount + kRingKindCount). Allocates no. Blocks no. Callable from: any.
  PriorityRingDiagnostics diagnostics() const noexcept {
    PriorityRingDiagnostics d{};
    const uint32_t caps[kLaneCount] = {kGapCap, kEventCap, kStateCap, kBulkCap};
    const uint32_t hws[kLaneCount] = {gap_.high_water(), event_.high_water(), state_.high_water(),
                                      bulk_.high_water()};
    for (uint32_t i = 0; i < kLaneCount; ++i) {
      d.lanes[i] = LaneDiagnostics{caps[i], hws[i], accepted_[i].load(std::memory_order_relaxed),
                                   dropped_[i].load(std::memory_order_relaxed)};
    }
    for (uint32_t k = 0; k < kRingKindCount; ++k) {
      d.dropped_by_kind[k] = dropped_by_kind_[k].load(std::memory_order_relaxed);
    }
    d.gaps_published = gaps_published_.load(std::memory_order_relaxed);
    d.pending_gap_records = pending_count_.load(std::memory_order_relaxed);
    return d;
  }

 private:
  static void bump(std::atomic<uint32_t>& c) noexcept {
    c.store(c.load(std::memory_order_relaxed) + 1u, std::memory_order_relaxed);  // single writer
  }

  bool lane_can_push(Lane lane) noexcept {
    switch (lane) {
      case Lane::kGap: return gap_.can_push();
      case Lane::kEvent: return event_.can_push();
      case Lane::kState: return state_.can_push();
      case Lane::kBulk: return bulk_.can_push();
    }
    return false;
  }

  template <class Fill>
  bool push_lane(Lane lane, const Fill& fill) noexcept {
    switch (lane) {
      case Lane::kGap: return gap_.try_push_with(fill);
      case Lane::kEvent: return event_.try_push_with(fill);
      case Lane::kState: return state_.try_push_with(fill);
      case Lane::kBulk: return bulk_.try_push_with(fill);
    }
    return false;
  }

  bool publish_gap() noexcept {
    pending_.reason = GapReason::kRingFull;
    const uint32_t seq = producer_seq_;
    const GapInfo& g = pending_;
    const bool ok = gap_.try_push_with([&](RingRecord& r) noexcept {
      r.t_us = g.t_last_us;
      r.seq = seq;
      r.size_bytes = static_cast<uint16_t>(sizeof(GapInfo));
      r.kind = 0;
      r.lane = Lane::kGap;
      std::memcpy(r.bytes, &g, sizeof g);
    });
    if (ok) {
      ++producer_seq_;
      pending_ = GapInfo{};
      bump(gaps_published_);
      bump(accepted_[0]);
      pending_count_.store(0u, std::memory_order_relaxed);
    }
    return ok;
  }

  template <class Ring>
  bool pop_if_next(Ring& ring, RingRecord& out) noexcept {
    const RingRecord* f = ring.front();
    if (f == nullptr || f->seq != consumer_seq_) {
      return false;
    }
    out = *f;
    ring.pop();
    return true;
  }

  // Lanes (each index word on its own kDestructiveInterferenceBytes block, see SpscRing).
  SpscRing<RingRecord, kGapCap> gap_;
  SpscRing<RingRecord, kEventCap> event_;
  SpscRing<RingRecord, kStateCap> state_;
  SpscRing<RingRecord, kBulkCap> bulk_;

  // Producer-private state and producer-written counters (one line group).
  alignas(kPaddedAlign<GapInfo>) GapInfo pending_{};
  uint32_t producer_seq_{0};
  std::atomic<uint32_t> pending_count_{0};
  std::atomic<uint32_t> gaps_published_{0};
  std::atomic<uint32_t> accepted_[kLaneCount]{};
  std::atomic<uint32_t> dropped_[kLaneCount]{};
  std::atomic<uint32_t> dropped_by_kind_[kRingKindCount]{};

  // Consumer-private.
  alignas(kPaddedAlign<uint32_t>) uint32_t consumer_seq_{0};
};

// Default logger ring: 92 slots of 128 B.
using LoggerRing = PriorityRing<>;
static_assert(sizeof(SpscRing<RingRecord, 64>) == kSpscIndexBytes<RingRecord> + 64 * 128, "SpscRing layout");
static_assert(sizeof(LoggerRing) <= 13312, "LoggerRing RAM budget (13 KiB)");
// M-profile: no padding (spsc_ring.hpp); the logger's 16 KiB M4 budget counts on this figure.
static_assert(kDestructiveInterferenceBytes != 4u || sizeof(LoggerRing) <= 12032, "M4 LoggerRing RAM budget");
static_assert(std::is_trivially_destructible_v<LoggerRing>, "a static ring needs no atexit destructor");

}  // namespace rvp::core
