// LogReader — recovers the records of a log store medium in order (format: SPEC.md).
//
// Returns exactly the committed records of every valid sector in the window found by scan_log,
// oldest first; sectors with a bad header or a stale sequence number are skipped and counted.
// Never returns a byte that is not covered by a valid commit CRC. Read-only on the medium.
// Calling context: host tools, tests, offload task. Not thread-safe.
// RAM: ~560 B (one sector buffer inside). Allocates no.
#pragma once
#include <cstdint>

#include "hal/block_device.hpp"
#include "hal/status.hpp"
#include "storage/log_scan.hpp"
#include "storage/sector_format.hpp"

namespace rvp::storage {

struct RecordView {
  const uint8_t* data;  // valid until the next call on the reader
  uint32_t len;
  uint64_t sector_seq;
  uint32_t boot_id;
};

struct LogReaderDiagnostics {
  LogExtent extent;
  uint32_t sectors_read;
  uint32_t sectors_skipped;  // invalid header or wrong sequence number inside the window
  // Valid sectors with bytes after their last valid commit (SectorInfo::tail_clean false): records
  // there are not returned. One per power-up's last sector is a write cut by power loss; any other
  // is damage inside the sector.
  uint32_t sectors_cut;
  uint32_t cut_elsewhere;  // of those, the ones followed by a later sector of the same boot
  uint32_t records;
};

class LogReader {
 public:
  explicit LogReader(hal::BlockDevice& dev) noexcept : dev_(dev) {}
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  // Scans the medium. Complexity O(sector_count) reads. Blocks yes. Allocates no.
  [[nodiscard]] Status open() noexcept;

  // Next record: kOk, kNotFound at the end, device errors unchanged.
  // Complexity O(1) amortised (one sector read per sector). Blocks yes. Allocates no.
  [[nodiscard]] Status next(RecordView* out) noexcept;

  const LogReaderDiagnostics& diagnostics() const noexcept { return d_; }

 private:
  hal::BlockDevice& dev_;
  uint8_t sector_[kSectorBytes];
  LogReaderDiagnostics d_{};
  SectorHeader header_{};
  bool pending_cut_{false};  // the last sector read had a cut tail
  uint64_t next_seq_{0};
  uint32_t offset_{0};
  uint32_t end_{0};
  bool opened_{false};
};

}  // namespace rvp::storage
