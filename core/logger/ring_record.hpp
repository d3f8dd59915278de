// RingRecord and GapInfo — what travels through the logger's PriorityRing.
//
// Purpose: a fixed-size (128-byte) slot holding one already-encoded record (opaque bytes, e.g. a
// protobuf LogRecord) plus the metadata the ring and the writer need. The ring never looks inside
// `bytes`, so it does not depend on the record schema (proto/log.proto).
// Kinds: `kind` is a caller-chosen small integer < kRingKindCount (the logger uses
// pb::RecordKind values); it indexes the per-kind drop counters.
// Calling context: plain data, any context. RAM: 128 B per RingRecord, 64 B per GapInfo.
#pragma once
#include <cstdint>
#include <type_traits>

namespace rvp::core {

// Priority lanes, highest priority first. Each lane is its own SPSC ring with its own capacity.
enum class Lane : uint8_t {
  kGap = 0,     // gap records produced by the ring itself (never pushed by callers)
  kEvent = 1,   // discrete events: parameter set, mode, mission item, arm — never dropped in budget
  kState = 2,   // regular low-rate state samples
  kBulk = 3,    // disturbance and raw-sensor samples at the adaptive rate — dropped first
};
inline constexpr uint32_t kLaneCount = 4;

// Per-kind drop counters cover kinds 0 .. kRingKindCount-1.
inline constexpr uint32_t kRingKindCount = 8;

// Why records were dropped; numerically equal to proto GapReason.
enum class GapReason : uint8_t {
  kUnknown = 0,
  kRingFull = 1,
  kStorageStall = 2,
  kCardFull = 3,
  kStorageError = 4,
};

// One gap: `dropped[k]` records of kind k were lost between t_first_us and t_last_us (inclusive;
// times of the first and last lost record). Counts are exact: every record a producer offered and
// that never reached the store is counted in exactly one GapInfo.
struct GapInfo {
  uint64_t t_first_us;
  uint64_t t_last_us;
  uint32_t dropped[kRingKindCount];
  uint32_t dropped_bytes;  // sum of the encoded sizes of the lost records
  uint8_t lanes_mask;      // bit (1 << lane) for every lane that lost a record
  GapReason reason;
  uint8_t reserved[10];

  uint32_t total() const noexcept {
    uint32_t n = 0;
    for (uint32_t d : dropped) {
      n += d;
    }
    return n;
  }
  // Adds one lost record. Complexity O(1). Allocates no. Callable from: any context.
  void add(uint8_t kind, uint64_t t_us, uint32_t size_bytes, Lane lane) noexcept {
    if (total() == 0u) {
      t_first_us = t_us;
    }
    t_last_us = t_us;
    ++dropped[kind];
    dropped_bytes += size_bytes;
    lanes_mask = static_cast<uint8_t>(lanes_mask | (1u << static_cast<uint32_t>(lane)));
  }
};
static_assert(std::is_trivially_copyable_v<GapInfo>);
static_assert(sizeof(GapInfo) == 64, "GapInfo layout");

struct RingRecord {
  static constexpr uint16_t kMaxPayloadBytes = 112;

  uint64_t t_us;       // time the record describes (vehicle clock)
  uint32_t seq;        // acceptance order over all lanes, assigned by the ring (wraps)
  uint16_t size_bytes; // used bytes of `bytes`, <= kMaxPayloadBytes
  uint8_t kind;        // < kRingKindCount
  Lane lane;           // lane the record travelled in; kGap => bytes hold a GapInfo
  uint8_t bytes[kMaxPayloadBytes];
};
static_assert(std::is_trivially_copyable_v<RingRecord>);
static_assert(sizeof(RingRecord) == 128, "RingRecord must stay 128 bytes (two A7 cache lines)");
static_assert(sizeof(GapInfo) <= RingRecord::kMaxPayloadBytes);

}  // namespace rvp::core
