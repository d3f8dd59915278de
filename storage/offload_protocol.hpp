// Log offload over classic CAN, version 1: the frames both ends exchange (storage/OFFLOAD.md is
// the normative description; this header is its code).
//
// The host pulls the log medium's sectors (storage/SPEC.md) one burst at a time: INFO tells it
// how many there are, READ asks for up to kMaxBurstSectors consecutive sectors, each of which
// arrives as kDataFramesPerSector data frames plus a trailer with the sector's CRC-32, and DIGEST
// asks the vehicle for the CRC-32 of sectors [0, n) so that a resumed or finished transfer is
// verified end to end against the medium itself, not against the transfer.
//
// Identifiers are 11-bit standard frames, base + node (node 0..15), so they never meet DroneCAN,
// which uses only 29-bit extended frames on the same bus. Lower identifiers win arbitration:
// requests, then control replies, then the bulk data.
// Pure functions and constants: any context, no allocation, no blocking.
#pragma once
#include <cstdint>

#include "hal/can_port.hpp"
#include "hal/status.hpp"

namespace rvp::storage::offload {

inline constexpr uint8_t kProtocolVersion = 1;
inline constexpr uint32_t kRequestIdBase = 0x6A0;  // host -> vehicle
inline constexpr uint32_t kReplyIdBase = 0x6B0;    // vehicle -> host: INFO / DIGEST / ERROR
inline constexpr uint32_t kDataIdBase = 0x6C0;     // vehicle -> host: sector data and trailers
inline constexpr uint8_t kMaxNode = 15;

inline constexpr uint32_t kSectorBytes = 512;
inline constexpr uint32_t kDataBytesPerFrame = 6;
// 85 frames of 6 bytes and one of 2: 86 data frames, then the trailer.
inline constexpr uint32_t kDataFramesPerSector = (kSectorBytes + kDataBytesPerFrame - 1) / kDataBytesPerFrame;
inline constexpr uint8_t kTrailerIndex = 0xFF;
inline constexpr uint8_t kMaxBurstSectors = 32;

enum class Op : uint8_t {
  kInfo = 0x01,
  kRead = 0x02,
  kDigest = 0x03,
  kInfoReply = 0x81,
  kDigestReply = 0x83,
  kError = 0xEE,
};

// A request as the vehicle decodes it.
struct Request {
  Op op = Op::kInfo;
  uint8_t tag = 0;              // echoed; the k-th sector of a READ burst carries tag + k (mod 256)
  uint32_t first_sector = 0;    // READ
  uint8_t count = 0;            // READ: 1..kMaxBurstSectors
  uint8_t first_frame = 0;      // READ: where the first sector starts, 0..kDataFramesPerSector
                                // (kDataFramesPerSector: its trailer only); the others start at 0
  uint32_t digest_sectors = 0;  // DIGEST: CRC-32 over sectors [0, digest_sectors)
};

// A control reply as the host decodes it.
struct Reply {
  Op op = Op::kInfoReply;
  uint8_t tag = 0;
  uint8_t version = 0;         // INFO
  uint32_t sector_count = 0;   // INFO: sectors the vehicle offers, [0, sector_count)
  uint32_t crc = 0;            // DIGEST
  Op failed_op = Op::kInfo;    // ERROR: the request it answers
  Status status = Status::kOk; // ERROR
};

// A data-stream frame as the host decodes it.
struct DataFrame {
  uint8_t tag = 0;
  uint8_t index = 0;          // 0..kDataFramesPerSector-1, or kTrailerIndex
  uint8_t bytes[6] = {};      // data frame: the sector's bytes [6 index, 6 index + 6) (fewer at the end)
  uint32_t crc = 0;           // trailer: CRC-32 of the sector's 512 bytes
  uint16_t sector_low = 0;    // trailer: the sector index mod 65536
};

// Number of sector bytes data frame `index` carries (6, or 2 for the last).
constexpr uint32_t data_bytes_in_frame(uint32_t index) noexcept {
  return index + 1 < kDataFramesPerSector ? kDataBytesPerFrame
                                          : kSectorBytes - kDataBytesPerFrame * (kDataFramesPerSector - 1);
}

// ---- encoding (both ends) ------------------------------------------------------------------
hal::CanFrame encode_info_request(uint8_t node, uint8_t tag) noexcept;
// first_frame lets a host that lost frames of a sector ask for the rest of it only.
hal::CanFrame encode_read_request(uint8_t node, uint8_t tag, uint32_t first_sector, uint8_t count,
                                  uint8_t first_frame = 0) noexcept;
hal::CanFrame encode_digest_request(uint8_t node, uint8_t tag, uint32_t sectors) noexcept;
hal::CanFrame encode_info_reply(uint8_t node, uint8_t tag, uint32_t sector_count) noexcept;
hal::CanFrame encode_digest_reply(uint8_t node, uint8_t tag, uint32_t crc) noexcept;
hal::CanFrame encode_error(uint8_t node, uint8_t tag, Op failed, Status status) noexcept;
// Data frame `index` of `sector` (512 bytes).
hal::CanFrame encode_data(uint8_t node, uint8_t tag, uint32_t index, const uint8_t* sector) noexcept;
hal::CanFrame encode_trailer(uint8_t node, uint8_t tag, uint32_t sector_index, uint32_t crc) noexcept;

// ---- decoding: each returns false (and leaves *out unspecified) for any frame that is not a
// well-formed frame of that kind for `node`: wrong identifier or format, DLC != 8, unknown
// opcode, a READ count outside 1..kMaxBurstSectors or first frame past 86, a data index outside 0..85 / 0xFF.
bool decode_request(const hal::CanFrame& f, uint8_t node, Request* out) noexcept;
bool decode_reply(const hal::CanFrame& f, uint8_t node, Reply* out) noexcept;
bool decode_data(const hal::CanFrame& f, uint8_t node, DataFrame* out) noexcept;

}  // namespace rvp::storage::offload
