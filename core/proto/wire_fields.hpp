// Proto3 field encoders on top of the wire primitives (wire_writer.hpp), written once for both
// sinks (SizeCounter and Writer).
//
// Each function writes one field exactly as libprotobuf 3.21 serialises a proto3 message:
// - singular scalars equal to their default are omitted: integer 0, bool false, empty string;
//   a float is omitted only when its bits are all zero (+0.0f): -0.0f IS written (libprotobuf
//   compares the raw bits, verified by tests/core/proto/libprotobuf_match_test.cpp);
// - int32/enum values are sign-extended to 64 bits (a negative int32 takes 10 bytes);
// - repeated scalars are packed (proto3 default); an empty repeated field is omitted;
// - a sub-message is written whenever it is present, even if empty (tag + length 0); its length
//   prefix is the minimal varint of its exact size, measured by a SizeCounter pass first.
// Fields must be emitted in increasing field-number order (libprotobuf's order).
//
// Complexity: O(bytes) per field; a nested message at depth d is measured d times.
// Allocates no / Blocks no / Callable from any context that owns the sink.
#pragma once
#include <cstddef>
#include <cstdint>

#include "core/proto/wire_writer.hpp"

namespace rvp::core::pb {

template <class Sink>
inline void put_tag(Sink& s, uint32_t field, WireType type) noexcept {
  s.put_varint(make_tag(field, type));
}

template <class Sink>
inline void field_uint64(Sink& s, uint32_t field, uint64_t v) noexcept {
  if (v != 0U) {
    put_tag(s, field, WireType::kVarint);
    s.put_varint(v);
  }
}

template <class Sink>
inline void field_uint32(Sink& s, uint32_t field, uint32_t v) noexcept {
  field_uint64(s, field, v);
}

// int32 and enum: negative values are sign-extended to 64 bits, as the wire format requires.
template <class Sink>
inline void field_int32(Sink& s, uint32_t field, int32_t v) noexcept {
  field_uint64(s, field, static_cast<uint64_t>(static_cast<int64_t>(v)));
}

template <class Sink>
inline void field_int64(Sink& s, uint32_t field, int64_t v) noexcept {
  field_uint64(s, field, static_cast<uint64_t>(v));
}

template <class Sink>
inline void field_sint32(Sink& s, uint32_t field, int32_t v) noexcept {
  field_uint64(s, field, zigzag32(v));
}

template <class Sink>
inline void field_sint64(Sink& s, uint32_t field, int64_t v) noexcept {
  field_uint64(s, field, zigzag64(v));
}

template <class Sink>
inline void field_bool(Sink& s, uint32_t field, bool v) noexcept {
  if (v) {
    put_tag(s, field, WireType::kVarint);
    s.put_varint(1U);
  }
}

template <class Sink, class Enum>
inline void field_enum(Sink& s, uint32_t field, Enum v) noexcept {
  field_int32(s, field, static_cast<int32_t>(v));
}

template <class Sink>
inline void field_fixed32(Sink& s, uint32_t field, uint32_t v) noexcept {
  if (v != 0U) {
    put_tag(s, field, WireType::kFixed32);
    s.put_fixed32(v);
  }
}

template <class Sink>
inline void field_fixed64(Sink& s, uint32_t field, uint64_t v) noexcept {
  if (v != 0U) {
    put_tag(s, field, WireType::kFixed64);
    s.put_fixed64(v);
  }
}

// Omitted only for +0.0f (all bits zero); -0.0f and every other value are written.
template <class Sink>
inline void field_float(Sink& s, uint32_t field, float v) noexcept {
  field_fixed32(s, field, float_bits(v));
}

// string/bytes; omitted when empty.
template <class Sink>
inline void field_bytes(Sink& s, uint32_t field, const void* p, size_t n) noexcept {
  if (n != 0U) {
    put_tag(s, field, WireType::kLengthDelimited);
    s.put_varint(n);
    s.put_bytes(p, n);
  }
}

// Packed repeated float; omitted when n == 0. Elements are written whatever their value.
template <class Sink>
inline void field_packed_floats(Sink& s, uint32_t field, const float* v, size_t n) noexcept {
  if (n == 0U) {
    return;
  }
  put_tag(s, field, WireType::kLengthDelimited);
  s.put_varint(4U * n);
  for (size_t i = 0; i < n; ++i) {
    s.put_fixed32(float_bits(v[i]));
  }
}

// Size in bytes of a message body written by `emit_body(sink, msg)`.
template <class Msg, class EmitBody>
inline size_t body_size(const Msg& msg, EmitBody emit_body) noexcept {
  SizeCounter c;
  emit_body(c, msg);
  return c.size();
}

// A present sub-message: tag, minimal-varint length, body. When counting, the body is measured
// once; when writing, it is measured and then written.
template <class Sink, class Msg, class EmitBody>
inline void field_message(Sink& s, uint32_t field, const Msg& msg, EmitBody emit_body) noexcept {
  const size_t n = body_size(msg, emit_body);
  put_tag(s, field, WireType::kLengthDelimited);
  s.put_varint(n);
  if constexpr (Sink::kCounting) {
    s.skip(n);
  } else {
    emit_body(s, msg);
  }
}

}  // namespace rvp::core::pb
