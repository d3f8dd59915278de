// Protobuf wire-format primitives over a caller-provided fixed buffer.
//
// Purpose: the one place where bytes of the protobuf wire format are produced on every target
// (DESIGN.md §3). Two sinks share one interface so that record encoders are written once as
// templates and run twice: `SizeCounter` measures (needed because a nested message's length
// prefix must be a minimal varint, exactly as libprotobuf writes it), `Writer` stores.
//
// Limits: a Writer never writes outside [buf, buf + capacity). A primitive that does not fit is
// not written at all (no partial varint), the writer's status becomes kNoSpace and stays so
// (sticky) until reset(); later primitives are ignored. Record encoders (log_encoder.hpp) check
// the whole record's size first and so never leave a partial record behind.
//
// Byte order: little-endian for fixed32/fixed64/float, independent of the host (shifts, not
// memory reinterpretation of integers). Floats are written as their IEEE-754 binary32 bits.
//
// No heap, no exceptions, no OS calls. Not thread-safe: one Writer per context.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hal/status.hpp"

namespace rvp::core::pb {

enum class WireType : uint8_t {
  kVarint = 0,
  kFixed64 = 1,
  kLengthDelimited = 2,
  kFixed32 = 5,
};

// Bytes a value takes as a base-128 varint (1..10).
// Complexity O(1) (at most 9 comparisons) / Allocates no / Callable from any context.
constexpr size_t varint_size(uint64_t v) noexcept {
  size_t n = 1;
  while (v >= 0x80U) {
    v >>= 7U;
    ++n;
  }
  return n;
}

// Zigzag mapping of sint32/sint64: 0,-1,1,-2,... -> 0,1,2,3,...
// Written without right-shifting a negative value (implementation-defined before C++20).
constexpr uint32_t zigzag32(int32_t v) noexcept {
  const uint32_t u = static_cast<uint32_t>(v) << 1U;
  return v < 0 ? ~u : u;
}
constexpr uint64_t zigzag64(int64_t v) noexcept {
  const uint64_t u = static_cast<uint64_t>(v) << 1U;
  return v < 0 ? ~u : u;
}

constexpr uint32_t make_tag(uint32_t field_number, WireType type) noexcept {
  return (field_number << 3U) | static_cast<uint32_t>(type);
}

// IEEE-754 bits of a float (memcpy: the defined way in C++17; compiles to a register move).
inline uint32_t float_bits(float f) noexcept {
  uint32_t u = 0;
  static_assert(sizeof(u) == sizeof(f), "float must be binary32");
  std::memcpy(&u, &f, sizeof(u));
  return u;
}

// Sink that only counts bytes. Never fails.
class SizeCounter {
 public:
  static constexpr bool kCounting = true;

  constexpr size_t size() const noexcept { return size_; }
  constexpr void put_varint(uint64_t v) noexcept { size_ += varint_size(v); }
  constexpr void put_fixed32(uint32_t) noexcept { size_ += 4U; }
  constexpr void put_fixed64(uint64_t) noexcept { size_ += 8U; }
  constexpr void put_bytes(const void*, size_t n) noexcept { size_ += n; }
  constexpr void skip(size_t n) noexcept { size_ += n; }

 private:
  size_t size_ = 0;
};

// Sink that stores bytes into [buf, buf + capacity). Footprint: 3 words + 1 byte.
class Writer {
 public:
  static constexpr bool kCounting = false;

  // `buf` may be null only when `capacity_bytes` is 0. The buffer is borrowed, not owned.
  Writer(uint8_t* buf, size_t capacity_bytes) noexcept : buf_(buf), cap_(capacity_bytes) {}

  size_t size() const noexcept { return len_; }                   // bytes written
  size_t capacity() const noexcept { return cap_; }
  size_t remaining() const noexcept { return cap_ - len_; }
  const uint8_t* data() const noexcept { return buf_; }
  // kOk, or kNoSpace once any primitive did not fit (sticky until reset()).
  [[nodiscard]] Status status() const noexcept { return status_; }
  // Forget everything written; status back to kOk.
  void reset() noexcept {
    len_ = 0;
    status_ = Status::kOk;
  }

  // Primitives. Each writes all of its bytes or none (and then sets kNoSpace).
  // Complexity O(bytes written) / Allocates no / Blocks no / Callable from any context
  // (including an ISR) that owns this Writer.
  void put_varint(uint64_t v) noexcept;
  void put_fixed32(uint32_t v) noexcept;
  void put_fixed64(uint64_t v) noexcept;
  void put_bytes(const void* p, size_t n) noexcept;

 private:
  bool reserve(size_t n) noexcept;

  uint8_t* buf_;
  size_t cap_;
  size_t len_ = 0;
  Status status_ = Status::kOk;
};

}  // namespace rvp::core::pb
