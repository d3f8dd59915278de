// A fixed pseudo-random stream of framed log records, packed into 512-byte "sectors" the way the
// storage writer will fill them: encode into the current sector; on kNoSpace hand the sector
// over and retry the record in a fresh one. Shared by tests/cross/encoder_stream.cpp (run on
// x86-64, Cortex-A7 and Cortex-M4F, outputs compared bit for bit) and the host test that decodes
// the same stream with libprotobuf (tests/core/proto/record_stream_test.cpp).
//
// Uses only rvp_core and integer arithmetic; no heap, no libprotobuf.
#pragma once
#include <cstddef>
#include <cstdint>

#include "core/proto/log_encoder.hpp"
#include "tests/core/proto/random_records.hpp"

namespace rvp::test {

inline constexpr size_t kStreamSectorBytes = 512;

struct StreamStats {
  uint32_t records = 0;
  uint32_t per_kind[7] = {};  // indexed by pb::RecordKind
  uint32_t sectors = 0;
  uint64_t bytes = 0;
  bool ok = true;  // false if any record failed to encode even into an empty sector
};

// Calls on_record(kind, record) for each record (in stream order) and on_sector(data, used) for
// each filled sector, the last (partial) one included.
template <class OnRecord, class OnSector>
StreamStats encode_record_stream(uint64_t seed, uint32_t count, OnRecord on_record, OnSector on_sector) {
  namespace pb = rvp::core::pb;
  Rng rng(seed);
  StreamStats st;
  uint8_t sector[kStreamSectorBytes];
  pb::Writer w(sector, sizeof(sector));
  const auto put = [&](const auto& rec) {
    Status s = pb::encode(rec, w);
    if (s == Status::kNoSpace) {
      on_sector(static_cast<const uint8_t*>(sector), w.size());
      st.bytes += w.size();
      ++st.sectors;
      w.reset();
      s = pb::encode(rec, w);
    }
    st.ok = st.ok && s == Status::kOk;
  };
  for (uint32_t i = 0; i < count; ++i) {
    // A vehicle-like mix: mostly disturbance + raw sensors, some states, few events and gaps.
    const uint32_t roll = rng.below(100);
    pb::RecordKind kind;
    if (roll < 1) {
      kind = pb::RecordKind::kBoot;
    } else if (roll < 40) {
      kind = pb::RecordKind::kDisturbance;
    } else if (roll < 75) {
      kind = pb::RecordKind::kRawSensors;
    } else if (roll < 88) {
      kind = pb::RecordKind::kState;
    } else if (roll < 97) {
      kind = pb::RecordKind::kEvent;
    } else {
      kind = pb::RecordKind::kGap;
    }
    switch (kind) {
#define RVP_STREAM_CASE(K, T)  \
  case pb::RecordKind::K: {    \
    T rec;                     \
    random_record(rng, rec);   \
    on_record(kind, rec);      \
    put(rec);                  \
    break;                     \
  }
      RVP_STREAM_CASE(kBoot, pb::BootRecord)
      RVP_STREAM_CASE(kState, pb::StateRecord)
      RVP_STREAM_CASE(kDisturbance, pb::DisturbanceRecord)
      RVP_STREAM_CASE(kRawSensors, pb::RawSensorsRecord)
      RVP_STREAM_CASE(kEvent, pb::EventRecord)
      RVP_STREAM_CASE(kGap, pb::GapRecord)
#undef RVP_STREAM_CASE
      case pb::RecordKind::kNone: break;
    }
    ++st.records;
    ++st.per_kind[static_cast<uint8_t>(kind)];
  }
  on_sector(static_cast<const uint8_t*>(sector), w.size());
  st.bytes += w.size();
  ++st.sectors;
  return st;
}

// FNV-1a 64 over a byte stream (the digest the cross-target program prints).
class Fnv1a64 {
 public:
  void add(const uint8_t* p, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      h_ = (h_ ^ p[i]) * 0x100000001B3ULL;
    }
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xCBF29CE484222325ULL;
};

}  // namespace rvp::test
