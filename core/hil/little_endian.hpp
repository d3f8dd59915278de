// Little-endian field access for the HIL stream formats (host_tools/fieldsim/SPEC.md): explicit
// byte order, no alignment requirement, floats as their IEEE-754 binary32 bits.
// Complexity O(1). Allocates no. Callable from any context.
#pragma once
#include <cstdint>
#include <cstring>

namespace rvp::core::hil {

inline uint16_t get_u16(const uint8_t* p) noexcept {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
inline uint32_t get_u32(const uint8_t* p) noexcept {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
inline uint64_t get_u64(const uint8_t* p) noexcept {
  return static_cast<uint64_t>(get_u32(p)) | (static_cast<uint64_t>(get_u32(p + 4)) << 32);
}
inline float get_f32(const uint8_t* p) noexcept {
  const uint32_t u = get_u32(p);
  float v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}
inline void put_u16(uint8_t* p, uint16_t v) noexcept {
  p[0] = static_cast<uint8_t>(v & 0xFFu);
  p[1] = static_cast<uint8_t>(v >> 8);
}
inline void put_u32(uint8_t* p, uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>((v >> (8 * i)) & 0xFFu);
}
inline void put_u64(uint8_t* p, uint64_t v) noexcept {
  put_u32(p, static_cast<uint32_t>(v & 0xFFFFFFFFu));
  put_u32(p + 4, static_cast<uint32_t>(v >> 32));
}
inline void put_f32(uint8_t* p, float v) noexcept {
  uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  put_u32(p, u);
}

}  // namespace rvp::core::hil
