// Offload protocol v1 frames (see offload_protocol.hpp, OFFLOAD.md).
#include "storage/offload_protocol.hpp"

namespace rvp::storage::offload {
namespace {

void put_u32(uint8_t* p, uint32_t v) noexcept {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
  p[2] = static_cast<uint8_t>(v >> 16);
  p[3] = static_cast<uint8_t>(v >> 24);
}

uint32_t get_u32(const uint8_t* p) noexcept {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

hal::CanFrame frame(uint32_t id_base, uint8_t node, uint8_t b0, uint8_t b1) noexcept {
  hal::CanFrame f;
  f.id = id_base + (node & kMaxNode);
  f.len = 8;
  f.data[0] = b0;
  f.data[1] = b1;
  return f;
}

// Only our own frames: standard format, full length, the right identifier.
bool ours(const hal::CanFrame& f, uint32_t id_base, uint8_t node) noexcept {
  return !f.extended && f.len == 8 && node <= kMaxNode && f.id == id_base + node;
}

}  // namespace

hal::CanFrame encode_info_request(uint8_t node, uint8_t tag) noexcept {
  return frame(kRequestIdBase, node, static_cast<uint8_t>(Op::kInfo), tag);
}

hal::CanFrame encode_read_request(uint8_t node, uint8_t tag, uint32_t first_sector, uint8_t count,
                                  uint8_t first_frame) noexcept {
  hal::CanFrame f = frame(kRequestIdBase, node, static_cast<uint8_t>(Op::kRead), tag);
  put_u32(&f.data[2], first_sector);
  f.data[6] = count;
  f.data[7] = first_frame;
  return f;
}

hal::CanFrame encode_digest_request(uint8_t node, uint8_t tag, uint32_t sectors) noexcept {
  hal::CanFrame f = frame(kRequestIdBase, node, static_cast<uint8_t>(Op::kDigest), tag);
  put_u32(&f.data[2], sectors);
  return f;
}

hal::CanFrame encode_info_reply(uint8_t node, uint8_t tag, uint32_t sector_count) noexcept {
  hal::CanFrame f = frame(kReplyIdBase, node, static_cast<uint8_t>(Op::kInfoReply), tag);
  f.data[2] = kProtocolVersion;
  f.data[3] = 9;  // log2(kSectorBytes)
  put_u32(&f.data[4], sector_count);
  return f;
}

hal::CanFrame encode_digest_reply(uint8_t node, uint8_t tag, uint32_t crc) noexcept {
  hal::CanFrame f = frame(kReplyIdBase, node, static_cast<uint8_t>(Op::kDigestReply), tag);
  put_u32(&f.data[2], crc);
  return f;
}

hal::CanFrame encode_error(uint8_t node, uint8_t tag, Op failed, Status status) noexcept {
  hal::CanFrame f = frame(kReplyIdBase, node, static_cast<uint8_t>(Op::kError), tag);
  f.data[2] = static_cast<uint8_t>(failed);
  f.data[3] = static_cast<uint8_t>(status);
  return f;
}

hal::CanFrame encode_data(uint8_t node, uint8_t tag, uint32_t index, const uint8_t* sector) noexcept {
  hal::CanFrame f = frame(kDataIdBase, node, tag, static_cast<uint8_t>(index));
  const uint32_t n = data_bytes_in_frame(index);
  for (uint32_t i = 0; i < n; ++i) f.data[2 + i] = sector[kDataBytesPerFrame * index + i];
  return f;
}

hal::CanFrame encode_trailer(uint8_t node, uint8_t tag, uint32_t sector_index, uint32_t crc) noexcept {
  hal::CanFrame f = frame(kDataIdBase, node, tag, kTrailerIndex);
  put_u32(&f.data[2], crc);
  f.data[6] = static_cast<uint8_t>(sector_index);
  f.data[7] = static_cast<uint8_t>(sector_index >> 8);
  return f;
}

bool decode_request(const hal::CanFrame& f, uint8_t node, Request* out) noexcept {
  if (!ours(f, kRequestIdBase, node)) return false;
  out->op = static_cast<Op>(f.data[0]);
  out->tag = f.data[1];
  if (out->op == Op::kInfo) return true;
  if (out->op == Op::kRead) {
    out->first_sector = get_u32(&f.data[2]);
    out->count = f.data[6];
    out->first_frame = f.data[7];
    return out->count >= 1 && out->count <= kMaxBurstSectors && out->first_frame <= kDataFramesPerSector;
  }
  if (out->op == Op::kDigest) {
    out->digest_sectors = get_u32(&f.data[2]);
    return true;
  }
  return false;
}

bool decode_reply(const hal::CanFrame& f, uint8_t node, Reply* out) noexcept {
  if (!ours(f, kReplyIdBase, node)) return false;
  out->op = static_cast<Op>(f.data[0]);
  out->tag = f.data[1];
  if (out->op == Op::kInfoReply) {
    out->version = f.data[2];
    out->sector_count = get_u32(&f.data[4]);
    return f.data[3] == 9;
  }
  if (out->op == Op::kDigestReply) {
    out->crc = get_u32(&f.data[2]);
    return true;
  }
  if (out->op == Op::kError) {
    out->failed_op = static_cast<Op>(f.data[2]);
    out->status = static_cast<Status>(f.data[3]);
    return f.data[3] <= static_cast<uint8_t>(Status::kUnsupported);
  }
  return false;
}

bool decode_data(const hal::CanFrame& f, uint8_t node, DataFrame* out) noexcept {
  if (!ours(f, kDataIdBase, node)) return false;
  out->tag = f.data[0];
  out->index = f.data[1];
  if (out->index == kTrailerIndex) {
    out->crc = get_u32(&f.data[2]);
    out->sector_low = static_cast<uint16_t>(f.data[6] | f.data[7] << 8);
    return true;
  }
  if (out->index >= kDataFramesPerSector) return false;
  for (uint32_t i = 0; i < kDataBytesPerFrame; ++i) out->bytes[i] = f.data[2 + i];
  return true;
}

}  // namespace rvp::storage::offload
