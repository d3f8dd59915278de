#include "storage/sector_format.hpp"

#include <cstring>

#include "storage/crc32.hpp"

namespace rvp::storage {

void format_sector(uint8_t* sector, const SectorHeader& h) noexcept {
  std::memset(sector, kPadByte, kSectorBytes);
  put_u32(sector + 0, kSectorMagic);
  sector[4] = kFormatVersion;
  sector[5] = static_cast<uint8_t>(kHeaderBytes);
  put_u16(sector + 6, 0);
  put_u64(sector + 8, h.seq);
  put_u32(sector + 16, h.boot_id);
  put_u32(sector + 20, crc32(sector, 20));
}

bool parse_header(const uint8_t* sector, SectorHeader* out) noexcept {
  if (get_u32(sector) != kSectorMagic || sector[4] != kFormatVersion || sector[5] != kHeaderBytes ||
      get_u16(sector + 6) != 0u || get_u32(sector + 20) != crc32(sector, 20)) {
    return false;
  }
  out->seq = get_u64(sector + 8);
  out->boot_id = get_u32(sector + 16);
  return true;
}

namespace {

// Decodes a record length at p (bytes available: avail). 0 on any malformation.
uint32_t decode_len(const uint8_t* p, uint32_t avail, uint32_t* varint_bytes) noexcept {
  if (avail < 1u) {
    return 0;
  }
  if ((p[0] & 0x80u) == 0u) {
    *varint_bytes = 1;
    return p[0];
  }
  if (avail < 2u || (p[1] & 0x80u) != 0u || p[1] == 0u) {  // 3+ bytes or non-canonical
    return 0;
  }
  *varint_bytes = 2;
  return (p[0] & 0x7Fu) | (static_cast<uint32_t>(p[1]) << 7);
}

}  // namespace

SectorInfo parse_sector(const uint8_t* sector) noexcept {
  SectorInfo info{};
  info.committed_end = static_cast<uint16_t>(kHeaderBytes);
  info.header_valid = parse_header(sector, &info.header);
  if (!info.header_valid) {
    return info;
  }
  uint32_t crc = crc32_update(kCrc32Init, sector, kHeaderBytes);
  uint32_t off = kHeaderBytes;
  uint32_t records = 0;
  while (off + kCommitBytes <= kSectorBytes) {
    if (sector[off] == kCommitTag) {
      crc = crc32_update(crc, sector + off, 3);
      if (get_u16(sector + off + 1) != records || get_u32(sector + off + 3) != crc32_final(crc)) {
        break;  // torn or corrupt commit: nothing from here on is trusted
      }
      crc = crc32_update(crc, sector + off + 3, 4);
      off += kCommitBytes;
      info.committed_records = static_cast<uint16_t>(records);
      info.committed_end = static_cast<uint16_t>(off);
      continue;
    }
    uint32_t vb = 0;
    const uint32_t len = decode_len(sector + off, kSectorBytes - off, &vb);
    // A record must leave room for the commit item that makes it valid.
    if (len == 0u || len > kMaxRecordBytes || off + vb + len + kCommitBytes > kSectorBytes) {
      break;
    }
    crc = crc32_update(crc, sector + off, vb + len);
    off += vb + len;
    ++records;
  }
  info.tail_clean = true;
  for (uint32_t i = info.committed_end; i < kSectorBytes; ++i) {
    info.tail_clean = info.tail_clean && sector[i] == kPadByte;
  }
  return info;
}

uint32_t next_item(const uint8_t* sector, uint32_t offset, uint32_t* data_offset, uint32_t* len) noexcept {
  if (sector[offset] == kCommitTag) {
    *len = 0;
    *data_offset = offset;
    return offset + kCommitBytes;
  }
  uint32_t vb = 0;
  *len = decode_len(sector + offset, kSectorBytes - offset, &vb);
  *data_offset = offset + vb;
  return offset + vb + *len;
}

}  // namespace rvp::storage
