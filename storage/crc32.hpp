// CRC-32 used by the log store (storage/SPEC.md §4).
//
// CRC-32/ISO-HDLC (the zlib / Ethernet CRC): width 32, polynomial 0x04C11DB7 (reflected form
// 0xEDB88320), init 0xFFFFFFFF, input and output reflected, xor-out 0xFFFFFFFF,
// check value crc32("123456789") = 0xCBF43926.
// Slicing-by-4 tables (4 KiB .rodata, computed at compile time).
// Pure functions: callable from any context. Allocates no. Blocks no.
#pragma once
#include <cstddef>
#include <cstdint>

namespace rvp::storage {

inline constexpr uint32_t kCrc32Init = 0xFFFFFFFFu;
inline constexpr uint32_t kCrc32XorOut = 0xFFFFFFFFu;
inline constexpr uint32_t kCrc32Check = 0xCBF43926u;

// Feeds `len` bytes into a running (not yet finalised) state; start from kCrc32Init.
// Complexity O(len). Allocates no. Blocks no. Callable from: any context.
uint32_t crc32_update(uint32_t state, const uint8_t* data, size_t len) noexcept;

constexpr uint32_t crc32_final(uint32_t state) noexcept { return state ^ kCrc32XorOut; }

// One-shot CRC of a buffer. Complexity O(len). Allocates no. Blocks no. Callable from: any.
inline uint32_t crc32(const uint8_t* data, size_t len) noexcept {
  return crc32_final(crc32_update(kCrc32Init, data, len));
}

}  // namespace rvp::storage
