// scan_log — finds the extent of the log on a medium (shared by LogStore::mount and LogReader).
//
// Reads every sector once; a sector counts if its header is valid (SPEC.md §2) and its sequence
// number matches its position (seq % sector_count == index). The newest such sector ends the log;
// the log window is the last sector_count sequence numbers up to it (stop policy: from 0).
// Calling context: writer task or host tools. Allocates no. Blocks yes (device reads).
// Complexity O(sector_count) sector reads.
#pragma once
#include <cstdint>

#include "hal/block_device.hpp"
#include "hal/status.hpp"

namespace rvp::storage {

struct LogExtent {
  bool empty;              // no valid sector at all
  uint64_t first_seq;      // oldest sequence number in the window
  uint64_t last_seq;       // newest valid sector
  uint32_t last_boot_id;   // boot id of that sector
  uint32_t valid_sectors;  // sectors with a valid, position-consistent header
};

// `sector_buf` is 512 bytes of scratch. Returns device errors unchanged.
[[nodiscard]] Status scan_log(hal::BlockDevice& dev, uint8_t* sector_buf, LogExtent* out) noexcept;

}  // namespace rvp::storage
