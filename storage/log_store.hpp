// LogStore — crash-safe, log-structured append store on a hal::BlockDevice (format: SPEC.md,
// rationale: DESIGN.md).
//
// Purpose: the writer task appends opaque records (1..479 bytes; the logger's length-delimited
// protobuf LogRecords) and calls sync() to commit them. After a power cut at any byte, mount()
// on the same medium finds the end of the log; LogReader returns every record committed by a
// successful sync() bit-identical and never a corrupt or partly written one.
//
// Calling context: the writer task only (device I/O blocks). Not thread-safe.
// RAM: the object (~100 B) + a caller-provided buffer of `buffer_sectors` x 512 B (no heap).
// Writes: full sectors are batched up to min(buffer_sectors, preferred_write_sectors()) per
// device write; sync() writes the partly filled current sector too (it is rewritten in place
// by later syncs: its header never changes and committed bytes are only appended to, see SPEC).
// Card full: FullPolicy::kStop refuses (kNoSpace, counted) once every sector holds log data;
// kOverwriteOldest wraps (sector = seq % sector_count) and the reader starts at the oldest
// surviving sector.
#pragma once
#include <cstdint>

#include "hal/block_device.hpp"
#include "hal/status.hpp"
#include "storage/sector_format.hpp"

namespace rvp::storage {

enum class FullPolicy : uint8_t { kStop = 0, kOverwriteOldest = 1 };

struct LogStoreConfig {
  FullPolicy full_policy = FullPolicy::kStop;
  // true: every sync() also closes the current sector (the next record starts a new one), so no
  // sector is ever written twice — for media whose torn writes are not prefix-shaped. Costs
  // space when syncs are frequent.
  bool seal_on_sync = false;
};

// Monotonic counters (except next_seq / boot_id / batch_sectors, which are state).
struct LogStoreDiagnostics {
  uint64_t next_seq;            // sequence number the next new sector will get
  uint32_t boot_id;             // written into every sector of this mount
  uint32_t batch_sectors;       // sectors per full-batch device write
  uint32_t records_appended;
  uint32_t records_committed;   // appended before the last successful sync()
  uint32_t records_refused;     // kNoSpace (card full, stop policy)
  uint32_t device_writes;
  uint32_t sectors_written;     // including rewrites of the partly filled sector
  uint32_t syncs;
  uint32_t io_errors;           // failed device calls
};

class LogStore {
 public:
  // `buffer` must hold buffer_sectors * 512 bytes and outlive the store; buffer_sectors >= 1.
  LogStore(hal::BlockDevice& dev, uint8_t* buffer, uint32_t buffer_sectors, const LogStoreConfig& cfg) noexcept;
  LogStore(const LogStore&) = delete;
  LogStore& operator=(const LogStore&) = delete;

  // Recovery: scans every sector header, continues after the newest valid sector with
  // boot_id = newest boot_id + 1 (1 on an empty medium). Read-only on the medium.
  // Complexity O(sector_count) reads. Allocates no. Blocks yes. Callable from: writer task.
  [[nodiscard]] Status mount() noexcept;

  // Buffers one record; may write a full batch. kInvalidArgument (len 0 or > kMaxRecordBytes, or
  // not mounted), kNoSpace (stop policy, card full; counted), kIoError / kPowerLost from the
  // device (the record is not stored; the buffered data is kept for the next attempt).
  // Complexity O(len) + one batch write at most. Allocates no. Blocks yes. Callable from: writer.
  [[nodiscard]] Status append(const uint8_t* data, uint32_t len) noexcept;

  // Commits every appended record: writes the buffered sectors, then BlockDevice::sync().
  // Complexity O(buffered sectors). Allocates no. Blocks yes. Callable from: writer task.
  [[nodiscard]] Status sync() noexcept;

  LogStoreDiagnostics diagnostics() const noexcept;
  bool mounted() const noexcept { return mounted_; }

 private:
  uint8_t* sector_ptr(uint32_t i) noexcept { return buf_ + i * kSectorBytes; }
  void add_commit() noexcept;
  void open_sector() noexcept;
  Status write_buffer() noexcept;
  Status write_run(uint64_t first_seq, const uint8_t* src, uint32_t count) noexcept;

  hal::BlockDevice& dev_;
  uint8_t* buf_;
  uint32_t buf_sectors_;
  uint32_t batch_;
  uint32_t sector_count_;
  LogStoreConfig cfg_;

  bool mounted_{false};
  bool open_{false};        // buffer sector n_ - 1 accepts records
  bool dirty_{false};       // buffer holds bytes not yet written to the device
  uint32_t n_{0};           // sectors in use in the buffer
  uint64_t first_seq_{0};   // seq of buffer sector 0
  uint32_t used_{0};        // bytes used in the open sector
  uint32_t crc_{0};         // running CRC of the open sector's bytes [0, used_)
  uint16_t records_{0};     // records in the open sector
  bool uncommitted_{false}; // records after the open sector's last commit item
  uint32_t appended_since_sync_{0};
  LogStoreDiagnostics d_{};
};

// A LogStore with its buffer inside. RAM: kBufferSectors * 512 + ~100 B.
template <uint32_t kBufferSectors>
class StaticLogStore : public LogStore {
  static_assert(kBufferSectors >= 1u);

 public:
  StaticLogStore(hal::BlockDevice& dev, const LogStoreConfig& cfg) noexcept
      : LogStore(dev, storage_, kBufferSectors, cfg) {}

 private:
  uint8_t storage_[kBufferSectors * kSectorBytes];
};

}  // namespace rvp::storage
