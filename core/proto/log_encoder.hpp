// Log-record encoder: log_records.hpp structs -> protobuf bytes of proto/log.proto.
//
// The bytes equal libprotobuf 3.21's SerializeToString of the equal message (held to that by
// tests/core/proto/libprotobuf_match_test.cpp) and are the same on every target. Three forms:
//   kMessage    the bare message (e.g. rvp.proto.State);
//   kLogRecord  a rvp.proto.LogRecord with that message as its `record` member;
//   kFramed     varint(length of the LogRecord) then the LogRecord: one element of a log stream
//               (proto/SPEC.md "Framing"; the same as libprotobuf's delimited format).
//
// Atomic: encode() first measures the record; if it does not fit in w.remaining() it returns
// kNoSpace and writes nothing (the writer is left unchanged and usable), so a caller filling a
// sector can flush and retry. If the writer is already failed (status() != kOk) encode() returns
// that status. Limits: the worst-case sizes below (enum values up to 255, every field at its
// largest varint, full strings, every optional part present).
//
// Complexity O(record size) (about 2x for the measuring pass, 3x inside Event sub-messages) /
// Allocates no / Blocks no / Callable from any context that owns the Writer, ISR included.
#pragma once
#include <cstddef>
#include <cstdint>

#include "core/proto/log_records.hpp"
#include "core/proto/wire_writer.hpp"

namespace rvp::core::pb {

enum class Form : uint8_t { kMessage, kLogRecord, kFramed };

// Worst-case kFramed sizes in bytes (pinned by log_encoder_test against a maximal record).
inline constexpr size_t kMaxFramedBootBytes = 140;
inline constexpr size_t kMaxFramedStateBytes = 70;
inline constexpr size_t kMaxFramedDisturbanceBytes = 102;
inline constexpr size_t kMaxFramedRawSensorsBytes = 126;
inline constexpr size_t kMaxFramedEventBytes = 79;
inline constexpr size_t kMaxFramedGapBytes = 64;
// Largest framed record of any kind: size a record scratch buffer with this.
inline constexpr size_t kMaxFramedRecordBytes = kMaxFramedBootBytes;

// Bytes encode() would write. Complexity O(record size) / Allocates no / Callable from any context.
size_t encoded_size(const BootRecord& r, Form form = Form::kFramed) noexcept;
size_t encoded_size(const StateRecord& r, Form form = Form::kFramed) noexcept;
size_t encoded_size(const DisturbanceRecord& r, Form form = Form::kFramed) noexcept;
size_t encoded_size(const RawSensorsRecord& r, Form form = Form::kFramed) noexcept;
size_t encoded_size(const EventRecord& r, Form form = Form::kFramed) noexcept;
size_t encoded_size(const GapRecord& r, Form form = Form::kFramed) noexcept;

// Appends the record to `w`. kOk, or kNoSpace with nothing written (see above).
// DisturbanceRecord with pred_err_count not in {0, kPredErrCount} -> kInvalidArgument (and
// encoded_size() measures it as if the count were 0).
[[nodiscard]] Status encode(const BootRecord& r, Writer& w, Form form = Form::kFramed) noexcept;
[[nodiscard]] Status encode(const StateRecord& r, Writer& w, Form form = Form::kFramed) noexcept;
[[nodiscard]] Status encode(const DisturbanceRecord& r, Writer& w,
                            Form form = Form::kFramed) noexcept;
[[nodiscard]] Status encode(const RawSensorsRecord& r, Writer& w,
                            Form form = Form::kFramed) noexcept;
[[nodiscard]] Status encode(const EventRecord& r, Writer& w, Form form = Form::kFramed) noexcept;
[[nodiscard]] Status encode(const GapRecord& r, Writer& w, Form form = Form::kFramed) noexcept;

}  // namespace rvp::core::pb
