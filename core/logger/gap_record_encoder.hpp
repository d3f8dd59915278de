// encode_gap_record: a core::GapInfo (ring or writer gap accounting) as a proto Gap LogRecord.
//
// Signature matches storage::GapEncodeFn, so composition roots pass it to LogWriter:
//   storage::LogWriter<LoggerRing> writer(ring, store, clock, &core::encode_gap_record, nullptr);
// Mapping: dropped[kState] -> states, [kDisturbance] -> disturbances, [kRawSensors] ->
// raw_sensors, [kEvent] -> events, every other kind (Boot, ...) -> other; bytes = dropped_bytes.
// Form: pb::Form::kLogRecord (the store adds the length prefix; storage/SPEC.md §1).
// Returns the encoded length, 0 if it does not fit in `cap`.
// Complexity O(1). Allocates no. Callable from any context.
#pragma once
#include <cstdint>

#include "core/logger/ring_record.hpp"
#include "core/proto/log_records.hpp"

namespace rvp::core {

pb::GapRecord make_gap_record(const GapInfo& g) noexcept;
uint32_t encode_gap_record(const GapInfo& gap, uint8_t* out, uint32_t cap, void* ctx) noexcept;

}  // namespace rvp::core
