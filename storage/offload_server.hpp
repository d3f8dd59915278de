// OffloadServer: the vehicle's end of the CAN log offload (OFFLOAD.md): answers INFO, READ and
// DIGEST requests from a host by reading the log medium and streaming its sectors.
//
// It is driven by poll() from one low-priority task (the writer's, or its own once the vehicle is
// disarmed; never the control ISR: reads block on the card). Each poll drains the received
// requests, then sends frames until the port's transmit queue is full or kFramesPerPoll went out,
// or advances a DIGEST by kDigestSectorsPerPoll sector reads. A new request replaces the one in
// progress: the host's retry is the recovery for every loss, so the server keeps no history.
// A frame the port refuses (queue full, bus-off) is kept and offered again next poll, so nothing
// is skipped while the bus recovers.
// A READ may start its first sector at a later frame (the host lost some of it).
// Limits: sectors [0, sector_count) with sector_count < 2^32; bursts of 1..kMaxBurstSectors.
// The medium must not change during an offload (a DIGEST at the end detects if it did).
// RAM: one sector buffer (512 B) + ~40 B. No heap, no exceptions. Not thread-safe.
#pragma once
#include <cstdint>

#include "hal/block_device.hpp"
#include "hal/can_port.hpp"
#include "storage/offload_protocol.hpp"

namespace rvp::storage::offload {

class OffloadServer {
 public:
  static constexpr uint32_t kFramesPerPoll = 32;
  static constexpr uint32_t kDigestSectorsPerPoll = 8;

  struct Stats {
    uint32_t requests = 0;      // well-formed requests taken
    uint32_t sectors_sent = 0;  // trailers sent
    uint32_t frames_sent = 0;
    uint32_t send_refused = 0;  // send() calls that returned kNoSpace or kIoError
    uint32_t read_errors = 0;   // medium reads that failed (answered with ERROR)
  };

  // Offers sectors [0, sector_count) of `medium` (<= medium->sector_count()) on node `node`.
  OffloadServer(hal::BlockDevice* medium, hal::CanPort* port, uint8_t node, uint32_t sector_count) noexcept;

  // One step of work (see above). Returns true if it received, sent or read anything, so an idle
  // task may sleep when it returns false. Complexity O(kFramesPerPoll + kDigestSectorsPerPoll
  // sector reads). Allocates no. Blocks only in medium reads. Callable from: the offload task.
  bool poll() noexcept;

  const Stats& stats() const noexcept { return stats_; }
  bool busy() const noexcept { return job_ != Job::kIdle || pending_valid_; }

 private:
  enum class Job : uint8_t { kIdle, kRead, kDigest };

  bool take_requests() noexcept;
  void start(const Request& r) noexcept;
  bool next_frame(hal::CanFrame* out) noexcept;
  bool load_sector() noexcept;
  bool digest_step() noexcept;
  void fail(Op op, Status s) noexcept;

  hal::BlockDevice* medium_;
  hal::CanPort* port_;
  uint8_t node_;
  uint32_t sector_count_;

  Job job_ = Job::kIdle;
  uint8_t request_tag_ = 0; // the request being served: control replies (ERROR, DIGEST) carry it
  uint8_t tag_ = 0;         // READ: the tag of sector_ (the request's tag + its place in the burst)
  uint32_t sector_ = 0;     // READ: the sector being sent; DIGEST: the next to read
  uint32_t remaining_ = 0;  // READ: sectors left in the burst, this one included; DIGEST: to read
  uint32_t frame_ = 0;      // READ: next data frame index of sector_, kDataFramesPerSector = trailer
  uint32_t crc_state_ = 0;  // DIGEST: running CRC-32; READ: CRC of the loaded sector
  bool loaded_ = false;     // READ: buf_ holds sector_
  hal::CanFrame pending_{};
  bool pending_valid_ = false;
  Stats stats_{};
  uint8_t buf_[kSectorBytes] = {};
};

}  // namespace rvp::storage::offload
