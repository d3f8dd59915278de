// On-medium sector format of the log store, version 1 (storage/SPEC.md is normative; this
// header implements it). Little-endian throughout.
//
//   sector = header (24 B) | items ... | padding (0xFF)
//   item   = record  : varint length L (1..kMaxRecordBytes, 1 or 2 bytes, canonical) | L bytes
//          | commit  : 0x00 | u16 record_count | u32 crc32(sector[0 .. this item + 3))
// A sector's committed records are the records before its last valid commit item. Records never
// span sectors. Header bytes never change once a sector is first written, so a torn rewrite of a
// partly filled sector cannot damage the records committed in it earlier.
//
// Pure functions on caller buffers: callable from any context. Allocates no. Blocks no.
#pragma once
#include <cstdint>

#include "hal/block_device.hpp"

namespace rvp::storage {

inline constexpr uint32_t kSectorBytes = hal::BlockDevice::kSectorBytes;
inline constexpr uint32_t kSectorMagic = 0x53505652u;  // bytes 'R' 'V' 'P' 'S'
inline constexpr uint8_t kFormatVersion = 1;
inline constexpr uint32_t kHeaderBytes = 24;
inline constexpr uint32_t kCommitBytes = 7;
inline constexpr uint8_t kCommitTag = 0x00;
inline constexpr uint8_t kPadByte = 0xFF;
// Largest record: header + 2-byte varint + record + one commit item fill a sector exactly.
inline constexpr uint32_t kMaxRecordBytes = kSectorBytes - kHeaderBytes - 2u - kCommitBytes;  // 479
static_assert(kMaxRecordBytes == 479);

struct SectorHeader {
  uint64_t seq;      // position in the log; physical sector = seq % sector_count
  uint32_t boot_id;  // boot that wrote the sector (1, 2, ... ; incremented by every mount)
};

// What parse_sector() found.
struct SectorInfo {
  bool header_valid;         // magic, version, header size and header CRC all good
  SectorHeader header;
  uint16_t committed_records;  // records before the last valid commit item
  uint16_t committed_end;      // byte offset just past that commit item (kHeaderBytes if none)
  // Every byte after committed_end is padding: nothing was written there that no commit covers.
  // False after a write cut by power loss (expected in a power-up's last sector) or damage.
  bool tail_clean;
};

inline void put_u16(uint8_t* p, uint16_t v) noexcept {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
inline void put_u32(uint8_t* p, uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) {
    p[i] = static_cast<uint8_t>(v >> (8 * i));
  }
}
inline void put_u64(uint8_t* p, uint64_t v) noexcept {
  for (int i = 0; i < 8; ++i) {
    p[i] = static_cast<uint8_t>(v >> (8 * i));
  }
}
inline uint16_t get_u16(const uint8_t* p) noexcept {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
inline uint32_t get_u32(const uint8_t* p) noexcept {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) {
    v = (v << 8) | p[i];
  }
  return v;
}
inline uint64_t get_u64(const uint8_t* p) noexcept {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) {
    v = (v << 8) | p[i];
  }
  return v;
}

// Writes a fresh sector: header, then padding. Complexity O(512).
void format_sector(uint8_t* sector, const SectorHeader& h) noexcept;

// Validates the header and finds the committed records. Complexity O(512).
SectorInfo parse_sector(const uint8_t* sector) noexcept;

// Header only (magic, version, CRC). Complexity O(kHeaderBytes).
bool parse_header(const uint8_t* sector, SectorHeader* out) noexcept;

// Decodes the item at `offset` (which must be < committed_end of a parsed sector) as a record:
// sets *data_offset and *len and returns the offset of the next item; a commit item gives
// *len = 0. Callers iterate from kHeaderBytes to committed_end.
uint32_t next_item(const uint8_t* sector, uint32_t offset, uint32_t* data_offset, uint32_t* len) noexcept;

// Bytes a record of `len` bytes occupies in a sector (varint + payload).
constexpr uint32_t record_item_bytes(uint32_t len) noexcept { return (len < 128u ? 1u : 2u) + len; }

}  // namespace rvp::storage
