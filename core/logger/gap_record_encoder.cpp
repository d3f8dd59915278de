#include "core/logger/gap_record_encoder.hpp"

#include "core/proto/log_encoder.hpp"

namespace rvp::core {

pb::GapRecord make_gap_record(const GapInfo& g) noexcept {
  pb::GapRecord r{};
  r.t_first_us = g.t_first_us;
  r.t_last_us = g.t_last_us;
  r.reason = static_cast<pb::GapReason>(g.reason);  // same numbering (ring_record.hpp)
  for (uint32_t k = 0; k < kRingKindCount; ++k) {
    switch (static_cast<pb::RecordKind>(k)) {
      case pb::RecordKind::kState: r.states += g.dropped[k]; break;
      case pb::RecordKind::kDisturbance: r.disturbances += g.dropped[k]; break;
      case pb::RecordKind::kRawSensors: r.raw_sensors += g.dropped[k]; break;
      case pb::RecordKind::kEvent: r.events += g.dropped[k]; break;
      case pb::RecordKind::kNone:
      case pb::RecordKind::kBoot:
      case pb::RecordKind::kGap:
      default: r.other += g.dropped[k]; break;  // kinds >= 7 included
    }
  }
  r.bytes = g.dropped_bytes;
  return r;
}

uint32_t encode_gap_record(const GapInfo& gap, uint8_t* out, uint32_t cap, void* /*ctx*/) noexcept {
  pb::Writer w(out, cap);
  if (pb::encode(make_gap_record(gap), w, pb::Form::kLogRecord) != Status::kOk) {
    return 0;
  }
  return static_cast<uint32_t>(w.size());
}

}  // namespace rvp::core
