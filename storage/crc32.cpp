#include "storage/crc32.hpp"

#include <array>

namespace rvp::storage {
namespace {

// Slicing-by-4: table[0] is the classic byte table; table[j][i] = CRC of byte i followed by j
// zero bytes. 4 KiB of .rodata; about 3x faster than byte-wise on x86-64, A7 and M4.
using Tables = std::array<std::array<uint32_t, 256>, 4>;

constexpr Tables make_tables() noexcept {
  Tables t{};
  for (uint32_t i = 0; i < 256u; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) {
      c = (c & 1u) != 0u ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    }
    t[0][i] = c;
  }
  for (uint32_t i = 0; i < 256u; ++i) {
    for (size_t j = 1; j < 4; ++j) {
      t[j][i] = (t[j - 1][i] >> 8) ^ t[0][t[j - 1][i] & 0xFFu];
    }
  }
  return t;
}

constexpr Tables kT = make_tables();
static_assert(kT[0][1] == 0x77073096u, "CRC-32 table");

}  // namespace

uint32_t crc32_update(uint32_t state, const uint8_t* data, size_t len) noexcept {
  size_t i = 0;
  for (; i + 4u <= len; i += 4u) {
    // Byte-wise assembly of the word: endian-independent, no unaligned loads.
    const uint32_t w = state ^ (static_cast<uint32_t>(data[i]) | (static_cast<uint32_t>(data[i + 1]) << 8) |
                                (static_cast<uint32_t>(data[i + 2]) << 16) | (static_cast<uint32_t>(data[i + 3]) << 24));
    state = kT[3][w & 0xFFu] ^ kT[2][(w >> 8) & 0xFFu] ^ kT[1][(w >> 16) & 0xFFu] ^ kT[0][w >> 24];
  }
  for (; i < len; ++i) {
    state = kT[0][(state ^ data[i]) & 0xFFu] ^ (state >> 8);
  }
  return state;
}

}  // namespace rvp::storage
